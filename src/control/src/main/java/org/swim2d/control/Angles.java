package org.swim2d.control;

/** Angle helpers shared by PD control, phase sources and the orientation cost. */
public final class Angles {
  public static final double TWO_PI = 2 * Math.PI;

  private Angles() {}

  /** {@code a} brought into [-pi, pi] (the PD error of eq. 8 and the corrected orientation deviation). */
  public static double wrap(double a) {
    double r = StrictMath.IEEEremainder(a, TWO_PI);
    return r;
  }

  /** {@code a} reduced to [0, 2 pi). */
  public static double reduce(double a) {
    double r = a % TWO_PI;
    return r < 0 ? r + TWO_PI : r;
  }
}
