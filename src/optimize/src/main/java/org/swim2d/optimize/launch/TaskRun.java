package org.swim2d.optimize.launch;

import java.io.ByteArrayOutputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Messages;
import org.swim2d.optimize.io.AtomicFiles;
import org.swim2d.optimize.io.FolderLock;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.run.EvaluationRecord;
import org.swim2d.optimize.run.RunDirectory;
import org.swim2d.optimize.run.RunMatch;
import org.swim2d.optimize.sweep.SweepTask;
import org.swim2d.optimize.sweep.TaskState;

/**
 * One attempt at one task, in this process: the optimize command (fresh, or {@code --resume} of an interrupted
 * run), then {@code evaluate --json} of the best vector into eval.json. What both print goes to the task's
 * task.log; task.json says how the attempt ended. Everything is written inside the task's run folder, while this
 * process holds the task's lock ({@link TaskState#LOCK}): another process (a second sweep, a job array element run
 * twice) that finds the lock held leaves the task to it.
 *
 * <p>Before it skips, resumes or replays a folder, the run there is checked against the task ({@link RunMatch}):
 * a run of other settings is refused, or with {@code --rerun-stale} moved aside to {@code seed<S>.stale-<k>/} and
 * the task run afresh. task.json never stays "running" after this process ends, however it ends but by SIGKILL
 * (a shutdown hook waits for its last write); a reader that finds it "running" with the lock free knows that
 * attempt was killed.
 */
public final class TaskRun {
  /** Exit status of a task another process is running (nothing done) or that is refused: bad input's. */
  public static final int REFUSED = 2;

  /** How long the shutdown hook waits for the attempt's last record (the optimizer's own hook waits as long). */
  private static final long FINISH_SECONDS = 130;

  private TaskRun() {}

  /**
   * Runs task {@code t} of the sweep folder {@code dir}; returns 0 (completed), 1 (failed), 130 (interrupted) or
   * {@link #REFUSED} (a run of other settings, files not the program's, or another process runs it).
   */
  public static int run(SweepTask t, Path dir, int threads, boolean rerunStale, TaskCommands cli, PrintWriter out,
      PrintWriter err) {
    RunMatch expected = cli.expected().apply(t);
    Path folder = t.folder(dir);
    String label = "task " + t.id() + " " + t.name();
    // Checked before the lock file is made (and again under the lock): a refused folder gets nothing, not even
    // the lock.
    if (!Files.exists(folder.resolve(RunDirectory.RUN_JSON))) {
      try {
        RunDirectory.checkFresh(folder, TaskState.BEFORE_THE_RUN);
      } catch (InputException e) {
        return refuse(err, label + ": " + e.getMessage(), REFUSED);
      }
    } else if (!rerunStale) {
      TaskState seen = TaskState.of(folder, expected);
      if (seen.next() == TaskState.Next.STALE) {
        return refuse(err, stale(label, seen, folder), REFUSED);
      }
    }
    try {
      Files.createDirectories(folder);
    } catch (IOException e) {
      return refuse(err, label + ": cannot create " + folder + " (" + e.getMessage() + ")", 1);
    }
    Optional<FolderLock> taken = lock(folder);
    if (taken.isEmpty()) {
      return refuse(err, label + ": another process is running it (it holds " + folder.resolve(TaskState.LOCK)
          + "); left to it", REFUSED);
    }
    FolderLock lock = taken.get();
    try {
      TaskState state = TaskState.held(folder, expected);
      if (state.next() == TaskState.Next.STALE) {
        if (!rerunStale) {
          return refuse(err, stale(label, state, folder), REFUSED);
        }
        Path aside = moveAside(folder); // the lock moves with it: released, and its file removed (it was ours)
        lock.close();
        lock = null;
        Files.deleteIfExists(aside.resolve(TaskState.LOCK));
        out.println(label + ": " + state.detail() + "; moved to " + aside + ", running it afresh");
        out.flush();
        Files.createDirectories(folder);
        lock = lock(folder).orElse(null);
        if (lock == null) {
          return refuse(err, label + ": another process took the new folder " + folder + "; left to it", REFUSED);
        }
        state = TaskState.held(folder, expected);
      }
      switch (state.next()) {
        case NOTHING -> {
          out.println(label + ": completed already");
          out.flush();
          return 0;
        }
        case REFUSE -> {
          return refuse(err, label + ": " + state.detail() + " (left as it is; move the folder away to start it "
              + "afresh)", 1);
        }
        case START -> { // a task's folder is created empty, or holds only an earlier attempt before its run
          try {
            RunDirectory.checkFresh(folder, TaskState.BEFORE_THE_RUN);
          } catch (InputException e) {
            return refuse(err, label + ": " + e.getMessage(), REFUSED);
          }
        }
        default -> { }
      }
      return attempt(t, folder, state, threads, label, cli.entry(), out, err);
    } catch (IOException e) {
      throw new UncheckedIOException(folder + ": " + e.getMessage(), e);
    } finally {
      if (lock != null) {
        lock.close();
      }
    }
  }

