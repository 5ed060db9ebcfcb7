package org.swim2d.search;

import java.util.List;
import java.util.Optional;

/**
 * BIPOP, after Hansen (2009), "Benchmarking a BI-population CMA-ES on the BBOB-2009 function testbed": restarts in
 * two interlaced regimes. The first run has the default population λ_def and σ_0. After it, each restart goes to
 * the regime that has used fewer evaluations so far (the large one on a tie; the first run counts for neither):
 *
 * <ul>
 *   <li>large population (IPOP): its j-th restart has λ = λ_def 2^j and σ_0, and the full generation cap;
 *   <li>small population: λ_s = ⌊λ_def (λ_l / (2 λ_def))^(u_1²)⌋ and σ_s = σ_0 10^(-2 u_2), u_1, u_2 uniform in
 *       [0, 1), λ_l the last large population; at most half the evaluations of the last large restart (as a
 *       generation cap, ⌊E_l / (2 λ_s)⌋, at least 1 and at most the cap).
 * </ul>
 *
 * The draws come from one generator ({@link JavaRandom}) seeded from the run seed and index -1
 * ({@link CmaesSearch#restartSeed}), drawn only when a small restart is planned, so the schedule is a function of
 * the run seed and the evaluations each restart used: deterministic, and sequential by nature (each restart's
 * generations still run in parallel). Its state is part of each restart's plan, so of every checkpoint. The search's
 * budget (a maximum number of evaluations) normally ends it; {@code restarts} caps the number of restarts, and it
 * ends when the large population would exceed {@link SearchSettings#MAX_POPULATION}. What we took from the paper:
 * the two regimes, the formulas for λ_s and σ_s and the budget rule; its stop criteria are the engine's own.
 *
 * @param seed the run seed
 * @param population λ_def
 * @param sigma σ_0
 * @param iterations the generation cap of a large restart
 * @param restarts at most this many restarts
 */
record Bipop(long seed, int population, double sigma, int iterations, int restarts)
    implements RestartStrategy {

  /** The generator's seed: from the run seed and an index no restart has. */
  static long scheduleSeed(long seed) {
    return CmaesSearch.restartSeed(seed, -1);
  }

  @Override
  public boolean sequential() {
    return true;
  }

  @Override
  public Optional<RestartPlan> plan(int restart, List<RestartResult> earlier) {
    if (earlier.size() < restart) {
      throw new IllegalArgumentException("BIPOP plans restart " + restart + " from the " + restart
          + " before it, was given " + earlier.size());
    }
    BipopState s = new BipopState(0, 0, 0, population, 0, new JavaRandom(scheduleSeed(seed)).state());
    RestartPlan p = new RestartPlan(0, seed, population, sigma, iterations, RestartPlan.Regime.FIRST, s);
    for (int k = 1; k <= restart; k++) {
      Optional<RestartPlan> next = next(k, p, earlier.get(k - 1).evaluations());
      if (next.isEmpty()) {
        return next;
      }
      p = next.get();
    }
    return restart < restarts ? Optional.of(p) : Optional.empty();
  }

  /** Restart k after restart k-1 (planned as {@code last}) used {@code evaluations}. */
  private Optional<RestartPlan> next(int k, RestartPlan last, long evaluations) {
    BipopState s = last.schedule();
    long large = s.largeEvaluations();
    long small = s.smallEvaluations();
    long lastLarge = s.lastLargeEvaluations();
    switch (last.regime()) {
      case LARGE -> {
        large += evaluations;
        lastLarge = evaluations;
      }
      case SMALL -> small += evaluations;
      default -> lastLarge = evaluations; // the first run: the budget a small restart would get, not counted
    }
    long seedK = CmaesSearch.restartSeed(seed, k);
    if (small < large) {
      JavaRandom random = JavaRandom.restore(s.random());
      double u1 = random.nextDouble();
      double u2 = random.nextDouble();
      int lambda = Math.max(2, (int) Math.floor(population
          * StrictMath.pow(s.lastLargePopulation() / (2.0 * population), u1 * u1)));
      double sigmaS = sigma * StrictMath.pow(10, -2 * u2);
      long cap = Math.max(1, Math.min(iterations, lastLarge / 2 / lambda));
      BipopState after = new BipopState(large, small, s.largeRestarts(), s.lastLargePopulation(), lastLarge,
          random.state());
      return Optional.of(new RestartPlan(k, seedK, lambda, sigmaS, (int) cap, RestartPlan.Regime.SMALL, after));
    }
    int j = s.largeRestarts() + 1;
    if (j > 30 || (long) population << j > SearchSettings.MAX_POPULATION) {
      return Optional.empty();
    }
    int lambda = population << j;
    BipopState after = new BipopState(large, small, j, lambda, lastLarge, s.random());
    return Optional.of(new RestartPlan(k, seedK, lambda, sigma, iterations, RestartPlan.Regime.LARGE, after));
  }
}
