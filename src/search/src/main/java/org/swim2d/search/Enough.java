package org.swim2d.search;

/**
 * When a search has found enough: checked at every generation boundary, before the engine's own stop tests; once
 * it holds, the running restart ends ({@link StopCriterion#ENOUGH}) and no other starts. It is asked once more
 * when a restart ends by its own tests ({@link SearchProgress#ended}); if it holds then, no other restart starts
 * (the ended restart keeps its own stop reason). A later layer says, e.g., "the requirements hold and the
 * objective stopped improving": {@code p -> p.searchBest().feasible() && (p.stagnated() || p.ended())}. With a
 * predicate the restarts run one after another, so what it sees, and so the result, does not depend on threads.
 * It must depend only on what it is given.
 */
@FunctionalInterface
public interface Enough {
  /**
   * A constrained search's end: its best is feasible and the restart's best feasible value stopped improving (the
   * settings' {@link Stagnation} test) or the restart ended by its own tests, other than a step size that grew
   * past TolUpX or a population that stayed off the feasible side ({@link RestartResult#diverged}): a restart that
   * diverged did not settle (on a course, whose finish times come in plateaus, CMA-ES
   * widens its step until TolUpX ends the restart long before the objective settles), so the next one starts.
   */
  Enough FEASIBLE_AND_SETTLED =
      p -> p.searchBest().feasible() && (p.stagnated() || (p.ended() && !p.diverged()));

  /** Never: the restarts run to their own ends. */
  Enough NEVER = p -> false;

  boolean test(SearchProgress progress);
}
