package org.swim2d.search;

import java.util.List;
import java.util.Optional;

/**
 * How a search restarts its engine: the plan of each restart (seed, population, σ_0, generation cap), on top of
 * the {@link Engine} interface, so any engine runs under any strategy. The parts: {@link IndependentRestarts}
 * (K seeded restarts, optionally with growing population, IPOP) and {@link Bipop}; {@link #of} picks the one the
 * settings name.
 */
interface RestartStrategy {
  /**
   * Whether a restart's plan depends on how the earlier ones ended; then the restarts run one after another
   * (each generation still in parallel), else all at once.
   */
  boolean sequential();

  /**
   * The plan of restart k, or empty when the strategy has no restart k.
   *
   * @param earlier the results of restarts 0..k-1, all completed, in order (read only by a sequential strategy;
   *     a parallel one may be given an empty list)
   */
  Optional<RestartPlan> plan(int restart, List<RestartResult> earlier);

  /** The strategy the settings name: BIPOP, IPOP, or K independent restarts. */
  static RestartStrategy of(SearchSettings s, int dimension) {
    int lambda = s.population() == 0 ? SearchSettings.defaultPopulation(dimension) : s.population();
    return s.bipop() ? new Bipop(s.seed(), lambda, s.sigma(), s.iterations(), s.restarts())
        : new IndependentRestarts(s.seed(), lambda, s.sigma(), s.iterations(), s.restarts(), s.ipop());
  }
}
