package org.swim2d.optimize.search;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;
import org.apache.commons.math3.random.MersenneTwister;
import org.junit.jupiter.api.Test;

/**
 * The ORIGINAL strategy: the constants of Hansen's Java CMA-ES 0.99.40 (numbers computed by hand from the
 * formulas, not by the class), its update rules on functions with known behaviour, and that it plugs into the
 * search exactly like Commons (best-ever, stop cost, determinism, resume, cancel).
 */
class SeparableCmaTest {
  private static final SearchSettings BASE = SearchSettings.original(200, SearchSettings.NO_STOP_COST)
      .withSeed(42).withThreads(1).withStrategy(SearchSettings.Strategy.ORIGINAL);

  // Medians over seeds 1..9 measured when this was written (sphere 928, seeds spread 847..1072; ellipsoid
  // 2116, 1846..2539), with about 25 % margin either side: reproducible for a seed, so a change of the
  // sampling, the constants or the update that changes the convergence speed shows here.
  private static final long SPHERE_MIN = 700;
  private static final long SPHERE_MAX = 1200;
  private static final long ELLIPSOID_MIN = 1600;
  private static final long ELLIPSOID_MAX = 2700;

  @Test
  void paddleConstantsAreThoseOf099_40() {
    // n = 7, lambda = 4 + floor(3 ln 7) = 9, cap 200: the original's paddle runs.
    assertEquals(9, SearchSettings.defaultPopulation(7));
    SeparableCmaParameters p = SeparableCmaParameters.of(7, 9, 200);
    assertEquals(4, p.mu());
    double[] w = {0.49373837748434096, 0.2810968324806433, 0.15670950255807004, 0.0684552874769457};
    assertArrayEquals(w, p.weightArray(), 1e-15);
    assertEquals(2.8406104297170542, p.mueff(), 1e-13);
    assertEquals("2.8", String.format(Locale.ROOT, "%.1f", p.mueff()), "the original printed mu_eff=2.8");
    assertEquals(0.3769766598100678, p.cs(), 1e-15);
    assertEquals(1.3419766599850678, p.damps(), 1e-13);
    assertEquals(4.0 / 11, p.cc(), 1e-15);
    assertEquals(p.mueff(), p.mucov());
    assertEquals(0.04613351953039446, p.ccov(), 1e-15);
    assertEquals(0.13071163866945099, p.ccovSep(), 1e-15);
    assertEquals(0.04601533434574864, p.c1(), 1e-15);
    assertEquals(0.08469630432370233, p.cmu(), 1e-15);
    assertEquals(p.ccovSep(), p.c1() + p.cmu(), 1e-15);
    assertEquals(2.553831379703503, p.chiN(), 1e-14);
    assertEquals(1.65, p.hsigThreshold(), 1e-15);
    assertEquals(33, p.historyLength());
  }

  @Test
  void muEffOfTheOtherCharactersMatchesTheOriginalsHelloLines() {
    // "(6,13)-CMA-ES(mu_eff=4.0)" for n = 24 and "(7,14)-CMA-ES(mu_eff=4.5)" for n = 35 (docs/original.md
    // section 13.2).
    SeparableCmaParameters tadpole = SeparableCmaParameters.of(24, SearchSettings.defaultPopulation(24), 300);
    assertEquals(13, tadpole.lambda());
    assertEquals(6, tadpole.mu());
    assertEquals(3.9808691729539927, tadpole.mueff(), 1e-13);
    SeparableCmaParameters human = SeparableCmaParameters.of(35, SearchSettings.defaultPopulation(35), 50);
    assertEquals(14, human.lambda());
    assertEquals(7, human.mu());
    assertEquals(4.5409152090759575, human.mueff(), 1e-13);
    // Commons' ln(mu + 0.5) - ln i would give 2.60 for the paddle, not the 2.8 the original printed.
    assertEquals(1, Arrays.stream(human.weightArray()).sum(), 1e-15);
  }

