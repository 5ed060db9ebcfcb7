package org.swim2d.optimize.run;

import static org.swim2d.optimize.run.ResumedHistory.sorted;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.search.Evaluation;
import org.swim2d.search.GenerationStats;
import org.swim2d.search.RestartResult;
import org.swim2d.search.RestartState;
import org.swim2d.search.ResumePoint;
import org.swim2d.search.SearchListener;
import org.swim2d.search.SearchResult;
import org.swim2d.search.StopReason;

/**
 * Keeps a run folder a checkpoint of the search it watches, so a run killed at any moment resumes from the last
 * complete generation: run.json when the run starts (status running), a flushed history.csv row and the
 * restart's state file after every generation (in that order, on a writer thread of their own so no worker waits
 * for the disk: {@link CheckpointWriter}), params.csv and run.json after every completed
 * restart (and run.json's progress at most once a second), and everything at the end ({@link #finish}). The
 * command line and the GUI's Optimize panel both run through here, so their folders are the same.
 *
 * @implNote Listener calls arrive serialized (the search's contract); {@link #finish} comes after the search.
 */
public final class RunJournal implements SearchListener, AutoCloseable {
  /** The least time between two progress rewrites of run.json. */
  private static final long PROGRESS_NANOS = 1_000_000_000L;

  private final RunDirectory dir;
  private final RunRecord record;
  private final Evaluator evaluator;
  private final RunTimes.Clock clock;
  private final RunTimes before;
  private final List<RestartResult> done;
  private final Map<Integer, RestartResult> running = new TreeMap<>();
  private final List<GenerationStats> rows;
  private final HistoryLog log;
  private final CheckpointWriter checkpoints;
  /** Each running restart's sum of its history rows so far (a resumed one's from its kept rows). */
  private final Map<Integer, java.security.MessageDigest> rowSums = new TreeMap<>();
  /** Each completed restart's sum of its rows, for run.json. */
  private final Map<Integer, String> doneSums = new TreeMap<>();
  private long lastProgress = System.nanoTime();
  /** Whether the experiment has requirements: history.csv's violation column, the first feasible point. */
  private final boolean constrained;
  /** The run's identity ({@link RunRecord#identity()}), in every checkpoint. */
  private final String identity;
  private FirstFeasible firstFeasible;
  /** What the search was told of the winner, from {@link #finish}'s replays. */
  private Evaluation told;

  /**
   * Starts the journal of a new run ({@code resume} empty) or of a resumed one: rewrites history.csv with the
   * rows the resume keeps (those of completed restarts, and of the others up to their checkpoint) and writes
   * run.json with status running.
   *
   * @param history the earlier run's rows (empty for a new run)
   * @param before the earlier sessions' times (null for a new run); the new times add to them
   */
  public RunJournal(RunDirectory dir, RunRecord record, Evaluator evaluator, ResumePoint resume,
      List<GenerationStats> history, RunTimes before) {
    this(dir, record, evaluator, resume, history, before, null);
  }

  /**
   * As above, with the first feasible point the earlier sessions recorded (null if none): kept if the kept rows
   * still hold its generation, else found again in them.
   */
  public RunJournal(RunDirectory dir, RunRecord record, Evaluator evaluator, ResumePoint resume,
      List<GenerationStats> history, RunTimes before, FirstFeasible earlier) {
    this.dir = Objects.requireNonNull(dir, "dir");
    this.record = Objects.requireNonNull(record, "record");
    this.evaluator = Objects.requireNonNull(evaluator, "evaluator");
    this.clock = RunTimes.start();
    this.before = before;
    this.done = new ArrayList<>(resume.completed());
    this.rows = new ArrayList<>(ResumedHistory.kept(history, resume));
    this.constrained = record.experiment().hasGoals();
    this.identity = record.identity();
    for (GenerationStats g : sorted(rows)) {
      if (firstFeasible == null) {
        noteFeasible(g, earlier != null && earlier.restart() == g.restart() && earlier.generation() == g.generation()
            ? earlier.seconds() : before == null ? 0 : before.wallSeconds());
      }
    }
    for (RestartState s : resume.interrupted()) {
      running.put(s.restart(), progress(s));
    }
    for (GenerationStats g : sorted(rows)) {
      if (resume.completed().stream().noneMatch(r -> r.restart() == g.restart())) {
        Digests.add(rowSums.computeIfAbsent(g.restart(), k -> Digests.sha256()), g);
      }
    }
    for (RestartResult r : resume.completed()) {
      doneSums.put(r.restart(), Digests.rows(sorted(rows).stream().filter(g -> g.restart() == r.restart()).toList()));
    }
    // run.json first, on this thread: a folder this program started a run in always holds it, so one without it
    // is a folder a run has not written yet (nothing in it is the run's).
    writeRunInfo(RunOutcome.RUNNING, false);
    this.log = dir.openHistory(sorted(rows), constrained);
    this.checkpoints = new CheckpointWriter(dir);
  }

