package org.swim2d.search;

import java.util.Objects;

/**
 * Where a search stands at a generation boundary, or at the end of a restart, as an {@link Enough} predicate sees
 * it.
 *
 * @param restart the running (or just ended) restart k
 * @param generation its generations so far
 * @param evaluations the search's evaluations so far (the earlier restarts' included when they run one after
 *     another, the only case with a predicate)
 * @param restartBest the best evaluation of this restart
 * @param searchBest the best evaluation of the search so far ({@link Evaluation#ORDER})
 * @param stagnated whether this restart's best value stagnates by the settings' {@link Stagnation} test (false
 *     at a restart's end)
 * @param ended whether the restart has just ended by its own tests (its engine's, the generation cap, stagnation):
 *     the predicate is asked once more then, and if it holds, no other restart starts
 * @param diverged whether the restart has just ended because a standard deviation grew beyond its start's TolUpX
 *     times ({@link StopCriterion#TOL_UP_X}): it ended without settling, e.g. on a plateau of equal values where
 *     CMA-ES widens its step, or because its population stayed off the feasible side for more than the
 *     stagnation window after its best was feasible (false while it runs)
 */
record SearchProgress(int restart, long generation, long evaluations, Evaluation restartBest,
    Evaluation searchBest, boolean stagnated, boolean ended, boolean diverged) {
  public SearchProgress {
    Objects.requireNonNull(restartBest, "restartBest");
    Objects.requireNonNull(searchBest, "searchBest");
  }
}
