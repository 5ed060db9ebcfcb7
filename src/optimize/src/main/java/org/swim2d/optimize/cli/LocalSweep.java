package org.swim2d.optimize.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.swim2d.optimize.sweep.SweepSpec;
import org.swim2d.optimize.sweep.SweepTask;
import org.swim2d.optimize.sweep.TaskState;

/**
 * Every task of a sweep that is not completed yet, on this machine: as many child JVMs at once as there are
 * cores, each {@code swim-optimize sweep SPEC --out DIR --task I} (exactly what a job array runs), in task order.
 *
 * <p>A JVM per task, not a thread: each task's CPU time in run.json is its own, a task that runs out of memory
 * takes no other down, and the local run is the job array's run. Ctrl-C reaches the children too (one process
 * group); a plain SIGTERM to this process is passed on to them. Either way each writes its best so far and the
 * next call resumes it.
 */
final class LocalSweep {
  /** How long the shutdown hook waits for the children to write their best so far. */
  private static final long STOP_SECONDS = 120;

  private final SweepSpec sweep;
  private final Path specFile;
  private final Path dir;
  private final int cores;
  private final PrintWriter out;
  private final Set<Process> running = ConcurrentHashMap.newKeySet();
  private final AtomicBoolean stopping = new AtomicBoolean();
  private final java.util.concurrent.CountDownLatch reported = new java.util.concurrent.CountDownLatch(1);

  LocalSweep(SweepSpec sweep, Path specFile, Path dir, int cores, PrintWriter out) {
    this.sweep = sweep;
    this.specFile = specFile.toAbsolutePath();
    this.dir = dir.toAbsolutePath();
    this.cores = cores;
    this.out = out;
  }

  int run() {
    List<SweepTask> todo = new ArrayList<>();
    for (SweepTask t : sweep.tasks()) {
      if (TaskState.of(t.folder(dir)).next() != TaskState.Next.NOTHING) {
        todo.add(t);
      }
    }
    int total = sweep.tasks().size();
    if (todo.isEmpty()) {
      out.printf("sweep %s: all %d tasks completed already in %s; next: swim-optimize collect %s%n",
          sweep.name(), total, dir, dir);
      out.flush();
      return 0;
    }
    int parallel = Math.min(cores, todo.size());
    int perTask = Math.max(1, cores / parallel);
    out.printf(Locale.ROOT, "sweep %s: %d tasks, %d to run (%d completed already), %d at a time with %d "
        + "thread%s each -> %s%n", sweep.name(), total, todo.size(), total - todo.size(), parallel, perTask,
        perTask == 1 ? "" : "s", dir);
    out.flush();
    Thread hook = new Thread(this::stopChildren, "swim-sweep-stop");
    Runtime.getRuntime().addShutdownHook(hook);
    long start = System.nanoTime();
    AtomicInteger done = new AtomicInteger();
    ExecutorService pool = Executors.newFixedThreadPool(parallel);
    List<Integer> failed = new ArrayList<>();
    List<Integer> interrupted = new ArrayList<>();
    try {
      List<Future<Integer>> results = new ArrayList<>();
      for (SweepTask t : todo) {
        results.add(pool.submit(() -> runChild(t, perTask, done, todo.size())));
      }
      for (int i = 0; i < todo.size(); i++) {
        int status;
        try {
          status = results.get(i).get();
        } catch (Exception e) {
          status = 1;
          out.println("task " + todo.get(i).id() + ": " + e.getMessage());
        }
        if (status == Optimization.INTERRUPTED) {
          interrupted.add(todo.get(i).id());
        } else if (status != 0) {
          failed.add(todo.get(i).id());
        }
      }
    } finally {
      pool.shutdownNow();
      try {
        Runtime.getRuntime().removeShutdownHook(hook);
      } catch (IllegalStateException shuttingDown) {
        // the hook is running
      }
    }
    double seconds = (System.nanoTime() - start) / 1e9;
    out.printf(Locale.ROOT, "sweep %s: %d of %d tasks ran in %.1f s; %d failed%s, %d interrupted%s%n", sweep.name(),
        todo.size(), total, seconds, failed.size(), failed.isEmpty() ? "" : " " + failed,
        interrupted.size(), interrupted.isEmpty() ? "" : " " + interrupted);
    if (!failed.isEmpty() || !interrupted.isEmpty()) {
      out.println("  run the same command again to retry them (completed tasks are skipped); each task's "
          + "task.log says what happened");
    }
    out.println("  next: swim-optimize collect " + dir);
    out.flush();
    reported.countDown();
    return !failed.isEmpty() ? 1 : !interrupted.isEmpty() ? Optimization.INTERRUPTED : 0;
  }

  private int runChild(SweepTask t, int threads, AtomicInteger done, int count) throws IOException,
      InterruptedException {
    if (stopping.get()) {
      return Optimization.INTERRUPTED;
    }
    List<String> cmd = new ArrayList<>(javaCommand());
    cmd.addAll(List.of(SwimOptimize.class.getName(), "sweep", specFile.toString(), "--out", dir.toString(),
        "--task", Integer.toString(t.id()), "--threads", Integer.toString(threads)));
    long start = System.nanoTime();
    Process p = new ProcessBuilder(cmd).redirectError(ProcessBuilder.Redirect.INHERIT).start();
    running.add(p);
    try {
      if (stopping.get()) {
        p.toHandle().destroy();
      }
      String printed = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
      int status = p.waitFor();
      synchronized (out) {
        out.printf(Locale.ROOT, "[%d/%d] %s; its JVM %.1f s%n", done.incrementAndGet(), count,
            printed.isEmpty() ? "task " + t.id() + " " + t.name() + ": exit " + status : printed,
            (System.nanoTime() - start) / 1e9);
        out.flush();
      }
      return status;
    } finally {
      running.remove(p);
    }
  }

  /** This JVM's java binary, classpath and settings, for a child that runs the same code. */
  static List<String> javaCommand() {
    List<String> cmd = new ArrayList<>();
    cmd.add(Paths.get(System.getProperty("java.home"), "bin", "java").toString());
    for (String a : ManagementFactory.getRuntimeMXBean().getInputArguments()) {
      if ((a.startsWith("-X") && !a.startsWith("-Xrunjdwp") && !a.startsWith("-Xdebug")) || a.startsWith("-D")) {
        cmd.add(a);
      }
    }
    String root = System.getProperty("swim2d.root");
    if (root != null && cmd.stream().noneMatch(a -> a.startsWith("-Dswim2d.root="))) {
      cmd.add("-Dswim2d.root=" + root); // set by a test runner after start, so not among the input arguments
    }
    cmd.add("-Djava.awt.headless=true");
    cmd.add("-cp");
    cmd.add(System.getProperty("java.class.path"));
    return cmd;
  }

  /** SIGTERM to every child (each writes its best so far), then wait for them. */
  private void stopChildren() {
    stopping.set(true);
    for (Process p : running) {
      p.toHandle().destroy(); // SIGTERM; Process.destroy() would also close the pipe its summary line comes through
    }
    long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(STOP_SECONDS);
    try {
      for (Process p : running) {
        p.waitFor(Math.max(0, deadline - System.nanoTime()), TimeUnit.NANOSECONDS);
      }
      reported.await(10, TimeUnit.SECONDS); // let the summary of what was interrupted be printed
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
  }
}
