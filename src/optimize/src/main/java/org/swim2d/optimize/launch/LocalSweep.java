package org.swim2d.optimize.launch;

import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Collectors;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Messages;
import org.swim2d.optimize.io.FolderLock;
import org.swim2d.optimize.run.RunDirectory;
import org.swim2d.optimize.sweep.SweepFolder;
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
 *
 * <p>One local sweep at a time per folder (it holds {@link SweepFolder#LOCK}; a second one is refused in one line).
 * Every task folder is checked before anything runs: a run of other settings is refused (or, with
 * {@code --rerun-stale}, run afresh), a task another process runs (a job array element, a {@code --task} by hand)
 * is left to it. The summary says what each task is: completed, failed, interrupted (resumable), not started
 * (the sweep was stopped first) or running in another process.
 */
public final class LocalSweep {
  /** How long the shutdown hook waits for the children to write their best so far. */
  private static final long STOP_SECONDS = 120;

  /** What became of one task this call was to run. */
  enum Fate {
    COMPLETED("completed"), FAILED("failed"), INTERRUPTED("interrupted"), NOT_STARTED("not started"),
    ELSEWHERE("running in another process");

    final String words;

    Fate(String words) {
      this.words = words;
    }
  }

  private final SweepSpec sweep;
  private final Path specFile;
  private final Path dir;
  private final int cores;
  private final boolean rerunStale;
  private final PrintWriter out;
  private final TaskCommands cli;
  private final Set<Process> running = ConcurrentHashMap.newKeySet();
  private final AtomicBoolean stopping = new AtomicBoolean();
  private final java.util.concurrent.CountDownLatch reported = new java.util.concurrent.CountDownLatch(1);

  public LocalSweep(SweepSpec sweep, Path specFile, Path dir, int cores, boolean rerunStale, PrintWriter out,
      TaskCommands cli) {
    this.sweep = sweep;
    this.specFile = specFile.toAbsolutePath();
    this.dir = dir.toAbsolutePath();
    this.cores = cores;
    this.rerunStale = rerunStale;
    this.out = out;
    this.cli = cli;
  }

  public int run() {
    Optional<FolderLock> lock;
    try {
      lock = FolderLock.tryTake(dir.resolve(SweepFolder.LOCK));
    } catch (IOException e) {
      throw new InputException(dir + ": cannot lock the sweep folder (" + e.getMessage() + ")");
    }
    if (lock.isEmpty()) {
      throw new InputException(dir + ": another sweep is running in this folder (it holds "
          + dir.resolve(SweepFolder.LOCK) + "); wait for it to end, or stop it, then run this again");
    }
    try (FolderLock held = lock.get()) {
      return runLocked();
    }
  }

  private int runLocked() {
    List<SweepTask> todo = new ArrayList<>();
    List<SweepTask> elsewhere = new ArrayList<>();
    List<String> stale = new ArrayList<>();
    int completed = 0;
    for (SweepTask t : sweep.tasks()) {
      Path folder = t.folder(dir);
      TaskState state = TaskState.of(folder, cli.expected().apply(t));
      switch (state.next()) {
        case NOTHING -> completed++;
        case LOCKED -> elsewhere.add(t);
        case STALE -> {
          stale.add(TaskRun.stale("task " + t.id() + " " + t.name(), state, folder));
          todo.add(t);
        }
        case START -> {
          try {
            RunDirectory.checkFresh(folder, TaskState.BEFORE_THE_RUN);
          } catch (InputException e) {
            throw new InputException("task " + t.id() + " " + t.name() + ": " + e.getMessage());
          }
          todo.add(t);
        }
        default -> todo.add(t);
      }
    }
    if (!stale.isEmpty() && !rerunStale) { // before anything runs: the table would mix runs of other settings
      throw new InputException(stale.get(0) + (stale.size() == 1 ? "" : " (and " + (stale.size() - 1)
          + " more stale tasks)"));
    }
    int total = sweep.tasks().size();
    String others = elsewhere.isEmpty() ? "" : "; " + elsewhere.size() + " running in another process " + ids(elsewhere);
    if (todo.isEmpty()) {
      out.printf("sweep %s: %s%s in %s%s%n", sweep.name(), elsewhere.isEmpty() ? "all " + total + " tasks completed"
          : completed + " of " + total + " tasks completed", others.isEmpty() ? " already" : others, dir,
          elsewhere.isEmpty() ? "; next: swim-optimize collect " + dir : "; run this again once they end");
      out.flush();
      return elsewhere.isEmpty() ? 0 : 1;
    }
    int parallel = Math.min(cores, todo.size());
    int perTask = Math.max(1, cores / parallel);
    out.printf(Locale.ROOT, "sweep %s: %d tasks, %d to run (%d completed already%s), %d at a time with %d "
        + "thread%s each -> %s%n", sweep.name(), total, todo.size(), completed, others, parallel, perTask,
        perTask == 1 ? "" : "s", dir);
    out.flush();
    Thread hook = new Thread(this::stopChildren, "swim-sweep-stop");
    Runtime.getRuntime().addShutdownHook(hook);
    long start = System.nanoTime();
    AtomicInteger done = new AtomicInteger();
    ExecutorService pool = Executors.newFixedThreadPool(parallel);
    Map<Fate, List<SweepTask>> fates = new EnumMap<>(Fate.class);
    elsewhere.forEach(t -> fates.computeIfAbsent(Fate.ELSEWHERE, f -> new ArrayList<>()).add(t));
    try {
      List<Future<Fate>> results = new ArrayList<>();
      for (SweepTask t : todo) {
        results.add(pool.submit(() -> runChild(t, perTask, done, todo.size())));
      }
      for (int i = 0; i < todo.size(); i++) {
        Fate fate;
        try {
          fate = results.get(i).get();
        } catch (Exception e) {
          fate = Fate.FAILED;
          out.println("task " + todo.get(i).id() + ": " + Messages.oneLine(String.valueOf(e.getMessage())));
        }
        fates.computeIfAbsent(fate, f -> new ArrayList<>()).add(todo.get(i));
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
    List<String> parts = new ArrayList<>();
    for (Fate f : Fate.values()) {
      List<SweepTask> ts = fates.getOrDefault(f, List.of());
      if (!ts.isEmpty() || f == Fate.COMPLETED || f == Fate.FAILED) {
        parts.add(ts.size() + " " + f.words + (f == Fate.COMPLETED || ts.isEmpty() ? "" : " " + ids(ts))
            + (f == Fate.INTERRUPTED && !ts.isEmpty() ? " (the next call resumes them)" : ""));
      }
    }
    long ran = todo.size() - fates.getOrDefault(Fate.NOT_STARTED, List.of()).size();
    out.printf(Locale.ROOT, "sweep %s: %d of %d tasks ran in %.1f s: %s%n", sweep.name(), ran, total, seconds,
        String.join(", ", parts));
    boolean failed = !fates.getOrDefault(Fate.FAILED, List.of()).isEmpty();
    boolean stopped = !fates.getOrDefault(Fate.INTERRUPTED, List.of()).isEmpty()
        || !fates.getOrDefault(Fate.NOT_STARTED, List.of()).isEmpty();
    boolean heldElsewhere = !fates.getOrDefault(Fate.ELSEWHERE, List.of()).isEmpty();
    if (failed || stopped || heldElsewhere) {
      out.println("  run the same command again to " + (failed || stopped ? "retry or resume them" : "run them")
          + " (completed tasks are skipped" + (heldElsewhere ? ", those another process runs are left to it" : "")
          + "); each task's task.log says what happened");
    }
    out.println("  next: swim-optimize collect " + dir);
    out.flush();
    reported.countDown();
    return failed ? 1 : stopped ? Optimization.INTERRUPTED : heldElsewhere ? 1 : 0;
  }

  private static String ids(List<SweepTask> tasks) {
    return tasks.stream().map(t -> Integer.toString(t.id())).collect(Collectors.joining(", ", "[", "]"));
  }

  private Fate runChild(SweepTask t, int threads, AtomicInteger done, int count) throws IOException,
      InterruptedException {
    if (stopping.get()) {
      return Fate.NOT_STARTED;
    }
    List<String> cmd = new ArrayList<>(javaCommand());
    cmd.addAll(List.of(cli.childMain(), "sweep", specFile.toString(), "--out", dir.toString(),
        "--task", Integer.toString(t.id()), "--threads", Integer.toString(threads)));
    if (rerunStale) {
      cmd.add("--rerun-stale");
    }
    long start = System.nanoTime();
    Process p = new ProcessBuilder(cmd).redirectError(ProcessBuilder.Redirect.INHERIT).start();
    running.add(p);
    try {
      if (stopping.get()) {
        p.toHandle().destroy();
      }
      String printed = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
      int status = p.waitFor();
      Fate fate = fate(t, status);
      synchronized (out) {
        out.printf(Locale.ROOT, "[%d/%d] %s; its JVM %.1f s%n", done.incrementAndGet(), count,
            printed.isEmpty() ? "task " + t.id() + " " + t.name() + ": " + fate.words + " (exit " + status + ")"
                : printed, (System.nanoTime() - start) / 1e9);
        out.flush();
      }
      return fate;
    } finally {
      running.remove(p);
    }
  }

  /**
   * What a child's exit means: 130 (Ctrl-C) and 143 (SIGTERM) an interrupted task; 2 a task it left to another
   * process (whose lock is held), else one it refused; any other status a failure, unless the task's own record
   * says its process was killed (the next call resumes it).
   */
  private Fate fate(SweepTask t, int status) {
    if (status == 0) {
      return Fate.COMPLETED;
    }
    if (status == Optimization.INTERRUPTED || status == 143) {
      return Fate.INTERRUPTED;
    }
    TaskState after = TaskState.of(t.folder(dir));
    if (status == TaskRun.REFUSED && after.status() == TaskState.Status.RUNNING) {
      return Fate.ELSEWHERE;
    }
    return status > 128 && after.status() == TaskState.Status.INTERRUPTED ? Fate.INTERRUPTED : Fate.FAILED;
  }

  /** This JVM's java binary, classpath and settings, for a child that runs the same code. */
  public static List<String> javaCommand() {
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
