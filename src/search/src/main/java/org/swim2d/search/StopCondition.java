package org.swim2d.search;

import java.util.Objects;

/**
 * One stop test that holds, as data (pycma's {@code {'tolfun': 1e-11}}): the criterion, its threshold or value
 * (see each {@link StopCriterion}), and the words the engine gives it (Hansen's CMA-ES 0.99.40 wording with
 * {@code (iter=I,eval=E)}, which run folders record and {@code cma-trace} prints). Code decides by
 * {@link #criterion()}; the words are for people.
 *
 * @param criterion the test
 * @param value its threshold (or the axis or coordinate of a no-effect test)
 * @param message the engine's words
 */
record StopCondition(StopCriterion criterion, double value, String message) {
  public StopCondition {
    Objects.requireNonNull(criterion, "criterion");
    Objects.requireNonNull(message, "message");
  }

  /** What a run folder records for it. */
  public StopReason reason() {
    return criterion.reason();
  }
}