  @Test
  void theShortRunFactorOfTheDampingFollowsTheCap() {
    double cs = SeparableCmaParameters.of(7, 9, 200).cs();
    assertEquals(0.3 + cs, SeparableCmaParameters.of(7, 9, 5).damps(), 1e-15, "max(0.3, 1 - 7/5)");
    assertEquals((1 - 7 / (1e-6 + 20)) + cs, SeparableCmaParameters.of(7, 9, 20).damps(), 1e-15);
    // mueff large against n: the sqrt term counts; n = 2, lambda = 40: mu 20.
    SeparableCmaParameters wide = SeparableCmaParameters.of(2, 40, 1000);
    double expected = (1 + 2 * (Math.sqrt((wide.mueff() - 1) / 3) - 1)) * (1 - 2 / (1e-6 + 1000)) + wide.cs();
    assertEquals(expected, wide.damps(), 1e-14);
    assertTrue(wide.ccovSep() <= 1 && wide.c1() + wide.cmu() <= 1);
  }

  @Test
  void sphereConvergesInTheExpectedNumberOfEvaluations() {
    List<Long> evaluations = new ArrayList<>();
    for (long seed = 1; seed <= 9; seed++) {
      SearchSettings s = BASE.withIterations(2000).withStopCost(1e-10).withSeed(seed);
      RestartResult r = new CmaesSearch(s, 7).run(Functions.sphere(0.5)).restarts().get(0);
      assertEquals(StopReason.STOP_COST, r.stop());
      evaluations.add(r.evaluations());
    }
    Collections.sort(evaluations);
    long median = evaluations.get(4);
    assertTrue(median >= SPHERE_MIN && median <= SPHERE_MAX, "median evaluations " + median + " " + evaluations);
  }

  @Test
  void separableEllipsoidIsLearntCoordinateWise() {
    // f = sum 10^(6 (i-1)/(n-1)) x_i^2, condition 1e6: the diagonal C adapts to it, so it costs only a few times
    // the sphere; without adaptation (sigma alone) it would take orders of magnitude longer.
    Objective ellipsoid = x -> {
      double f = 0;
      for (int i = 0; i < x.length; i++) {
        f += Math.pow(10, 6.0 * i / (x.length - 1)) * x[i] * x[i];
      }
      return f;
    };
    List<Long> evaluations = new ArrayList<>();
    for (long seed = 1; seed <= 9; seed++) {
      SearchSettings s = BASE.withIterations(5000).withStopCost(1e-10).withSeed(seed).withInitialValue(1);
      RestartResult r = new CmaesSearch(s, 7).run(ellipsoid).restarts().get(0);
      assertEquals(StopReason.STOP_COST, r.stop(), r.toString());
      evaluations.add(r.evaluations());
    }
    Collections.sort(evaluations);
    long median = evaluations.get(4);
    assertTrue(median >= ELLIPSOID_MIN && median <= ELLIPSOID_MAX,
        "median evaluations " + median + " " + evaluations);
  }

  @Test
  void theInitialGuessIsNotEvaluatedAndTheFinalMeanIs() {
    List<double[]> seen = Collections.synchronizedList(new ArrayList<>());
    Objective recorded = x -> {
      seen.add(x.clone());
      return Functions.sphere(0.5).cost(x);
    };
    int iterations = 30;
    HistoryRecorder history = new HistoryRecorder();
    RestartResult r = new CmaesSearch(BASE.withIterations(iterations), 7)
        .run(recorded, history, new Cancellation(), List.of()).restarts().get(0);
    int lambda = r.population();
    assertEquals(StopReason.ITERATIONS, r.stop());
    assertEquals(iterations, r.generations());
    assertEquals((long) lambda * iterations + 1, r.evaluations());
    assertEquals(r.evaluations(), seen.size());
    double[] start = BASE.initialGuess(7);
    assertTrue(seen.stream().noneMatch(x -> Arrays.equals(x, start)), "the start vector is never evaluated");

    // The last evaluation is the mean of the last generation's mu best, which on a sphere beats its samples.
    double[] last = seen.get(seen.size() - 1);
    assertArrayEquals(last, r.bestVector());
    List<GenerationStats> rows = history.rows();
    assertEquals(iterations, rows.size(), "no generation 0: nothing is evaluated before the first sample");
    for (int g = 1; g <= iterations; g++) {
      GenerationStats row = rows.get(g - 1);
      assertEquals(g, row.generation());
      assertEquals((long) g * lambda + (g == iterations ? 1 : 0), row.evaluations());
    }
    assertEquals(r.bestCost(), rows.get(iterations - 1).best());
    assertEquals(0.2, rows.get(0).sigma());
  }

