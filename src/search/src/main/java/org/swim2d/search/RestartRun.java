package org.swim2d.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;

/**
 * One restart: the ask/tell loop around an {@link Engine}, the same for every engine. Each ask's candidates are
 * evaluated on the {@link EvaluationPool} (a generation of {@link HansenCma} in parallel, Commons Math's single
 * candidates on this thread); a non-finite number becomes the penalty and is counted; the {@link ValueTransform}
 * turns the evaluations into the values the engine is told; the best evaluation ({@link Evaluation#ORDER}) and its
 * vector are kept. At each generation boundary the listener gets the row and, when the engine has one, the whole
 * state ({@link SearchListener#onCheckpoint}), from which a killed run continues bit for bit; then, before the
 * engine's own stop tests, the search's: its "enough" predicate, its budget of evaluations and of wall time, the
 * stagnation test. A cancel stops the restart before its next ask (a generation, or one Commons candidate).
 */
final class RestartRun {
  /** How the words of a restart begin that ended because its population stayed off the feasible side. */
  static final String NO_FEASIBLE_WORDS = "Stagnation: no feasible candidate";

  private final RestartPlan plan;
  private final SearchRun search;
  private final RestartState resumeFrom;
  private final long earlierEvaluations;
  private final Evaluation earlierBest;

  /**
   * @param earlierEvaluations the search's evaluations before this restart (when restarts run one after another)
   * @param earlierBest the best evaluation of the restarts before it, or null
   */
  RestartRun(RestartPlan plan, SearchRun search, RestartState resumeFrom, long earlierEvaluations,
      Evaluation earlierBest) {
    this.plan = plan;
    this.search = search;
    this.resumeFrom = resumeFrom;
    this.earlierEvaluations = earlierEvaluations;
    this.earlierBest = earlierBest;
  }

  /** The restart's result, or empty if it was cancelled before its first evaluation finished. */
  Optional<RestartResult> run() {
    if (search.stopRequested()) {
      return Optional.empty();
    }
    SearchSettings settings = search.settings();
    SearchSettings.Strategy strategy = settings.strategy();
    Tracker tracker;
    StopReason stop;
    List<String> words = List.of();
    try (Engine engine = resumeFrom == null ? strategy.start(plan, settings, search.dimension())
        : strategy.restore(plan, settings, resumeFrom.engine())) {
      tracker = new Tracker(resumeFrom == null ? search.transforms().start(plan, search.dimension())
          : search.transforms().restore(plan, search.dimension(), resumeFrom.transform()));
      if (resumeFrom != null) {
        tracker.resume(engine, resumeFrom);
      }
      List<StopCondition> conditions;
      try {
        conditions = loop(engine, tracker);
      } catch (Cancelled e) {
        conditions = null;
      }
      if (conditions == null) {
        stop = StopReason.INTERRUPTED;
      } else {
        stop = conditions.get(0).reason();
        words = conditions.stream().map(StopCondition::message).toList();
      }
    }
    if (tracker.evaluations == 0) {
      return Optional.empty();
    }
    RestartResult result = RestartResult.of(plan.restart(), plan.seed(), plan.population(), tracker.best,
        tracker.evaluations, tracker.generations, tracker.penalised, tracker.undefined, tracker.causes, stop, words);
    search.listener().onRestartDone(result);
    return Optional.of(result);
  }

  /**
   * Ask, evaluate, tell until the search's or the engine's stop tests hold; then the engine's final candidate, if
   * it wants one (Hansen's final mean, which competes for best-ever). For the default engine this is the original's
   * loop (docs/original.md section 8): generation g covers evaluations (g-1)·λ + 1 .. g·λ, the final mean comes
   * after.
   *
   * @return the stop conditions that ended it, in order
   */
  private List<StopCondition> loop(Engine engine, Tracker tracker) {
    List<StopCondition> stop;
    while (true) {
      if (tracker.atBoundary) {
        Optional<StopCondition> own = searchStop(tracker);
        if (own.isPresent()) {
          return List.of(own.get()); // the search's own stop: no final candidate
        }
      }
      if (!(stop = engine.stop()).isEmpty()) {
        break;
      }
      if (search.stopRequested()) {
        throw new Cancelled();
      }
      double[][] candidates = engine.ask();
      tracker.atBoundary = false;
      double sampledWith = engine.sigma();
      Evaluation[] evaluations = tracker.evaluateAll(candidates);
      if (engine.tell(tracker.transform.values(List.of(evaluations)))) {
        tracker.endGeneration(engine, sampledWith);
      }
    }
    Optional<double[]> last = engine.finalCandidate();
    if (last.isPresent()) {
      if (search.stopRequested()) {
        throw new Cancelled();
      }
      Evaluation[] e = tracker.evaluateAll(new double[][] {last.get()});
      engine.tellFinal(tracker.transform.values(List.of(e))[0]);
    }
    return stop;
  }

