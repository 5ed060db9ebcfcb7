package org.swim2d.optimize.sweep;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.Locale;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.InputFiles;
import org.swim2d.control.base.Messages;
import org.swim2d.optimize.io.AtomicFiles;
import org.swim2d.optimize.io.FolderLock;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.run.EvaluationRecord;
import org.swim2d.optimize.run.RunDirectory;
import org.swim2d.optimize.run.RunInfo;
import org.swim2d.optimize.run.RunJson;
import org.swim2d.optimize.run.RunMatch;

/**
 * How far a task got, read from its run folder alone (so any process, on any machine, reads the same):
 * run.json (the optimizer's checkpoint), eval.json (the replay of the best vector, the task's last file) and
 * task.json (the last attempt's outcome, which alone tells a failure).
 *
 * @param status what collect reports
 * @param next what the next attempt does
 * @param detail why, in words (empty when completed)
 */
public record TaskState(Status status, Next next, String detail) {
  /** The replay of the best vector: {@code evaluate --json} of params.csv. */
  public static final String EVAL = "eval.json";
  /** The last attempt: {@link Attempt}. */
  public static final String ATTEMPT = "task.json";
  /** What the optimizer printed, every attempt appended. */
  public static final String LOG = "task.log";
  /** Held by the process that runs the task (its attempt, the optimization and the replay). */
  public static final String LOCK = ".task.lock";
  /**
   * What a sweep keeps in a task's run folder beside the run before the run has started (task.json, task.log and
   * the task's lock), which the optimize command never writes and so tolerates in a new run folder.
   */
  public static final java.util.Set<String> BEFORE_THE_RUN = java.util.Set.of(ATTEMPT, LOG, LOCK);

  private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
  private static final ObjectMapper STRICT = new ObjectMapper()
      .enable(com.fasterxml.jackson.databind.DeserializationFeature.FAIL_ON_TRAILING_TOKENS);

  /** A task's state as results.csv names it. */
  public enum Status {
    /** The run completed and its replay is written. */
    COMPLETED,
    /** Stopped (Ctrl-C, a kill, a lost machine) before it completed: the next call resumes it. */
    INTERRUPTED,
    /** Its last attempt failed, or its run record cannot be read. */
    FAILED,
    /** Never started (or stopped before its run wrote anything). */
    MISSING,
    /** Its folder holds a run of other settings than the task's (another character file, option or version). */
    STALE,
    /** A process is running it now (it holds the task's lock). */
    RUNNING;

    public String text() {
      return name().toLowerCase(Locale.ROOT);
    }
  }

  /** What an attempt has to do. */
  public enum Next {
    /** Completed: nothing. */
    NOTHING,
    /** The run completed but its replay was not written. */
    EVALUATE,
    /** run.json says interrupted: {@code --resume}. */
    RESUME,
    /** No run.json: a fresh start. */
    START,
    /** run.json cannot be read: a person must look (nothing is overwritten). */
    REFUSE,
    /** A run of other settings: refused, or with {@code --rerun-stale} moved aside and started afresh. */
    STALE,
    /** Another process runs it: left to that process. */
    LOCKED
  }

  /**
   * task.json: the outcome of a task's last attempt.
   *
   * @param task the task ID
   * @param name the task's name
   * @param outcome {@code running}, {@code completed}, {@code interrupted} or {@code failed}
   * @param exit the optimize command's exit status (-1 while running)
   * @param message the error line of a failure, else empty
   * @param time when it was written, ISO-8601
   */
  public record Attempt(int task, String name, String outcome, int exit, String message, String time) {
    public static Attempt of(SweepTask t, String outcome, int exit, String message) {
      return new Attempt(t.id(), t.name(), outcome, exit, message, Instant.now().toString());
    }

    public void write(Path folder) {
      try {
        AtomicFiles.writeBytes(folder.resolve(ATTEMPT), JSON.writeValueAsBytes(this));
      } catch (JsonProcessingException e) {
        throw new UncheckedIOException(e);
      }
    }

    static Attempt read(Path folder) {
      Path f = folder.resolve(ATTEMPT);
      if (!Files.isRegularFile(f)) {
        return null;
      }
      try {
        return JSON.readValue(InputFiles.read(f, "a task record", InputFiles.MIB), Attempt.class);
      } catch (IOException | InputException e) {
        return null; // a task.json is advice; run.json decides
      }
    }

