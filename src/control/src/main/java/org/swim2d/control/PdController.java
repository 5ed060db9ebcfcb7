package org.swim2d.control;

/**
 * Eq. 8: {@code tau = -kp (q - q_r) - kd qdot}, with the angle error wrapped into [-pi, pi] so a joint that may
 * revolve (a shoulder) takes the short way round. The torque acts on the joint's child body, its opposite on the
 * parent; the damping term removes energy.
 *
 * @param kp proportional gain, N·m/rad
 * @param kd damping, N·m·s/rad
 * @param legacyDampingSign true reproduces the original's sign error (the child receives +kd qdot: negative damping)
 */
record PdController(double kp, double kd, boolean legacyDampingSign) {
  public PdController {
    if (!Double.isFinite(kp) || !Double.isFinite(kd)) {
      throw new IllegalArgumentException("PD gains must be finite, but were kp=" + kp + " kd=" + kd);
    }
  }

  /** Torque on the child body for joint angle {@code q}, target {@code target} and joint speed {@code qdot}. */
  public double torque(double q, double target, double qdot) {
    double p = kp * Angles.wrap(target - q);
    return legacyDampingSign ? p + kd * qdot : p - kd * qdot;
  }
}
