package org.swim2d.search;

import java.util.List;
import java.util.Optional;

/**
 * K independent restarts, each seeded from the run seed and its index ({@link CmaesSearch#restartSeed}), with the
 * same σ_0 and generation cap; with {@code ipop}, restart k has population λ 2^k (IPOP, Auger and Hansen 2005,
 * here with a fixed K and all restarts at once). Nothing depends on how another restart went, so they all run at
 * the same time.
 *
 * @param seed the run seed
 * @param population λ of restart 0
 * @param sigma σ_0
 * @param iterations the generation cap
 * @param restarts K
 * @param ipop double λ at each restart
 */
record IndependentRestarts(long seed, int population, double sigma, int iterations, int restarts,
    boolean ipop) implements RestartStrategy {

  @Override
  public boolean sequential() {
    return false;
  }

  @Override
  public Optional<RestartPlan> plan(int restart, List<RestartResult> earlier) {
    if (restart >= restarts) {
      return Optional.empty();
    }
    long lambda = !ipop ? population : restart > 30 ? Long.MAX_VALUE : (long) population << restart;
    if (lambda > SearchSettings.MAX_POPULATION) {
      throw new IllegalArgumentException("population of restart " + restart + " exceeds "
          + SearchSettings.MAX_POPULATION);
    }
    return Optional.of(RestartPlan.independent(restart, CmaesSearch.restartSeed(seed, restart), (int) lambda, sigma,
        iterations));
  }
}
