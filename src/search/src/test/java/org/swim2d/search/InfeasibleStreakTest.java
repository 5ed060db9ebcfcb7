package org.swim2d.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.junit.jupiter.api.Test;

/**
 * A restart whose best is feasible and whose population then leaves the feasible side for good ends by stagnation
 * once the stretch without a feasible candidate is longer than the stagnation window, and a checkpoint taken in the
 * middle of the stretch resumes to the same result.
 */
class InfeasibleStreakTest {
  /**
   * min (x_0 - 3)² + x_1² subject to x_0 &lt;= 0.5, told to the engine without the requirement (the identity
   * transform): from the origin the first generations sample the feasible side, then the mean goes to (3, 0) and
   * no candidate is feasible again.
   */
  private static final Problem LEAVES = x -> Evaluation.of((x[0] - 3) * (x[0] - 3) + x[1] * x[1], x[0] - 0.5);

  /** n = 2, λ = 6: the window G = 10 + ⌊30 · 2 / 6⌋ = 20. */
  private static final int WINDOW = 20;

  private static SearchSettings settings(int threads, int restarts) {
    return SearchSettings.builder().iterations(10000).seed(5).threads(threads).restarts(restarts).initialValue(0)
        .sigma(0.5).stagnation(Stagnation.AUTO, 0).build();
  }

  /** The generations of restart 0 that sampled a feasible candidate, and its last generation. */
  private record Watched(SearchResult result, List<Integer> feasible, int last) {}

  private static Watched run(CmaesSearch search) {
    List<Integer> feasible = new ArrayList<>();
    int[] last = new int[1];
    SearchResult r = search.run(LEAVES, new SearchListener() {
      @Override
      public void onGeneration(GenerationStats g) {
        if (g.restart() == 0) {
          last[0] = g.generation();
          if (g.feasibleCandidates() > 0) {
            feasible.add(g.generation());
          }
        }
      }
    }, new Cancellation(), ResumePoint.NONE);
    return new Watched(r, feasible, last[0]);
  }

  @Test
  void aFeasibleBestThenAWindowWithoutFeasibleCandidatesEndsTheRestartByStagnation() {
    Watched one = run(new CmaesSearch(settings(1, 1), 2));
    RestartResult r = one.result().restarts().get(0);
    assertTrue(r.best().feasible(), r.toString());
    assertTrue(r.bestX().get(0) <= 0.5, r.toString());
    int lastFeasible = one.feasible().get(one.feasible().size() - 1);
    assertTrue(lastFeasible >= 1 && lastFeasible < 20, "the population leaves early: " + one.feasible());
    assertEquals(lastFeasible + WINDOW + 1, one.last(), "the stretch is one generation longer than the window");
    assertEquals(one.last(), r.generations());
    assertEquals(StopReason.CONVERGED, r.stop());
    assertEquals(List.of("Stagnation: no feasible candidate in the last " + (WINDOW + 1) + " generations, more than "
        + "the window of " + WINDOW + " (iter=" + r.generations() + ",eval=" + r.evaluations() + ")"),
        r.stopConditions());
    assertTrue(r.diverged(), "its feasible best did not settle");
    assertEquals(one.result(), run(new CmaesSearch(settings(2, 1), 2)).result(), "the same bits on 2 threads");

    // A requirements search does not stop at it: the next restart starts.
    SearchResult until = new CmaesSearch(settings(1, 2), 2).until(Enough.FEASIBLE_AND_SETTLED).run(LEAVES);
    assertEquals(2, until.restarts().size(), until.restarts().toString());
    assertEquals(r, until.restarts().get(0));
  }

  @Test
  void aCheckpointInTheMiddleOfTheStretchResumesToTheSameResult() {
    CmaesSearch search = new CmaesSearch(settings(1, 1), 2);
    Watched full = run(search);
    int lastFeasible = full.feasible().get(full.feasible().size() - 1);
    int at = lastFeasible + WINDOW / 2;
    Cancellation cancel = new Cancellation();
    Map<Integer, RestartState> last = new ConcurrentHashMap<>();
    search.run(LEAVES, new SearchListener() {
      @Override
      public void onCheckpoint(RestartState st) {
        last.put(st.restart(), st);
        if (st.engine().iteration() == at) {
          cancel.cancel();
        }
      }
    }, cancel, ResumePoint.NONE);
    RestartState state = last.get(0);
    assertEquals(at, state.engine().iteration());
    assertEquals(WINDOW / 2, state.infeasibleStreak());
    ResumePoint point = new ResumePoint(List.of(), List.of(state));
    assertEquals(full.result(), search.run(LEAVES, SearchListener.NONE, new Cancellation(), point));
    // Without the streak it would have run a window from the checkpoint on: the count is part of the state.
    RestartState forgot = new RestartState(state.restart(), state.seed(), state.population(), state.engine(),
        state.penalised(), state.undefined(), state.best(), state.recent(), state.transform(), state.plan(),
        state.causes(), 0);
    SearchResult later = search.run(LEAVES, SearchListener.NONE, new Cancellation(),
        new ResumePoint(List.of(), List.of(forgot)));
    assertEquals(full.result().restarts().get(0).generations() + WINDOW / 2,
        later.restarts().get(0).generations());
  }
}
