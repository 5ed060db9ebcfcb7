package org.swim2d.control;

final class Motors {
  private Motors() {}

  /** Correction 3: clip to [-max, max]; the original clipped only from above. */
  static double clip(double tau, double max, boolean clipBelow) {
    double upper = Math.min(tau, max);
    return clipBelow ? Math.max(upper, -max) : upper;
  }
}