  /** The refusal of a stale task: what differs, and the two ways on. */
  static String stale(String label, TaskState state, Path folder) {
    return label + ": " + state.detail() + "; move " + folder + " away, or give --rerun-stale to run it afresh "
        + "(the folder is kept as " + folder.getFileName() + ".stale-<k>)";
  }

  private static Optional<FolderLock> lock(Path folder) {
    try {
      return FolderLock.tryTake(folder.resolve(TaskState.LOCK));
    } catch (IOException e) {
      throw new InputException(folder + ": cannot lock the task (" + e.getMessage() + ")");
    }
  }

  /** Renames {@code folder} to {@code <name>.stale-<k>} beside it, k the first free number; returns the new path. */
  private static Path moveAside(Path folder) throws IOException {
    for (int k = 1; ; k++) {
      Path aside = folder.resolveSibling(folder.getFileName() + ".stale-" + k);
      if (!Files.exists(aside)) {
        return Files.move(folder, aside, java.nio.file.StandardCopyOption.ATOMIC_MOVE);
      }
    }
  }

  private static int refuse(PrintWriter err, String line, int status) {
    err.println(Messages.oneLine(line));
    err.flush();
    return status;
  }

  /** The attempt itself, under the task's lock: task.json running, the optimizer, the replay, task.json's end. */
  private static int attempt(SweepTask t, Path folder, TaskState state, int threads, String label,
      TaskCommands.Entry swimOptimize, PrintWriter out, PrintWriter err) throws IOException {
    RunDirectory.removeLeftoversOf(folder, List.of(TaskState.ATTEMPT, TaskState.EVAL));
    long start = System.nanoTime();
    TaskState.Attempt.of(t, "running", -1, "").write(folder);
    // A SIGTERM or Ctrl-C ends the JVM once every shutdown hook returns: this one waits until the attempt's last
    // record is written, so task.json never says "running" for a process that has ended.
    CountDownLatch recorded = new CountDownLatch(1);
    Thread hook = new Thread(() -> {
      try {
        recorded.await(FINISH_SECONDS, TimeUnit.SECONDS);
      } catch (InterruptedException ignored) {
        // going down anyway
      }
    }, "swim-task-record");
    Runtime.getRuntime().addShutdownHook(hook);
    int status = 1;
    String message = "";
    try {
      ByteArrayOutputStream errors = new ByteArrayOutputStream();
      try (FileOutputStream file = new FileOutputStream(folder.resolve(TaskState.LOG).toFile(), true);
          PrintStream log = new PrintStream(file, true, StandardCharsets.UTF_8);
          PrintStream logAndErrors = new PrintStream(new Tee(file, errors), true, StandardCharsets.UTF_8)) {
        status = 0;
        if (state.next() != TaskState.Next.EVALUATE) {
          List<String> args = new ArrayList<>();
          if (state.next() == TaskState.Next.RESUME) {
            args.addAll(List.of("--resume", folder.toString()));
          } else {
            args.addAll(t.optimizeArguments());
            args.addAll(List.of("--out", folder.toString()));
          }
          args.addAll(List.of("--threads", Integer.toString(threads), "--quiet"));
          log.println("== " + Instant.now() + " swim-optimize " + String.join(" ", args));
          status = swimOptimize.execute(log, logAndErrors, args.toArray(new String[0]));
        }
        if (status == 0) {
          List<String> args = new ArrayList<>(List.of("evaluate"));
          args.addAll(t.evaluateArguments(folder.resolve("params.csv")));
          log.println("== " + Instant.now() + " swim-optimize " + String.join(" ", args));
          ByteArrayOutputStream json = new ByteArrayOutputStream();
          try (PrintStream jsonOut = new PrintStream(json, true, StandardCharsets.UTF_8)) {
            status = swimOptimize.execute(jsonOut, logAndErrors, args.toArray(new String[0]));
          }
          if (status == 0) {
            AtomicFiles.writeBytes(folder.resolve(TaskState.EVAL), json.toByteArray());
          }
        }
      }
      message = lastLine(errors.toString(StandardCharsets.UTF_8));
    } catch (RuntimeException e) {
      status = 1;
      message = Messages.oneLine(e.getClass().getSimpleName() + ": " + e.getMessage());
      throw e;
    } finally {
      if (status != 0 && shuttingDown()) {
        status = Optimization.INTERRUPTED; // whatever failed, it failed because the JVM is going down
      }
      String outcome = status == 0 ? "completed" : status == Optimization.INTERRUPTED ? "interrupted" : "failed";
      TaskState.Attempt.of(t, outcome, status, status == 0 || status == Optimization.INTERRUPTED ? "" : message)
          .write(folder);
      recorded.countDown();
      try {
        Runtime.getRuntime().removeShutdownHook(hook);
      } catch (IllegalStateException shutdownUnderway) {
        // the hook runs, and returns now that the record is written
      }
    }
    double seconds = (System.nanoTime() - start) / 1e9;
    if (status == 0) {
      out.printf(Locale.ROOT, "%s: completed, cost %s (%.1f s)%n", label, cost(folder), seconds);
    } else if (status == Optimization.INTERRUPTED) {
      out.printf(Locale.ROOT, "%s: interrupted after %.1f s (the next call resumes it)%n", label, seconds);
    } else {
      err.printf(Locale.ROOT, "%s: FAILED (exit %d): %s (log: %s)%n", label, status, message,
          folder.resolve(TaskState.LOG));
    }
    out.flush();
    err.flush();
    return status == 0 ? 0 : status == Optimization.INTERRUPTED ? status : 1;
  }

