package org.swim2d.control.measure;

import org.swim2d.control.StepObserver;

/**
 * One quantity of one episode (a {@link Quantity} observed): a small step observer that allocates nothing per step.
 * A quantity that is one number has {@code least() == most()}; one that ranges over the counted window (the depth:
 * shallowest and deepest) gives both ends, so that {@code atLeast} is held against the least value and
 * {@code atMost} against the most.
 */
interface Measure extends StepObserver {
  /** The value an {@code atLeast} bound is held against (NaN if nothing was measured yet). */
  double least();

  /** The value an {@code atMost} bound is held against; {@link #least()} for a quantity that is one number. */
  default double most() {
    return least();
  }

  /** The value a requirement on {@code side} is held against. */
  default double value(Side side) {
    return side == Side.AT_LEAST ? least() : most();
  }
}