  @Test
  void theStartPointCannotWinSinceItIsNeverEvaluated() {
    // Commons evaluates the start and keeps a spike there (CmaesSearchTest); the original never sees it.
    Objective spike = x -> Arrays.stream(x).allMatch(v -> v == 0.05) ? -1 : Functions.sphere(3).cost(x);
    SearchResult r = new CmaesSearch(BASE.withIterations(300), 3).run(spike);
    assertTrue(r.bestCost() >= 0 && r.bestCost() < 1e-10, "cost " + r.bestCost());
  }

  @Test
  void stopCostEndsAfterTheGenerationThatReachedItAndTheMeanIsStillEvaluated() {
    HistoryRecorder history = new HistoryRecorder();
    SearchSettings s = BASE.withIterations(1000).withStopCost(1e-4);
    RestartResult r = new CmaesSearch(s, 4).run(Functions.sphere(0.5), history, new Cancellation(), List.of())
        .restarts().get(0);
    assertEquals(StopReason.STOP_COST, r.stop());
    assertTrue(r.bestCost() <= 1e-4);
    assertEquals((long) r.population() * r.generations() + 1, r.evaluations());
    List<GenerationStats> rows = history.rows();
    assertEquals(r.generations(), rows.size());
    assertTrue(rows.get(rows.size() - 2).best() > 1e-4);
    assertTrue(r.generations() > 10 && r.generations() < 200, r.toString());
  }

  @Test
  void aFlatCostKicksSigmaUpUntilTolUpXAsInTheOriginalsHumanFlyRuns() {
    // humanFly: n = 35, lambda 14, cap 300, constant cost. The original ran 24 generations (23 "flat fitness"
    // warnings) and stopped on TolUpX (docs/original.md section 13.2); each generation multiplies sigma by
    // exp(0.2 + c_s/d_s).
    HistoryRecorder history = new HistoryRecorder();
    SearchSettings s = BASE.withIterations(300);
    RestartResult r = new CmaesSearch(s, 35).run(x -> 629.33, history, new Cancellation(), List.of())
        .restarts().get(0);
    assertEquals(StopReason.CONVERGED, r.stop());
    assertTrue(r.generations() >= 18 && r.generations() <= 30, "generations " + r.generations());
    assertEquals(14L * r.generations() + 1, r.evaluations());
    SeparableCmaParameters p = SeparableCmaParameters.of(35, 14, 300);
    List<GenerationStats> rows = history.rows();
    double kick = Math.exp(0.2 + p.cs() / p.damps());
    double growth = Math.pow(rows.get(rows.size() - 1).sigma() / rows.get(0).sigma(), 1.0 / (rows.size() - 1));
    assertEquals(kick, growth, 0.15 * kick, "mean growth per generation");
  }

  @Test
  void sameSeedSameResultOtherSeedOtherAnyThreadCount() {
    SearchSettings s = BASE.withIterations(60).withRestarts(3).withIpop(true);
    SearchResult one = new CmaesSearch(s, 5).run(Functions::rosenbrock);
    assertEquals(one, new CmaesSearch(s, 5).run(Functions::rosenbrock));
    assertEquals(one, new CmaesSearch(s.withThreads(3), 5).run(Functions::rosenbrock));
    assertNotEquals(one, new CmaesSearch(s.withSeed(43), 5).run(Functions::rosenbrock));
    assertNotEquals(one, new CmaesSearch(s.withStrategy(SearchSettings.Strategy.COMMONS), 5)
        .run(Functions::rosenbrock), "another algorithm");
  }

