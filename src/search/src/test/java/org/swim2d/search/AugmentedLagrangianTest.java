package org.swim2d.search;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.junit.jupiter.api.Test;

/**
 * The augmented Lagrangian on constrained problems with known optima, its feasibility phase, its coefficients and
 * its state in checkpoints.
 */
class AugmentedLagrangianTest {
  /** min Σ x_i² subject to x_0 &gt;= 1: the optimum (1, 0, ..., 0), f = 1, the constraint active (λ* = 2). */
  private static final Problem ONE_ACTIVE = x -> Evaluation.of(sumOfSquares(x), 1 - x[0]);

  /**
   * min Σ x_i² subject to x_0 + x_1 &gt;= 2, x_0 - x_1 &gt;= 1 (both active at the optimum (1.5, 0.5, 0, ...), f =
   * 2.5, multipliers 2 and 1 by ∇f = 2x = (3, 1)) and x_2 &lt;= 5 (inactive).
   */
  private static final Problem TWO_ACTIVE = x -> Evaluation.of(sumOfSquares(x), 2 - x[0] - x[1], 1 - x[0] + x[1],
      x[2] - 5);

  private static double sumOfSquares(double[] x) {
    double s = 0;
    for (double v : x) {
      s += v * v;
    }
    return s;
  }

  /** From the origin (infeasible for both problems), σ 0.5, until the engine's own tests end it. */
  private static SearchSettings settings(long seed) {
    return SearchSettings.builder().iterations(5000).seed(seed).threads(1).initialValue(0).sigma(0.5).build();
  }

  /** One restart, watched: its handler and the distribution's mean after its last generation. */
  private record Solved(RestartResult result, AugmentedLagrangian handler, double[] mean) {
    String where(long seed) {
      return "seed " + seed + ": mean " + Arrays.toString(mean) + ", best " + result.bestX() + " after "
          + result.evaluations() + " evaluations, " + result.stopConditions();
    }
  }

  private static Solved solve(Problem p, int constraints, int n, long seed) {
    AugmentedLagrangian[] handler = new AugmentedLagrangian[1];
    double[][] mean = new double[1][];
    ValueTransform.Factory watched = new ValueTransform.Factory() {
      @Override
      public ValueTransform start(RestartPlan plan, int dimension) {
        AugmentedLagrangian a = AugmentedLagrangian.start(dimension, constraints);
        handler[0] = a;
        return new ValueTransform() {
          @Override
          public double[] values(List<Evaluation> evaluations) {
            return a.values(evaluations);
          }

          @Override
          public void update(Generation generation) {
            a.update(generation);
            mean[0] = generation.mean();
          }

          @Override
          public List<Double> state() {
            return a.state();
          }
        };
      }

      @Override
      public ValueTransform restore(RestartPlan plan, int dimension, List<Double> state) {
        throw new UnsupportedOperationException();
      }
    };
    RestartResult r = new CmaesSearch(settings(seed), n).withTransform(watched).run(p).restarts().get(0);
    return new Solved(r, handler[0], mean[0]);
  }

  /**
   * The distribution's mean converges to the optimum and λ to the KKT multiplier (what pycma's own doctest of the
   * method asserts of the mean). The mean approaches an active constraint from the infeasible side (h's minimiser
   * for λ below λ* lies there), so the best feasible evaluation, which the search reports, may lie further off.
   */
  @Test
  void aSingleActiveConstraintConvergesToItsOptimumFromEverySeed() {
    for (long seed = 1; seed <= 5; seed++) {
      Solved s = solve(ONE_ACTIVE, 1, 5, seed);
      String where = s.where(seed);
      assertEquals(StopReason.CONVERGED, s.result().stop(), where);
      assertArrayEquals(new double[] {1, 0, 0, 0, 0}, s.mean(), 1e-6, where);
      assertEquals(2, s.handler().lambda()[0], 1e-5, "the KKT multiplier: 2x* = λ (1, 0, ...); " + where);
      assertTrue(s.result().best().feasible(), where);
      assertTrue(s.result().bestCost() >= 1 && s.result().bestX().get(0) >= 1, where);
    }
  }

  @Test
  void twoActiveConstraintsAndAnInactiveOneConvergeToTheirOptimumFromEverySeed() {
    for (long seed = 1; seed <= 5; seed++) {
      Solved s = solve(TWO_ACTIVE, 3, 4, seed);
      String where = s.where(seed);
      assertEquals(StopReason.CONVERGED, s.result().stop(), where);
      assertArrayEquals(new double[] {1.5, 0.5, 0, 0}, s.mean(), 1e-6, where);
      // The KKT multipliers of the two active constraints: 2x* = (3, 1) = λ_1 (1, 1) + λ_2 (1, -1).
      assertEquals(2, s.handler().lambda()[0], 1e-5, where);
      assertEquals(1, s.handler().lambda()[1], 1e-5, where);
      assertEquals(0, s.handler().lambda()[2], "x_2 <= 5 never binds; " + where);
      assertEquals(0, s.handler().mu()[2], "x_2 <= 5 never binds; " + where);
      assertTrue(s.handler().mu()[0] > 0 && s.handler().mu()[1] > 0, where);
      assertTrue(s.result().best().feasible(), where);
      assertTrue(s.result().bestCost() >= 2.5, where);
    }
  }

