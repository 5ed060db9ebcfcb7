package org.swim2d.search;

import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * What one restart found: its best-ever sampled vector and cost, and how it got there. Values compare bit for
 * bit (boxed doubles), so equal results mean identical searches. Completed restarts are what a run folder
 * stores for resume.
 *
 * @param restart restart index k, from 0
 * @param seed seed of this restart's generator (java.util.Random for HANSEN, a MersenneTwister for COMMONS)
 * @param population offspring per generation λ
 * @param bestCost the objective value of the best evaluation ({@link Evaluation#ORDER}: feasible first; non-finite
 *     costs count as {@link CmaesSearch#NON_FINITE_PENALTY})
 * @param bestX the vector that gave {@code bestCost}; the first one evaluated if several tie
 * @param bestConstraints its constraint values g_i (g_i &lt;= 0 holds); empty for an unconstrained problem (and in
 *     run folders written before constraints existed)
 * @param evaluations objective calls, the final mean (HANSEN) or the initial guess (COMMONS) included
 * @param generations complete generations (the initial guess is not one)
 * @param penalised evaluations whose cost was NaN or infinite
 * @param undefined those of them whose cost was NaN: the objective could not evaluate the candidate at all (for a
 *     swimmer, a body that cannot be built), as opposed to an evaluation that diverged (infinite)
 * @param causes the penalised evaluations by the cause the problem gave ({@link Evaluation#cause}), words sorted;
 *     those without a cause are not in it (empty in run folders written before causes were counted)
 * @param stop why the restart ended
 * @param stopConditions the words of the stop conditions that ended it ({@link StopCondition#message()}: Hansen's
 *     CMA-ES wording, with iteration and evaluation count), for people; empty for an interrupted restart (and
 *     for a Commons restart of a run folder written before Commons had an engine of its own); code reads
 *     {@code stop}
 */
public record RestartResult(
    int restart, long seed, int population, double bestCost, List<Double> bestX, List<Double> bestConstraints,
    long evaluations, int generations, long penalised, long undefined, StopReason stop,
    List<String> stopConditions, Map<String, Long> causes) {

  public RestartResult {
    causes = Causes.copy(causes, penalised);
    bestX = List.copyOf(Objects.requireNonNull(bestX, "bestX"));
    bestConstraints = bestConstraints == null ? List.of() : List.copyOf(bestConstraints); // absent before them
    stopConditions = stopConditions == null ? List.of() : List.copyOf(stopConditions); // absent before format 2
    Objects.requireNonNull(stop, "stop");
    if (restart < 0 || population < 2 || evaluations < 1 || generations < 0 || penalised < 0 || undefined < 0
        || undefined > penalised) {
      throw new IllegalArgumentException("inconsistent restart result " + restart);
    }
    if (Double.isNaN(bestCost) || bestX.isEmpty()) {
      throw new IllegalArgumentException("restart " + restart + " has no best vector");
    }
  }

  /** A result without causes counted. */
  public RestartResult(int restart, long seed, int population, double bestCost, List<Double> bestX,
      List<Double> bestConstraints, long evaluations, int generations, long penalised, long undefined,
      StopReason stop, List<String> stopConditions) {
    this(restart, seed, population, bestCost, bestX, bestConstraints, evaluations, generations, penalised, undefined,
        stop, stopConditions, Map.of());
  }

  static RestartResult of(int restart, long seed, int population, Incumbent best, long evaluations,
      int generations, long penalised, long undefined, Map<String, Long> causes, StopReason stop,
      List<String> stopConditions) {
    return new RestartResult(restart, seed, population, best.evaluation().value(), best.x(),
        best.evaluation().constraints(), evaluations, generations, penalised, undefined, stop, stopConditions,
        causes);
  }

  /** The best evaluation: its value and constraint values. */
  public Evaluation best() {
    return new Evaluation(bestCost, bestConstraints);
  }

  /** The best vector as an array (a fresh copy). */
  public double[] bestVector() {
    return bestX.stream().mapToDouble(Double::doubleValue).toArray();
  }

  /**
   * Whether it ended without settling: a standard deviation grown past TolUpX, or a population that stayed off the
   * feasible side for more than the stagnation window after the best was feasible.
   */
  public boolean diverged() {
    return stopConditions.stream().anyMatch(w -> w.startsWith(HansenCma.TOL_UP_X_WORDS)
        || w.startsWith(RestartRun.NO_FEASIBLE_WORDS));
  }

  /** Whether this restart ran to its end (it is kept on resume). */
  public boolean completed() {
    return stop != StopReason.INTERRUPTED;
  }

  /**
   * True if this one wins over {@code other}: the better best evaluation ({@link Evaluation#ORDER}: feasible first),
   * then the lower cost by {@link Double#compare}, then the lower restart index.
   */
  public boolean beats(RestartResult other) {
    int byOrder = Evaluation.ORDER.compare(best(), other.best());
    if (byOrder != 0) {
      return byOrder < 0;
    }
    int byCost = Double.compare(bestCost, other.bestCost);
    return byCost < 0 || (byCost == 0 && restart < other.restart);
  }
}