  /** Whether the JVM is shutting down (a hook cannot be added then). */
  private static boolean shuttingDown() {
    Thread probe = new Thread(() -> { });
    try {
      Runtime.getRuntime().addShutdownHook(probe);
      Runtime.getRuntime().removeShutdownHook(probe);
      return false;
    } catch (IllegalStateException e) {
      return true;
    }
  }

  private static String cost(Path folder) {
    try {
      return Numbers.brief(EvaluationRecord.read(folder.resolve(TaskState.EVAL)).cost());
    } catch (IOException | RuntimeException e) {
      return "?";
    }
  }

  private static String lastLine(String text) {
    String[] lines = text.strip().split("\\R");
    return lines.length == 0 ? "" : Messages.oneLine(lines[lines.length - 1]);
  }

  /** Writes to the log and keeps a copy of the error lines. */
  private static final class Tee extends OutputStream {
    private final OutputStream a;
    private final OutputStream b;

    Tee(OutputStream a, OutputStream b) {
      this.a = a;
      this.b = b;
    }

    @Override
    public void write(int c) throws IOException {
      a.write(c);
      b.write(c);
    }

    @Override
    public void write(byte[] bytes, int off, int len) throws IOException {
      a.write(bytes, off, len);
      b.write(bytes, off, len);
    }

    @Override
    public void flush() throws IOException {
      a.flush();
      b.flush();
    }

    @Override
    public void close() {
      // the file is closed by its owner
    }
  }
}
