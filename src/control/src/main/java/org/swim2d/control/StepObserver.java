package org.swim2d.control;

/**
 * Watches an {@link Episode} step by step: cost terms, statistics, traces and the GUI's HUD are observers.
 * Implementations must not allocate per step.
 */
public interface StepObserver {
  /** After the controllers have applied this step's torques, before the world integrates. */
  default void beforeStep(Episode episode) {}

  /** After the world step; {@code episode.time()} is the time reached. */
  void afterStep(Episode episode);
}
