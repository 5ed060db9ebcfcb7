package org.swim2d.control;

/**
 * Watches an {@link Episode} physics step by physics step, inside its control step: what must see every state the
 * world passes through (e.g. a blow-up test on joint separation or JBox2D's per-step caps), not only those at the
 * control steps. Implementations must not allocate.
 */
@FunctionalInterface
interface PhysicsObserver {
  /**
   * Right before physics step {@link Episode#substep()}'s world step, after that step's fluid forces and joint
   * torques are applied (they are still on the bodies: {@code body.m_force}, {@code body.m_torque}).
   */
  default void beforePhysicsStep(Episode episode) {}

  /**
   * After physics step {@link Episode#substep()} of the current control step ({@link Episode#physicsDt()} long; the
   * swimmers have sensed it, {@link Swimmer#subStepWork()}). Returns false if the simulation has blown up: the
   * episode then stops as it does for a runaway body ({@link Episode#blownUp()}, no {@link
   * StepObserver#afterStep}).
   */
  boolean afterPhysicsStep(Episode episode);
}