  /**
   * In 40-D the first coefficients are already of the multiplier's size (pycma's, divided by n, were 40 times
   * smaller, and its rates, 2^(1/(20 n)) per generation for μ, did not make that up): from the first feasible
   * generation on the mean keeps to the constraint and the best feasible objective falls to within 1 % of f* = 1.
   */
  @Test
  void inFortyDimensionsTheFeasibleBestKeepsImprovingAfterTheFirstFeasibleGeneration() {
    for (long seed = 1; seed <= 3; seed++) {
      Solved s = solve(ONE_ACTIVE, 1, 40, seed);
      String where = s.where(seed);
      assertTrue(s.result().best().feasible(), where);
      assertTrue(s.result().bestCost() >= 1 && s.result().bestCost() < 1.01, where);
      assertEquals(2, s.handler().lambda()[0], 0.05, "near the KKT multiplier; " + where);
    }
  }

  @Test
  void untilAFeasibleCandidateTheEngineIsToldTheSquaredViolationThenTheLagrangian() {
    AugmentedLagrangian a = AugmentedLagrangian.start(2, 2);
    List<Evaluation> infeasible = List.of(Evaluation.of(5, 0.5, -1), Evaluation.of(-3, 2, 3), Evaluation.of(1, 0, 0.1));
    assertArrayEquals(new double[] {0.25, 13, 0.01}, a.values(infeasible), 1e-15, "f plays no part yet");
    a.update(generation(infeasible));
    assertTrue(a.findingFeasible(), "nothing adapts without a feasible candidate");
    assertEquals(List.of(1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), a.state());

    // The first feasible candidate: these candidates are told h already, with coefficients from their spread.
    List<Evaluation> mixed = List.of(Evaluation.of(4, 1, -1), Evaluation.of(2, 3, 1), Evaluation.of(6, -1, -3),
        Evaluation.of(0, 2, 2));
    double[] h = a.values(mixed);
    assertFalse(a.findingFeasible());
    // iqr(f) of {0, 2, 4, 6} = 4.5 - 1.5 = 3; iqr(g_0) of {-1, 1, 2, 3} = 2.25 - 0.5 = 1.75, g_0² {1, 1, 4, 9}: 4.25.
    double df = 3;
    double lambda0 = df / (1.75 + 1e-11 * (df + 1)); // not divided by n = 2, as pycma does
    double mu0 = 2.0 / 5 * df / (1.75 + 1e-6 * 4.25 + 1e-11 * (df + 1));
    assertEquals(lambda0, a.lambda()[0], 1e-15);
    assertEquals(mu0, a.mu()[0], 1e-15);
    // g_1 {-1, 1, -3, 2}: mean sign 0, so it is set too.
    double expected0 = 4 + penalty(a, 0, 1) + penalty(a, 1, -1);
    assertEquals(expected0, h[0], 1e-12);
    // Where μ g < -λ (here g < -λ/μ, about -2.5 with fresh coefficients) the penalty is the constant -λ²/(2μ).
    assertTrue(a.mu()[1] * -3 < -a.lambda()[1]);
    assertEquals(6 + penalty(a, 0, -1) - a.lambda()[1] * a.lambda()[1] / (2 * a.mu()[1]), h[2], 1e-12);
  }

  /** p_i(g) = λ_i g + μ_i g² / 2 where μ_i g &gt;= -λ_i. */
  private static double penalty(AugmentedLagrangian a, int i, double g) {
    return a.lambda()[i] * g + a.mu()[i] * g * g / 2;
  }

  /** p_i(g), its constant -λ_i² / (2 μ_i) where μ_i g &lt; -λ_i. */
  private static double clipped(AugmentedLagrangian a, int i, double g) {
    double l = a.lambda()[i];
    double m = a.mu()[i];
    return m * g < -l ? -l * l / (2 * m) : penalty(a, i, g);
  }

  private static ValueTransform.Generation generation(List<Evaluation> e) {
    List<double[]> x = e.stream().map(v -> new double[] {0, 0}).toList();
    return new ValueTransform.Generation(1, x, e, new double[] {0, 0}, 1);
  }

