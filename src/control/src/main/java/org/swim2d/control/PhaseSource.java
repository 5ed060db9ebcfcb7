package org.swim2d.control;

/**
 * The input {@code Phi} of a reference trajectory (paper section 4.2): the simulation time, or a joint's angle
 * mapped to a cyclic phase (the human's right shoulder, section 7.3).
 */
interface PhaseSource {
  /** Read access to the character's current joint angles, by joint index. */
  @FunctionalInterface
  interface JointAngles {
    double angle(int joint);
  }

  double phase(double time, JointAngles joints);

  /** {@code Phi = t}, seconds. */
  static PhaseSource time() {
    return TimePhase.INSTANCE;
  }

  /** The phase of a revolving joint, see {@link JointAnglePhase}. */
  static PhaseSource jointAngle(int joint) {
    return new JointAnglePhase(joint);
  }
}
