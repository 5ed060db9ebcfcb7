package org.swim2d.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;

/**
 * The layer above the engine: BIPOP, the search's budget of evaluations and of wall time, the "enough" predicate
 * and the stagnation test; each deterministic (the wall time by an injected clock), BIPOP resumed bit for bit.
 */
class RestartLayerTest {
  /** Rastrigin's function: 10 n + Σ x_i² - 10 cos(2 π x_i), a minimum 0 at 0 among 11^n local ones. */
  private static final Objective RASTRIGIN = x -> {
    double s = 10 * x.length;
    for (double v : x) {
      s += v * v - 10 * Math.cos(2 * Math.PI * v);
    }
    return s;
  };

  private static SearchSettings.Builder rastrigin() {
    return SearchSettings.builder().iterations(1000).initialValue(3).sigma(2).seed(1).threads(1);
  }

  @Test
  void bipopFindsRastriginsGlobalMinimumWhereOneRunEndsInALocalOne() {
    SearchResult one = new CmaesSearch(rastrigin().build(), 4).run(RASTRIGIN);
    assertTrue(one.bestCost() > 0.99, "one run: a local minimum, " + one.bestCost());
    SearchResult bipop = new CmaesSearch(rastrigin().bipop(true).restarts(1000).maxEvaluations(60_000).build(), 4)
        .run(RASTRIGIN);
    assertTrue(bipop.bestCost() < 1e-9, "BIPOP: " + bipop.bestCost());
    assertFalse(bipop.interrupted());
    RestartResult last = bipop.restarts().get(bipop.restarts().size() - 1);
    assertEquals(StopReason.BUDGET, last.stop(), "the budget ends it");
    assertTrue(last.stopConditions().get(0).startsWith("MaxFunEvals: the search used its budget of 60000"));
    assertTrue(bipop.evaluations() >= 60_000 && bipop.evaluations() - last.population() < 60_000,
        "at the first generation boundary past the budget: " + bipop.evaluations());
    assertTrue(bipop.restarts().stream().limit(bipop.restarts().size() - 1).allMatch(RestartResult::completed));
  }

  @Test
  void bipopIsTheSameForOneAndTwoThreadsGenerationByGeneration() {
    SearchSettings s = rastrigin().bipop(true).restarts(1000).maxEvaluations(8_000).build();
    List<SearchResult> results = new ArrayList<>();
    List<Map<String, RestartState>> checkpoints = new ArrayList<>();
    for (int threads : new int[] {1, 2}) {
      Map<String, RestartState> seen = new ConcurrentHashMap<>();
      SearchListener keep = new SearchListener() {
        @Override
        public void onCheckpoint(RestartState state) {
          seen.put(state.restart() + "/" + state.engine().iteration(), state);
        }
      };
      results.add(new CmaesSearch(s.toBuilder().threads(threads).build(), 4)
          .run(RASTRIGIN, keep, new Cancellation(), ResumePoint.NONE));
      checkpoints.add(new TreeMap<>(seen));
    }
    assertEquals(results.get(0), results.get(1));
    assertEquals(checkpoints.get(0), checkpoints.get(1));
    assertTrue(checkpoints.get(0).values().stream().anyMatch(st -> st.plan().regime() == RestartPlan.Regime.SMALL),
        "the checkpoints carry the regime");
  }

