package org.swim2d.control;

/**
 * One sine basis term {@code A sin(2 pi x / T + phi)} (paper eqs. 5 and 7).
 *
 * @param amplitude A (N·m for a motor, rad for a trajectory)
 * @param period T in units of the input (s for time, phase units for a joint-angle phase); floored at 1e-5 as
 *     the original does, so a zero period cannot divide by zero
 * @param phase phi, rad
 */
record SineTerm(double amplitude, double period, double phase) {
  /** The original's floor on periods and standard deviations (docs/original.md section 4). */
  public static final double MIN_PERIOD = 1e-5;

  public SineTerm {
    period = Math.max(period, MIN_PERIOD);
  }

  public double value(double x) {
    return amplitude * FdlibmSin.sin(Angles.TWO_PI * x / period + phase); // = StrictMath.sin, faster
  }
}
