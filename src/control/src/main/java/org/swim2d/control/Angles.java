package org.swim2d.control;

/** Angle helpers shared by PD control, phase sources and the orientation cost. */
public final class Angles {
  public static final double TWO_PI = 2 * Math.PI;

  private Angles() {}

  /**
   * {@code a} brought into [-pi, pi] (the PD error of eq. 8 and the corrected orientation deviation): exactly
   * {@code StrictMath.IEEEremainder(a, 2 pi)}, bit for bit. The remainder is exact, so within two turns it is
   * computed here without the JNI call JDK 17 makes: {@code a} itself below pi, else {@code a -+ 2 pi}, which
   * Sterbenz's lemma makes exact for |a| in [pi, 4 pi]. Ties (|r| = pi) and everything else go to StrictMath.
   */
  public static double wrap(double a) {
    double abs = Math.abs(a);
    if (abs < Math.PI) {
      return a;
    }
    if (abs <= 2 * TWO_PI) {
      double r = a - Math.copySign(TWO_PI, a);
      if (Math.abs(r) < Math.PI) {
        return r == 0 ? Math.copySign(0.0, a) : r; // an exact zero remainder keeps the sign of a
      }
    }
    return StrictMath.IEEEremainder(a, TWO_PI);
  }

  /** {@code a} reduced to [0, 2 pi). */
  public static double reduce(double a) {
    double r = a % TWO_PI;
    return r < 0 ? r + TWO_PI : r;
  }
}