  @Test
  void theSamplesAreTheMeanPlusSigmaDTimesSeededGaussians() {
    SeparableCmaParameters p = SeparableCmaParameters.of(3, 6, 100);
    double[] start = {1, 2, 3};
    SeparableCma cma = new SeparableCma(p, start, 0.5, new MersenneTwister(7));
    double[][] x = cma.sample();
    MersenneTwister same = new MersenneTwister(7);
    for (int k = 0; k < 6; k++) {
      for (int i = 0; i < 3; i++) {
        assertEquals(start[i] + 0.5 * same.nextGaussian(), x[k][i], 0, "offspring " + k + ", coordinate " + i);
      }
    }
    // One update by hand: mean = sum w_i x_{i:lambda}; ranking by cost x[k][0].
    double[] costs = Arrays.stream(x).mapToDouble(v -> v[0]).toArray();
    Integer[] order = {0, 1, 2, 3, 4, 5};
    Arrays.sort(order, (a, b) -> Double.compare(costs[a], costs[b]));
    double[] w = p.weightArray();
    double[] mean = new double[3];
    for (int j = 0; j < p.mu(); j++) {
      for (int i = 0; i < 3; i++) {
        mean[i] += w[j] * x[order[j]][i];
      }
    }
    cma.update(costs);
    assertArrayEquals(mean, cma.mean(), 1e-15);
    // ps = sqrt(cs (2 - cs)) sqrt(mueff) (m' - m) / sigma after one step; sigma follows eq. 44 uncapped.
    double norm2 = 0;
    for (int i = 0; i < 3; i++) {
      double ps = Math.sqrt(p.cs() * (2 - p.cs())) * Math.sqrt(p.mueff()) * (mean[i] - start[i]) / 0.5;
      norm2 += ps * ps;
    }
    assertEquals(0.5 * Math.exp((Math.sqrt(norm2) / p.chiN() - 1) * p.cs() / p.damps()), cma.sigma(), 1e-15);
    assertThrows(IllegalStateException.class, () -> new SeparableCma(p, start, 0.5, new MersenneTwister(7))
        .update(costs), "update before sample");
  }

  @Test
  void cancelAndResumeGiveTheUninterruptedResult() {
    SearchSettings s = BASE.withIterations(40).withRestarts(3);
    CmaesSearch search = new CmaesSearch(s, 4);
    SearchResult full = search.run(Functions::rosenbrock);
    Cancellation cancel = new Cancellation();
    SearchListener cancelInRestart1 = new SearchListener() {
      @Override
      public void onGeneration(GenerationStats g) {
        if (g.restart() == 1 && g.generation() == 5) {
          cancel.cancel();
        }
      }
    };
    SearchResult partial = search.run(Functions::rosenbrock, cancelInRestart1, cancel, List.of());
    assertTrue(partial.interrupted());
    assertEquals(1, partial.completedRestarts().size());
    AtomicLong calls = new AtomicLong();
    Objective counted = x -> {
      calls.incrementAndGet();
      return Functions.rosenbrock(x);
    };
    SearchResult resumed = search.run(counted, SearchListener.NONE, new Cancellation(), partial.completedRestarts());
    assertEquals(full, resumed);
    assertEquals(full.restarts().get(1).evaluations() + full.restarts().get(2).evaluations(), calls.get());
    assertFalse(resumed.interrupted());
  }

  @Test
  void nonFiniteCostsArePenalisedAndCounted() {
    AtomicLong nonFinite = new AtomicLong();
    Objective halfNaN = x -> {
      if (x[0] > 0.3) {
        nonFinite.incrementAndGet();
        return Double.NaN;
      }
      return Functions.sphere(0.2).cost(x);
    };
    SearchSettings s = BASE.withIterations(300).withInitialValue(0.4).withSigma(0.3);
    SearchResult r = new CmaesSearch(s, 3).run(halfNaN);
    assertTrue(nonFinite.get() > 10, "hit the NaN region " + nonFinite.get() + " times");
    assertEquals(nonFinite.get(), r.penalised());
    assertTrue(r.bestCost() < 1e-8, "cost " + r.bestCost());
  }

  @Test
  void theOriginalStrategyIsDiagonalOnly() {
    IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
        () -> BASE.withCovariance(SearchSettings.Covariance.FULL));
    assertTrue(e.getMessage().contains("diagonal"), e.getMessage());
  }
}