  @Test
  void bipopResumesBitForBitFromACheckpointInASmallRestartAndBetweenRestarts() {
    SearchSettings s = rastrigin().bipop(true).restarts(1000).maxEvaluations(8_000).build();
    CmaesSearch search = new CmaesSearch(s, 4);
    SearchResult full = search.run(RASTRIGIN);
    int firstSmall = 2;
    assertTrue(full.restarts().size() > firstSmall + 2, full.restarts().size() + " restarts");

    // Stop in the middle of the first small restart, keep its last checkpoint.
    Cancellation cancel = new Cancellation();
    RestartState[] last = new RestartState[1];
    SearchListener inSmall = new SearchListener() {
      @Override
      public void onCheckpoint(RestartState st) {
        last[0] = st;
        if (st.restart() == firstSmall && st.engine().iteration() == 10) {
          cancel.cancel();
        }
      }
    };
    SearchResult partial = search.run(RASTRIGIN, inSmall, cancel, ResumePoint.NONE);
    assertTrue(partial.interrupted());
    assertEquals(RestartPlan.Regime.SMALL, last[0].plan().regime());
    assertTrue(last[0].plan().sigma() < s.sigma(), "a small restart draws a smaller sigma");
    AtomicLong calls = new AtomicLong();
    Objective counted = x -> {
      calls.incrementAndGet();
      return RASTRIGIN.cost(x);
    };
    ResumePoint point = new ResumePoint(partial.completedRestarts(), List.of(last[0]));
    SearchResult resumed = search.run(counted, SearchListener.NONE, new Cancellation(), point);
    assertEquals(full, resumed);
    assertEquals(full.evaluations() - partial.completedRestarts().stream().mapToLong(RestartResult::evaluations).sum()
        - last[0].engine().evaluations(), calls.get(), "only what was left");

    // Stop right after restart 3 completed: no checkpoint, the next restart planned from the completed ones.
    Cancellation after3 = new Cancellation();
    SearchResult three = search.run(RASTRIGIN, new SearchListener() {
      @Override
      public void onRestartDone(RestartResult r) {
        if (r.restart() == 3) {
          after3.cancel();
        }
      }
    }, after3, ResumePoint.NONE);
    assertEquals(4, three.completedRestarts().size());
    assertEquals(full, search.run(RASTRIGIN, SearchListener.NONE, new Cancellation(), three.completedRestarts()));

    // A checkpoint planned by another schedule is refused before anything runs.
    RestartPlan p = last[0].plan();
    BipopState other = new BipopState(p.schedule().largeEvaluations() + 1, p.schedule().smallEvaluations(),
        p.schedule().largeRestarts(), p.schedule().lastLargePopulation(), p.schedule().lastLargeEvaluations(),
        p.schedule().random());
    RestartPlan otherPlan = new RestartPlan(p.restart(), p.seed(), p.population(), p.sigma(), p.iterations(),
        p.regime(), other);
    RestartState s0 = last[0];
    RestartState forged = new RestartState(s0.restart(), s0.seed(), s0.population(), s0.engine(), s0.penalised(),
        s0.undefined(), s0.best(), s0.recent(), s0.transform(), otherPlan);
    IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
        () -> search.check(new ResumePoint(partial.completedRestarts(), List.of(forged))));
    assertEquals("checkpoint of restart 2 was planned otherwise (another restart schedule)", e.getMessage());
  }

  @Test
  void aBudgetOfEvaluationsRunsIndependentRestartsInTurnAndEndsTheSearch() {
    AtomicLong calls = new AtomicLong();
    Objective counted = x -> {
      calls.incrementAndGet();
      return Functions.sphere(3).cost(x);
    };
    // n 5: lambda 8, 10 generations and the final mean = 81 evaluations a restart.
    SearchSettings s = SearchSettings.builder().iterations(10).seed(42).restarts(5).threads(2).maxEvaluations(200)
        .build();
    CmaesSearch search = new CmaesSearch(s, 5);
    assertTrue(search.sequential());
    SearchResult r = search.run(counted);
    assertEquals(List.of(StopReason.ITERATIONS, StopReason.ITERATIONS, StopReason.BUDGET),
        r.restarts().stream().map(RestartResult::stop).toList(), "restarts 3 and 4 never start");
    assertEquals(81 + 81 + 40, r.evaluations(), "restart 2 ends after its fifth generation: 202 >= 200");
    assertEquals(calls.get(), r.evaluations());
    assertFalse(r.interrupted(), "a search that used its budget is complete");
    // Without the budget the same restarts run at once and give what they always gave.
    SearchResult free = new CmaesSearch(s.toBuilder().maxEvaluations(0).build(), 5).run(Functions.sphere(3));
    assertEquals(free.restarts().get(0), r.restarts().get(0));
    assertEquals(free.restarts().get(1), r.restarts().get(1));
  }

  @Test
  void theWallTimeBudgetEndsTheSearchAtAGenerationBoundary() {
    // A clock that only the evaluations move: 10 ms each, so 1 s is up after 100 evaluations.
    AtomicLong nanos = new AtomicLong();
    Objective tenMillis = x -> {
      nanos.addAndGet(10_000_000);
      return Functions.sphere(3).cost(x);
    };
    SearchSettings s = SearchSettings.builder().iterations(50).seed(42).restarts(3).threads(1).maxSeconds(1).build();
    SearchResult r = new CmaesSearch(s, 5).withClock(nanos::get).run(tenMillis);
    assertEquals(1, r.restarts().size(), "the others are skipped once the time is up");
    RestartResult only = r.restarts().get(0);
    assertEquals(StopReason.BUDGET, only.stop());
    assertTrue(only.stopConditions().get(0).startsWith("Timeout"), only.stopConditions().toString());
    assertEquals(13 * 8, only.evaluations(), "the first boundary at or past 100 evaluations");
    assertFalse(r.interrupted());
  }

  @Test
  void enoughEndsTheSearchOnceItHoldsAndSeesTheWholeSearch() {
    List<SearchProgress> seen = new ArrayList<>();
    Enough below = p -> {
      seen.add(p);
      return p.restart() == 1 && p.restartBest().value() < 1e-3;
    };
    SearchSettings s = SearchSettings.builder().iterations(100).seed(42).restarts(4).threads(2).build();
    SearchResult r = new CmaesSearch(s, 3).until(below).run(Functions.sphere(0.5));
    assertEquals(List.of(StopReason.CONVERGED, StopReason.ENOUGH), r.restarts().stream().map(RestartResult::stop)
        .toList(), "restart 0 converged by its own tests (the predicate asks for restart 1), 1 stopped, 2 and 3 "
        + "never ran");
    assertFalse(r.interrupted());
    SearchProgress first = seen.stream().filter(p -> p.restart() == 1).findFirst().orElseThrow();
    assertEquals(r.restarts().get(0).evaluations() + 7, first.evaluations(), "the earlier restarts count too");
    assertEquals(r.restarts().get(0).bestCost(), first.searchBest().value(), "restart 0's best is the search's");
    SearchProgress stop = seen.get(seen.size() - 1);
    assertTrue(stop.restartBest().value() < 1e-3);
    assertTrue(r.restarts().get(1).generations() > 1, "restart 1 searched until its own best was good enough");
    assertEquals(r.evaluations(), stop.evaluations());
  }

  @Test
  void stagnationEndsARestartWhoseBestNoLongerImproves() {
    // A constant cost never improves: with G = 5 the restart ends after generation 6 (best of 6 then = of 1),
    // long before the TolUpX of generation 24 that ends it otherwise.
    SearchSettings flat = SearchSettings.builder().iterations(300).seed(3).threads(1).stagnation(5, 0).build();
    RestartResult r = new CmaesSearch(flat, 35).run(x -> 629.33).restarts().get(0);
    assertEquals(StopReason.CONVERGED, r.stop());
    assertEquals(6, r.generations());
    assertTrue(r.stopConditions().get(0).startsWith("Stagnation"), r.stopConditions().toString());
    // A sphere's best improves by far more than 0.1 % in 5 generations while it converges: no early stop.
    SearchSettings sphere = SearchSettings.builder().iterations(300).seed(3).threads(1).stagnation(5, 1e-3).build();
    RestartResult s = new CmaesSearch(sphere, 4).run(Functions.sphere(0.5)).restarts().get(0);
    assertTrue(s.bestCost() < 1e-9, "stopped only once nearly converged: " + s.bestCost() + " after "
        + s.generations());
    Stagnation test = new Stagnation(2, 0.1);
    assertFalse(test.holds(List.of(1.0, 1.0)), "needs G + 1 values");
    assertTrue(test.holds(List.of(0.95, 1.0, 1.0)), "5 % is no improvement at 10 %");
    assertFalse(test.holds(List.of(0.85, 1.0, 1.0)));
    assertEquals(List.of(0.5, 1.0, 2.0), test.push(List.of(1.0, 2.0, 3.0), 0.5), "newest first, G + 1 kept");
  }

  @Test
  void aRestartStuckShortOfItsConstraintsStagnatesOnItsViolation() {
    // x_0^2 + 1 <= 0 holds nowhere: the best total violation (1 + min x_0^2) settles near 1, and with G = 5 and a
    // tolerance of 1e-3 the restart ends by stagnation long before its 300 generations, its best infeasible.
    Problem never = x -> Evaluation.of(Functions.sphere(0.5).cost(x), x[0] * x[0] + 1);
    SearchSettings s = SearchSettings.builder().iterations(300).sigma(0.3).seed(2).threads(1).stagnation(5, 1e-3)
        .build();
    RestartResult r = new CmaesSearch(s, 4).withTransform(AugmentedLagrangian.factory(1)).run(never).restarts()
        .get(0);
    assertTrue(r.stopConditions().get(0).startsWith("Stagnation: the best total violation"),
        r.stopConditions().toString());
    assertTrue(r.generations() < 300, "ended early: " + r.generations());
    assertFalse(r.best().feasible());
    assertEquals(1, r.best().violation(), 1e-2);
    // Feasible from the start (the constraint x_0 <= 10 holds near 0): the window is the objective's.
    Problem easy = x -> Evaluation.of(Functions.sphere(0.5).cost(x), x[0] - 10);
    RestartResult e = new CmaesSearch(s, 4).withTransform(AugmentedLagrangian.factory(1)).run(easy).restarts()
        .get(0);
    assertTrue(e.best().feasible());
    assertTrue(e.stopConditions().get(0).startsWith("Stagnation: the best value"), e.stopConditions().toString());
  }

  @Test
  void aFeasibleRestartThatDivergedOnAPlateauIsNotSettledAndTheNextOneStarts() {
    // A plateau (every candidate the same value, all feasible): Hansen's flat-fitness rule widens sigma each
    // generation until TolUpX (1000 sigma_0) ends the restart. That is no settled objective, so the default end
    // of a constrained search lets restart after restart run, to its budget of 600 evaluations.
    Problem plateau = x -> Evaluation.of(1.0, -1.0);
    SearchSettings s = SearchSettings.builder().iterations(1000).sigma(0.3).seed(3).threads(1).bipop(true)
        .restarts(100).maxEvaluations(600).build();
    SearchResult r = new CmaesSearch(s, 3).withTransform(AugmentedLagrangian.factory(1))
        .until(Enough.FEASIBLE_AND_SETTLED).run(plateau);
    RestartResult first = r.restarts().get(0);
    assertTrue(first.best().feasible());
    assertTrue(first.diverged(), first.stopConditions().toString());
    assertTrue(r.restarts().size() > 1, "a restart after the one that diverged: " + r.restarts().size());
    assertTrue(r.evaluations() >= 600, "ran to the budget: " + r.evaluations());
    // A feasible restart that converged (the sphere, TolFun) ends the search: no second restart.
    Problem bowl = x -> Evaluation.of(Functions.sphere(0.5).cost(x), -1.0);
    SearchResult b = new CmaesSearch(s, 3).withTransform(AugmentedLagrangian.factory(1))
        .until(Enough.FEASIBLE_AND_SETTLED).run(bowl);
    assertFalse(b.restarts().get(0).diverged(), b.restarts().get(0).stopConditions().toString());
    assertEquals(1, b.restarts().size(), b.restarts().get(0).stopConditions().toString());
  }

  @Test
  void theNewSettingsAreCheckedAndRecorded() {
    SearchSettings.Builder b = SearchSettings.builder();
    assertEquals("IPOP and BIPOP are two restart strategies: choose one",
        assertThrows(IllegalArgumentException.class, () -> b.ipop(true).bipop(true).build()).getMessage());
    assertThrows(IllegalArgumentException.class, () -> SearchSettings.builder().maxEvaluations(-1).build());
    assertThrows(IllegalArgumentException.class, () -> SearchSettings.builder().maxSeconds(Double.NaN).build());
    assertThrows(IllegalArgumentException.class, () -> SearchSettings.builder().stagnation(-2, 0).build());
    SearchSettings s = SearchSettings.builder().bipop(true).maxEvaluations(5).maxSeconds(2.5).stagnation(7, 0.01)
        .build();
    assertEquals(s, s.toBuilder().build());
    assertEquals(new Stagnation(7, 0.01), s.stagnation());
    assertTrue(new CmaesSearch(s, 3).strategy() instanceof Bipop);
  }
}