  /**
   * The whole population on the wrong side of a requirement, its violation not falling: μ doubles (besides Atamna et
   * al.'s χ^(1/4) or 1/χ); while some candidate holds it, only Atamna et al.'s step.
   */
  @Test
  void aRequirementTheWholePopulationViolatesDoublesItsPenalty() {
    AugmentedLagrangian a = AugmentedLagrangian.start(2, 1);
    List<Evaluation> mixed = List.of(Evaluation.of(0, -1), Evaluation.of(1, 1), Evaluation.of(2, -0.5),
        Evaluation.of(3, 0.5));
    a.values(mixed);
    a.update(generation(mixed));
    double chi = StrictMath.pow(2, 1.0 / 10);
    List<Evaluation> allViolate = List.of(Evaluation.of(0, 0.6), Evaluation.of(0.1, 0.7), Evaluation.of(0.2, 0.8),
        Evaluation.of(0.3, 0.9));
    for (int k = 0; k < 3; k++) {
      double before = a.mu()[0];
      a.update(generation(allViolate));
      double ratio = a.mu()[0] / before;
      assertTrue(ratio >= 2 / chi - 1e-12 && ratio <= 2 * StrictMath.pow(chi, 0.25) + 1e-12, "ratio " + ratio);
    }
    double before = a.mu()[0];
    a.update(generation(mixed));
    double ratio = a.mu()[0] / before;
    assertTrue(ratio >= 1 / chi - 1e-12 && ratio <= StrictMath.pow(chi, 0.25) + 1e-12, "ratio " + ratio);
  }

  /**
   * A stretch without a feasible candidate where the candidates violate different requirements, none of them all
   * (the doubling above never fires): after {@link AugmentedLagrangian#RECOVER_AFTER} such generations the handler
   * tells the squared violation again, as before the first feasible candidate, and doubles μ of the requirement the
   * generation's best violates; from the next feasible candidate on it tells h again, with those coefficients.
   */
  @Test
  void aStretchWithoutFeasibleCandidatesLooksForOneAgain() {
    AugmentedLagrangian a = AugmentedLagrangian.start(2, 2);
    List<Evaluation> mixed = List.of(Evaluation.of(4, 1, -1), Evaluation.of(2, -1, 1), Evaluation.of(6, -1, -3),
        Evaluation.of(0, 2, 2));
    a.values(mixed);
    a.update(generation(mixed));
    assertFalse(a.findingFeasible());
    // Each candidate violates one requirement, the two halves different ones; the best by h is the cheapest: f = 0
    // with a small violation of requirement 0.
    List<Evaluation> split = List.of(Evaluation.of(0, 0.1, -1), Evaluation.of(3, 0.2, -1), Evaluation.of(3, -1, 0.2),
        Evaluation.of(4, -1, 0.3));
    double[] mu = a.mu();
    for (int k = 1; k < AugmentedLagrangian.RECOVER_AFTER; k++) {
      a.update(generation(split));
      assertFalse(a.findingFeasible(), "generation " + k + " of the stretch");
    }
    double[] before = a.mu();
    double chi = StrictMath.pow(2, 1.0 / 10);
    for (int i = 0; i < 2; i++) {
      assertTrue(before[i] <= mu[i] * StrictMath.pow(chi, 0.25 * AugmentedLagrangian.RECOVER_AFTER) + 1e-12,
          "no doubling while some candidate holds each requirement: " + Arrays.toString(before));
    }
    a.update(generation(split));
    assertTrue(a.findingFeasible(), "the tenth generation without a feasible candidate");
    double ratio = a.mu()[0] / before[0];
    assertTrue(ratio >= 2 / chi - 1e-12 && ratio <= 2 * StrictMath.pow(chi, 0.25) + 1e-12,
        "the best by h violates requirement 0: doubled, besides Atamna et al.'s step; ratio " + ratio);
    assertTrue(a.mu()[1] <= before[1] * StrictMath.pow(chi, 0.25) + 1e-12, "requirement 1: Atamna et al.'s step");
    assertArrayEquals(new double[] {0.01, 0.04, 0.04, 0.09}, a.values(split), 1e-15, "the squared violation");
    double[] lambda = a.lambda();
    double[] h = a.values(mixed); // a feasible candidate again: h, with the coefficients kept
    assertFalse(a.findingFeasible());
    assertArrayEquals(lambda, a.lambda(), 0);
    assertEquals(6 + clipped(a, 0, -1) + clipped(a, 1, -3), h[2], 1e-12, "the feasible candidate");
    // The state holds the streak, and a checkpoint of the format before it (without) reads with 0.
    List<Double> old = a.state().subList(0, 4 + 4 * 2);
    assertEquals(a.state().subList(0, 12), AugmentedLagrangian.restore(2, 2, old).state().subList(0, 12));
    assertEquals(0.0, AugmentedLagrangian.restore(2, 2, old).state().get(12));
  }

