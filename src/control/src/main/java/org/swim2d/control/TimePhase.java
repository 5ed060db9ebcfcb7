package org.swim2d.control;

/** {@code Phi = t}: the tadpole's trajectories and every torque motor run on time. */
enum TimePhase implements PhaseSource {
  INSTANCE;

  @Override
  public double phase(double time, JointAngles joints) {
    return time;
  }
}