  @Override
  public void onGeneration(GenerationStats stats) {
    if (firstFeasible == null && constrained && stats.feasible()) {
      noteFeasible(stats, times().wallSeconds());
    }
    rows.add(stats);
    Digests.add(rowSums.computeIfAbsent(stats.restart(), k -> Digests.sha256()), stats);
    checkpoints.write(() -> log.append(stats));
  }

  @Override
  public void onCheckpoint(RestartState state) {
    java.security.MessageDigest sum = rowSums.computeIfAbsent(state.restart(), k -> Digests.sha256());
    checkpoints.offer(new SavedState(state, Digests.sofar(sum), identity));
    running.put(state.restart(), progress(state));
    if (System.nanoTime() - lastProgress >= PROGRESS_NANOS) {
      writeRunInfo(RunOutcome.RUNNING);
    }
  }

  @Override
  public void onRestartDone(RestartResult r) {
    if (!r.completed()) {
      return;
    }
    done.add(r);
    running.remove(r.restart());
    java.security.MessageDigest sum = rowSums.remove(r.restart());
    doneSums.put(r.restart(), Digests.sofar(sum == null ? Digests.sha256() : sum));
    SearchResult so = new SearchResult(done, true);
    double[] best = so.bestVector();
    Map<String, String> metadata = record.metadata(so.best().orElseThrow());
    checkpoints.write(() -> dir.writeParams(record.character().layout(), best, metadata));
    writeRunInfo(RunOutcome.RUNNING);
    // after its last state and the run.json that keeps it
    checkpoints.write(() -> CheckpointSlots.delete(dir.folder(), r.restart()));
  }

  /**
   * The final files: params.csv of the winner, history.csv in restart order, run.json (completed, or
   * interrupted with the checkpoints kept for {@code --resume}) with the winner's replayed cost terms, and
   * convergence.png. Returns the winner's evaluation, or null if nothing was evaluated.
   */
  public EpisodeResult finish(SearchResult result, String plotTitle) {
    checkpoints.drain();
    checkpoints.close();
    log.close();
    EpisodeResult best = null;
    Map<String, Double> terms = Map.of();
    Map<String, Object> goals = Map.of();
    if (result.best().isPresent()) {
      WinnerReplay winner = WinnerReplay.of(evaluator, result.bestVector());
      best = winner.best();
      terms = winner.terms();
      goals = winner.goals();
      told = winner.told();
      dir.writeParams(record.character().layout(), result.bestVector(), record.metadata(result.best().get()));
    }
    List<GenerationStats> ordered = sorted(rows);
    dir.writeHistory(ordered, constrained);
    RunJson.write(dir.folder(), RunInfo.of(record.subject(), record.search(), RunOutcome.of(result, terms, goals,
        result.interrupted() ? RunOutcome.INTERRUPTED : RunOutcome.COMPLETED).withFirstFeasible(firstFeasible),
        times()), historySum(), true);
    if (plotTitle != null) {
      dir.writePlot(ordered, plotTitle);
    }
    if (!result.interrupted()) {
      result.restarts().forEach(r -> CheckpointSlots.delete(dir.folder(), r.restart()));
    }
    return best;
  }

