package org.swim2d.search;

import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * A restart of a checkpointed engine after a complete generation: the engine's state and everything the search
 * keeps beside it. Written to the run folder after every generation; {@code --resume} continues from it as if the
 * run had never stopped.
 *
 * @param restart restart index k
 * @param seed the restart's seed (checked against the settings on resume)
 * @param population λ (checked likewise)
 * @param engine the {@link HansenCma} state
 * @param penalised evaluations so far whose cost was NaN or infinite
 * @param undefined those of them whose cost was NaN ({@link RestartResult#undefined()})
 * @param best the restart's best evaluation so far and its vector (by {@link Evaluation#ORDER})
 * @param recent the best values of its last generations, newest first, for the {@link Stagnation} test (empty
 *     when it is off)
 * @param transform the {@link ValueTransform}'s state (empty for the identity)
 * @param plan how the restart was set up (BIPOP's schedule included), checked on resume; null in a checkpoint
 *     written before plans existed (then the settings' plan for its index)
 * @param causes the penalised evaluations so far by cause ({@link RestartResult#causes})
 * @param infeasibleStreak once the best is feasible, the generations in a row, up to the last, that sampled no
 *     feasible candidate (0 before); more than the stagnation window of them end the restart
 */
public record RestartState(int restart, long seed, int population, CmaState engine, long penalised,
    long undefined, Incumbent best, List<Double> recent, List<Double> transform, RestartPlan plan,
    Map<String, Long> causes, int infeasibleStreak) {
  public RestartState {
    causes = Causes.copy(causes, penalised);
    Objects.requireNonNull(engine, "engine");
    Objects.requireNonNull(best, "best");
    recent = List.copyOf(recent);
    transform = List.copyOf(transform);
    if (restart < 0 || population != engine.lambda() || penalised < 0 || undefined < 0 || undefined > penalised
        || infeasibleStreak < 0 || infeasibleStreak > 0 && !best.evaluation().feasible()) {
      throw new IllegalArgumentException("inconsistent restart state " + restart);
    }
    if (plan != null && (plan.restart() != restart || plan.seed() != seed || plan.population() != population)) {
      throw new IllegalArgumentException("restart state " + restart + " does not match its plan");
    }
  }

  /** A state without an infeasible streak (none, or a checkpoint written before it was kept: 0). */
  public RestartState(int restart, long seed, int population, CmaState engine, long penalised, long undefined,
      Incumbent best, List<Double> recent, List<Double> transform, RestartPlan plan, Map<String, Long> causes) {
    this(restart, seed, population, engine, penalised, undefined, best, recent, transform, plan, causes, 0);
  }

  /** A state without causes counted. */
  public RestartState(int restart, long seed, int population, CmaState engine, long penalised, long undefined,
      Incumbent best, List<Double> recent, List<Double> transform, RestartPlan plan) {
    this(restart, seed, population, engine, penalised, undefined, best, recent, transform, plan, Map.of());
  }

  /**
   * A checkpoint of the identity transform without stagnation window or plan (the format before they existed):
   * the best is the engine's own.
   */
  public RestartState(int restart, long seed, int population, CmaState engine, long penalised, long undefined) {
    this(restart, seed, population, engine, penalised, undefined, engineBest(engine), List.of(), List.of(), null);
  }

  /** {@link #RestartState(int, long, int, CmaState, long, long)} with no undefined costs counted. */
  public RestartState(int restart, long seed, int population, CmaState engine, long penalised) {
    this(restart, seed, population, engine, penalised, 0);
  }

  private static Incumbent engineBest(CmaState engine) {
    if (engine.bestX().isEmpty()) {
      throw new IllegalArgumentException("a checkpoint after no generation");
    }
    return new Incumbent(engine.bestX(), Evaluation.of(engine.bestCost()));
  }
}