    boolean failed() {
      return "failed".equals(outcome);
    }
  }

  /** The state of the run folder {@code folder}, as any process reads it (none of its settings checked). */
  public static TaskState of(Path folder) {
    return of(folder, null);
  }

  /**
   * The state of task folder {@code folder} as any process reads it: running if a process holds the task's lock,
   * else what its files say, a run of other settings than {@code expected} (if given) being stale.
   */
  public static TaskState of(Path folder, RunMatch expected) {
    if (FolderLock.isHeld(folder.resolve(LOCK))) {
      return new TaskState(Status.RUNNING, Next.LOCKED, "running in another process (it holds " + LOCK + ")");
    }
    return held(folder, expected);
  }

  /** The state of {@code folder} for the process that holds the task's lock (no other process writes it). */
  public static TaskState held(Path folder, RunMatch expected) {
    Attempt last = Attempt.read(folder);
    String failure = last != null && last.failed() ? "failed: " + last.message() : null;
    // "running" in task.json while no process holds the task: that attempt's process was killed.
    boolean killed = last != null && "running".equals(last.outcome());
    if (!Files.exists(folder.resolve(RunDirectory.RUN_JSON))) {
      return failure != null ? new TaskState(Status.FAILED, Next.START, failure)
          : new TaskState(Status.MISSING, Next.START, !Files.isDirectory(folder) ? "not started"
              : killed ? "its last attempt was killed before the run's first record" : "no run.json: stopped "
                  + "before its first checkpoint");
    }
    RunInfo info;
    try {
      info = RunJson.read(folder);
    } catch (InputException e) {
      return new TaskState(Status.FAILED, Next.REFUSE, e.getMessage());
    }
    String other = expected == null ? null : expected.firstDifference(info);
    if (other != null) {
      return new TaskState(Status.STALE, Next.STALE, "its folder holds a run of other settings: " + other);
    }
    // After the engine's per-generation checkpoints, run.json's status says the same; interrupted() stays true
    // until the run is done.
    if (info.outcome().interrupted()) {
      return new TaskState(failure != null ? Status.FAILED : Status.INTERRUPTED, Next.RESUME,
          failure != null ? failure : (killed ? "killed" : "interrupted") + " after " + info.outcome().evaluations()
              + " evaluations" + (info.outcome().bestCost() == null ? ""
                  : ", best so far " + Numbers.brief(info.outcome().bestCost())));
    }
    String replay = replayProblem(folder);
    if (replay != null) {
      return new TaskState(failure != null ? Status.FAILED : Status.INTERRUPTED, Next.EVALUATE,
          failure != null ? failure : "the run completed; the replay of its best vector " + replay
              + " (the next sweep call replays it)");
    }
    return new TaskState(Status.COMPLETED, Next.NOTHING, "");
  }

  /** The most bytes of an eval.json: one line of statistics and the body's slots. */
  static final long EVAL_BYTES = org.swim2d.optimize.run.EvaluationRecord.MAX_BYTES;

  /**
   * Why {@code folder}'s eval.json is not a replay this version wrote (missing, cut off, not its JSON), or null if
   * it is: an object with a numeric cost and terms, as {@code evaluate --json} prints it.
   */
  static String replayProblem(Path folder) {
    Path f = folder.resolve(EVAL);
    if (!Files.isRegularFile(f)) {
      return "(eval.json) is missing";
    }
    try {
      JsonNode eval = STRICT.readTree(InputFiles.read(f, "a replay", EVAL_BYTES));
      if (eval == null || !eval.isObject() || !eval.path("cost").isNumber() || !eval.path("terms").isObject()
          || !eval.path("steps").isIntegralNumber()) {
        return "(eval.json) is damaged (not the JSON of evaluate --json)";
      }
      EvaluationRecord.parse(eval); // and its type reads it whole (a requirement's entry too)
      return null;
    } catch (IllegalArgumentException e) {
      return "(eval.json) is damaged (" + Messages.value(firstLine(e.getMessage())) + ")";
    } catch (IOException | InputException e) {
      return "(eval.json) is damaged (" + Messages.value(firstLine(e.getMessage())) + ")";
    }
  }

  private static String firstLine(String message) {
    String m = String.valueOf(message);
    int nl = m.indexOf('\n');
    return nl < 0 ? m : m.substring(0, nl);
  }
}