  /** The search's stop tests at a generation boundary, in order: enough, evaluations, wall time, stagnation. */
  private Optional<StopCondition> searchStop(Tracker t) {
    SearchSettings s = search.settings();
    long total = earlierEvaluations + t.evaluations;
    String where = " (iter=" + t.generations + ",eval=" + t.evaluations + ")";
    Stagnation stagnation = stagnation();
    boolean stagnated = stagnation.holds(t.recent);
    Evaluation best = t.best.evaluation();
    Evaluation searchBest = earlierBest != null && earlierBest.beats(best) ? earlierBest : best;
    if (search.enough().test(new SearchProgress(plan.restart(), t.generations, total, best, searchBest,
        stagnated, false, false))) {
      return Optional.of(new StopCondition(StopCriterion.ENOUGH, Double.NaN,
          "Enough: the search's predicate holds" + where));
    }
    if (s.maxEvaluations() > 0 && total >= s.maxEvaluations()) {
      return Optional.of(new StopCondition(StopCriterion.MAX_EVALUATIONS, s.maxEvaluations(),
          "MaxFunEvals: the search used its budget of " + s.maxEvaluations() + " evaluations" + where));
    }
    if (search.timeUp()) {
      return Optional.of(new StopCondition(StopCriterion.TIMEOUT, s.maxSeconds(),
          "Timeout: the search used its " + s.maxSeconds() + " s" + where));
    }
    if (stagnation.on() && t.infeasibleStreak > stagnation.generations()) {
      // A feasible best, then more than a window of generations without a feasible candidate: the constraint handler
      // had a whole window to bring the population back to the feasible side and did not (the augmented Lagrangian
      // doubles its penalties and, after ten such generations, looks for a feasible candidate again), so the restart
      // stagnates. Its feasible best did not settle, though: like a diverged restart it lets the next one start
      // (RestartResult#diverged).
      return Optional.of(new StopCondition(StopCriterion.STAGNATION, stagnation.generations(),
          NO_FEASIBLE_WORDS + " in the last " + t.infeasibleStreak + " generations, more than the window of "
              + stagnation.generations() + where));
    }
    if (stagnated) {
      return Optional.of(new StopCondition(StopCriterion.STAGNATION, stagnation.generations(),
          "Stagnation: the best " + (t.recentFeasible ? "value" : "total violation") + " improved by at most "
              + stagnation.tolerance() + " relative over the last " + stagnation.generations() + " generations"
              + where));
    }
    return Optional.empty();
  }

  /** The settings' stagnation test for this restart's dimension and population. */
  private Stagnation stagnation() {
    return search.settings().stagnation().of(search.dimension(), plan.population());
  }

  /**
   * Evaluations (the penalty for non-finite numbers, counting, best-ever vector, improvements reported in
   * evaluation order) and the per-generation report. Used from this restart's thread.
   */
  private final class Tracker {
    private final ValueTransform transform;
    private long evaluations;
    private int generations;
    private long penalised;
    private long undefined;
    private java.util.Map<String, Long> causes = java.util.Map.of();
    private Incumbent best;
    private List<Double> recent = List.of();
    /** Whether {@link #recent} holds objective values (the best feasible) or total violations (none yet). */
    private boolean recentFeasible;
    /** Once the best is feasible, the generations in a row, up to the last, without a feasible candidate. */
    private int infeasibleStreak;
    private boolean atBoundary;
    private final List<double[]> generationX = new ArrayList<>();
    private final List<Evaluation> generation = new ArrayList<>();