  @Test
  void aConstraintTheCandidatesKeepSatisfyingKeepsZeroCoefficients() {
    AugmentedLagrangian a = AugmentedLagrangian.start(3, 2);
    List<Evaluation> e = new ArrayList<>();
    for (int k = 0; k < 10; k++) {
      e.add(Evaluation.of(k, k < 5 ? 1 : -1, -1 - k)); // g_1 always satisfied
    }
    a.values(e);
    a.update(generation(e));
    assertTrue(a.lambda()[0] > 0);
    assertEquals(0, a.lambda()[1]);
    assertEquals(0, a.mu()[1]);
  }

  @Test
  void findFeasibleFirstReachesASmallFeasibleRegionFarFromTheStart() {
    // Feasible only within 0.05 of (3, -2, 1, 0.5, 0): from the origin the objective pulls away from it.
    double[] centre = {3, -2, 1, 0.5, 0};
    Problem far = x -> {
      double[] g = new double[5];
      for (int i = 0; i < 5; i++) {
        g[i] = Math.abs(x[i] - centre[i]) - 0.05;
      }
      return Evaluation.of(sumOfSquares(x), g);
    };
    for (long seed = 1; seed <= 3; seed++) {
      Solved s = solve(far, 5, 5, seed);
      assertFalse(s.handler().findingFeasible(), s.where(seed));
      assertTrue(s.result().best().feasible(), s.where(seed));
      // The optimum is the corner of the box nearest the origin.
      assertArrayEquals(new double[] {2.95, -1.95, 0.95, 0.45, 0}, s.mean(), 1e-6, s.where(seed));
    }
  }

  @Test
  void aCheckpointOfTheHandlerResumesTheSearchBitForBit() {
    CmaesSearch search = new CmaesSearch(settings(3), 4).withTransform(AugmentedLagrangian.factory(3));
    SearchResult full = search.run(TWO_ACTIVE);
    for (int at : new int[] {1, 5, 40}) {
      Cancellation cancel = new Cancellation();
      Map<Integer, RestartState> last = new ConcurrentHashMap<>();
      SearchListener stopAt = new SearchListener() {
        @Override
        public void onCheckpoint(RestartState st) {
          last.put(st.restart(), st);
          if (st.engine().iteration() == at) {
            cancel.cancel();
          }
        }
      };
      search.run(TWO_ACTIVE, stopAt, cancel, ResumePoint.NONE);
      RestartState state = last.get(0);
      assertEquals(at, state.engine().iteration());
      assertEquals(5 + 4 * 3, state.transform().size());
      ResumePoint point = new ResumePoint(List.of(), List.of(state));
      assertEquals(full, search.run(TWO_ACTIVE, SearchListener.NONE, new Cancellation(), point), "from " + at);
    }
  }

  @Test
  void theStateReadsBackToAHandlerThatContinuesIdentically() {
    AugmentedLagrangian a = AugmentedLagrangian.start(2, 2);
    java.util.Random random = new java.util.Random(7);
    for (int gen = 0; gen < 30; gen++) {
      List<Evaluation> e = new ArrayList<>();
      for (int k = 0; k < 6; k++) {
        e.add(Evaluation.of(random.nextGaussian(), random.nextGaussian() - 0.3, random.nextGaussian() + 0.2));
      }
      AugmentedLagrangian copy = AugmentedLagrangian.restore(2, 2, a.state());
      assertEquals(a.state(), copy.state());
      double[] v = a.values(e);
      assertArrayEquals(v, copy.values(e), 0);
      a.update(generation(e));
      copy.update(generation(e));
      assertEquals(a.state(), copy.state(), "generation " + gen);
    }
    assertFalse(a.findingFeasible());
    assertThrows(IllegalArgumentException.class, () -> AugmentedLagrangian.restore(2, 3, a.state()));
    List<Double> bad = new ArrayList<>(a.state());
    bad.set(0, 0.5);
    assertThrows(IllegalArgumentException.class, () -> AugmentedLagrangian.restore(2, 2, bad));
    bad.set(0, 0.0);
    bad.set(4, -1.0);
    assertThrows(IllegalArgumentException.class, () -> AugmentedLagrangian.restore(2, 2, bad), "lambda < 0");
    assertThrows(IllegalArgumentException.class, () -> a.values(List.of(Evaluation.of(1, 0.5))),
        "one constraint value where the handler has two");
  }

  @Test
  void theInterquartileRangeIsNumpysLinearPercentile() {
    assertEquals(3, AugmentedLagrangian.iqr(new double[] {6, 0, 4, 2}), 1e-15);
    assertEquals(2, AugmentedLagrangian.iqr(new double[] {1, 2, 3, 4, 5}), 1e-15);
    assertEquals(0, AugmentedLagrangian.iqr(new double[] {7}), 0);
  }
}
