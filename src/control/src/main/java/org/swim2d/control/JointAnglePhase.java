package org.swim2d.control;

/**
 * A joint's angle mapped to a phase in (0, 1] (paper section 7.3): {@code s = 1 - reduce(q) / 2 pi}, which grows
 * as the joint turns in the negative direction, the way the human's right shoulder is driven. Trajectories on
 * this phase use period 1, so the other joints keep pace with the shoulder rather than with the clock.
 *
 * @param joint index of the joint whose angle drives the phase
 */
record JointAnglePhase(int joint) implements PhaseSource {
  public JointAnglePhase {
    if (joint < 0) {
      throw new IllegalArgumentException("joint index must be >= 0, but was " + joint);
    }
  }

  @Override
  public double phase(double time, JointAngles joints) {
    return 1 - Angles.reduce(joints.angle(joint)) / Angles.TWO_PI;
  }
}
