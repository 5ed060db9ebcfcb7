package org.swim2d.control;

/** Direct torque control (paper section 4.1): a torque as a function of time alone. */
interface TorqueMotor {
  /** Torque in N·m at time {@code t} seconds, already clipped to the motor's limit. */
  double torque(double t);
}
