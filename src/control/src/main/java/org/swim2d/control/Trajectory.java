package org.swim2d.control;

/** A joint-angle reference trajectory {@code q_r(Phi)} (paper section 4.2), tracked by a {@link PdController}. */
interface Trajectory {
  /** Target joint angle in rad at phase {@code phi}. */
  double target(double phi);
}
