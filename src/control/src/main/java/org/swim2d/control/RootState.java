package org.swim2d.control;

/**
 * The root body's state as a swimmer's drives read it at the start of a step, with the set-point it is steered to:
 * filled in place by {@link Swimmer#actuate} (no allocation per step), read by the drives that feed back on it.
 */
final class RootState {
  /** wrap(theta - theta_0), rad. */
  double angleError;
  /** The root's angular velocity, rad/s. */
  double rate;
  /** Surface height - root centre y, m (> 0 below the water line). */
  double depth;
  /** The set-point's pitch, rad. */
  double setPitch;
  /** The set-point's depth, m. */
  double setDepth;

  /** wrap(theta - theta_0), rad. */
  public double angleError() {
    return angleError;
  }

  /** The root's angular velocity, rad/s. */
  public double rate() {
    return rate;
  }

  /** The root centre's depth below the surface, m. */
  public double depth() {
    return depth;
  }

  /** The pitch error against the set-point, wrap(theta - theta_0 - theta_set), rad. */
  public double pitchError() {
    return Angles.wrap(angleError - setPitch);
  }

  /** The depth error against the set-point, m (> 0: too deep). */
  public double depthError() {
    return depth - setDepth;
  }
}