  /**
   * After a search that failed (an internal error): run.json says how far it got, with status interrupted, so no
   * reader takes a run whose process has ended for a running one; the checkpoints stay for {@code --resume}.
   * A failure to write is added to {@code failure} rather than hiding it (the writer's own failure, which its
   * drain throws again, only once). Returns whether run.json now says interrupted (false when it could not be
   * written, e.g. on a full disk: it still says running, which readers take for a run that was killed).
   */
  public boolean abort(RuntimeException failure) {
    for (Runnable step : List.<Runnable>of(checkpoints::drain, checkpoints::close, log::close)) {
      attempt(step, failure);
    }
    return attempt(() -> writeRunInfo(RunOutcome.INTERRUPTED, true), failure);
  }

  /** Runs {@code step}; a failure of it is added to {@code failure} unless it is that one. */
  private static boolean attempt(Runnable step, RuntimeException failure) {
    try {
      step.run();
      return true;
    } catch (RuntimeException e) {
      if (!related(e, failure)) {
        failure.addSuppressed(e);
      }
      return false;
    }
  }

  /** Whether {@code e} is {@code failure}, in its cause chain or already suppressed by it. */
  private static boolean related(Throwable e, Throwable failure) {
    for (Throwable c = failure; c != null; c = c.getCause()) {
      if (c == e) {
        return true;
      }
    }
    for (Throwable s : failure.getSuppressed()) {
      if (s == e) {
        return true;
      }
    }
    return false;
  }

  /**
   * Records {@code g} as the first feasible point if the experiment has requirements and its restart's best meets
   * them: the evaluations count the completed earlier restarts' (they ran one after another).
   */
  private void noteFeasible(GenerationStats g, double seconds) {
    if (!constrained || !g.feasible() || g.evaluations() < 1) {
      return;
    }
    long earlier = done.stream().filter(r -> r.restart() < g.restart()).mapToLong(RestartResult::evaluations).sum();
    firstFeasible = new FirstFeasible(earlier + g.evaluations(), seconds, g.restart(), g.generation());
  }

  /** When the requirements first held, or null (not yet, or none). */
  public FirstFeasible firstFeasible() {
    return firstFeasible;
  }

  /**
   * What the search was told of the winner, replayed by {@link #finish} (null before it, or if nothing was
   * evaluated): for an experiment of requirements the step check's worse of the two steps ({@link StepCheck#told}),
   * which is what a deterministic replay must give again, not the episode at the run's step alone.
   */
  public Evaluation told() {
    return told;
  }

  /** Every row so far, by restart then generation. */
  public List<GenerationStats> rows() {
    return sorted(rows);
  }

  @Override
  public void close() {
    checkpoints.drain();
    checkpoints.close();
    log.close();
  }

  /** run.json's progress, a snapshot taken now, written on the writer thread (atomic, not forced to the disk). */
  private void writeRunInfo(String status) {
    RunInfo info = snapshot(status);
    String history = historySum();
    checkpoints.write(() -> RunJson.write(dir.folder(), info, history, false));
    lastProgress = System.nanoTime();
  }

  /** run.json's progress, written now on this thread (the writer has stopped), forced to the disk if durable. */
  private void writeRunInfo(String status, boolean durable) {
    RunJson.write(dir.folder(), snapshot(status), historySum(), durable);
  }

  /** The sum of the completed restarts' rows for run.json (null while none has completed). */
  private String historySum() {
    return doneSums.isEmpty() ? null : Digests.completed(doneSums);
  }

  private RunInfo snapshot(String status) {
    List<RestartResult> all = new ArrayList<>(done);
    all.addAll(running.values());
    return RunInfo.of(record.subject(), record.search(),
        RunOutcome.of(new SearchResult(all, true), Map.of(), status).withFirstFeasible(firstFeasible), times());
  }

  private RunTimes times() {
    return clock.stop().after(before);
  }

  /** How far a checkpointed restart got, as run.json lists it (not completed). */
  private static RestartResult progress(RestartState s) {
    var e = s.engine();
    return new RestartResult(s.restart(), s.seed(), s.population(), s.best().evaluation().value(), s.best().x(),
        s.best().evaluation().constraints(), Math.max(1, e.evaluations()), (int) e.iteration(), s.penalised(),
        s.undefined(), StopReason.INTERRUPTED, List.of(), s.causes());
  }
}