    Tracker(ValueTransform transform) {
      this.transform = transform;
    }

    /** Continues where a checkpoint left off. */
    void resume(Engine engine, RestartState s) {
      evaluations = engine.evaluations();
      generations = (int) engine.iteration();
      penalised = s.penalised();
      undefined = s.undefined();
      causes = s.causes();
      best = s.best();
      recent = s.recent();
      recentFeasible = best != null && best.evaluation().feasible(); // the window was pushed with this best
      infeasibleStreak = s.infeasibleStreak();
      atBoundary = true;
    }

    /** Candidates on the pool; throws {@link Cancelled} (and counts nothing) if a cancel cut them short. */
    Evaluation[] evaluateAll(double[][] xs) {
      Evaluation[] raw = search.pool().evaluations(search.problem(), xs, search::stopRequested);
      if (raw == null) {
        throw new Cancelled();
      }
      Evaluation[] counted = new Evaluation[raw.length];
      for (int k = 0; k < raw.length; k++) {
        counted[k] = count(xs[k], java.util.Objects.requireNonNull(raw[k], "an evaluation"));
      }
      return counted;
    }

    private Evaluation count(double[] x, Evaluation raw) {
      Evaluation e = raw;
      if (raw.nonFinite()) {
        e = raw.penalised();
        penalised++;
        if (Double.isNaN(raw.value())) { // could not be evaluated at all (e.g. a body that cannot be built)
          undefined++;
        }
        if (raw.cause() != null) {
          causes = Causes.sum(causes, java.util.Map.of(raw.cause(), 1L));
        }
      }
      evaluations++;
      generationX.add(x);
      generation.add(e);
      if (best == null || e.beats(best.evaluation())) {
        best = Incumbent.of(x, e);
        search.listener().onImprovement(plan.restart(), e.value(), x.clone());
      }
      return e;
    }

    /** The generation's row, the transform's update, then the checkpoint when the engine has one. */
    void endGeneration(Engine engine, double sigma) {
      generations = (int) engine.iteration();
      double value = best.evaluation().value();
      int feasibleCandidates = (int) generation.stream().filter(Evaluation::feasible).count();
      boolean sampledFeasible = feasibleCandidates > 0;
      search.listener().onGeneration(new GenerationStats(plan.restart(), generations, evaluations, value,
          median(generation), sigma, search.elapsedSeconds(), best.evaluation().violation(), feasibleCandidates));
      transform.update(new ValueTransform.Generation(generations, generationX, generation, engine.mean(),
          engine.sigma()));
      generationX.clear();
      generation.clear();
      // Until its best is feasible a restart stagnates on its best's total violation (a restart stuck short of the
      // requirements gives way to the next, larger one); from then on, on the best feasible value. The best is
      // kept feasible first, so the window changes over once, and starts afresh then. A generation without a
      // feasible candidate could not have improved the feasible best, so it is not counted: while the constraint
      // handler's coefficients grow, the mean may stay among infeasible candidates for tens of generations, and a
      // flat feasible best then says that the handler is not done, not that the objective settled.
      boolean feasible = best.evaluation().feasible();
      if (feasible != recentFeasible) {
        recent = List.of();
        recentFeasible = feasible;
      }
      if (!feasible || sampledFeasible) {
        recent = stagnation().push(recent, feasible ? value : best.evaluation().violation());
        infeasibleStreak = 0;
      } else {
        infeasibleStreak++; // bounded by the window (searchStop): the exemption is for a handler at work
      }
      atBoundary = true;
      engine.state().ifPresent(s -> search.listener().onCheckpoint(new RestartState(plan.restart(), plan.seed(),
          plan.population(), s, penalised, undefined, best, recent, transform.state(), plan, causes,
          infeasibleStreak)));
    }
  }

  private static double median(List<Evaluation> values) {
    double[] sorted = values.stream().mapToDouble(Evaluation::value).toArray();
    Arrays.sort(sorted);
    int n = sorted.length;
    return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
  }

  /** Ends a restart that was cancelled; carries no stack trace. */
  private static final class Cancelled extends RuntimeException {
    Cancelled() {
      super(null, null, false, false);
    }
  }
}
