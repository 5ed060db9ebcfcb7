package org.swim2d.physics;

/**
 * The fluid: a half-plane below {@code y = surfaceHeight} that pushes bodies up (paper eq. 1) and resists their
 * leading faces (eq. 2), optionally with lift. Defaults are the constants the original program actually ran with
 * ({@link #water()}).
 *
 * @param density         fluid density rho, kg/m^2 (2-D areal density), >= 0
 * @param dragCoefficient C_d of eq. 2, >= 0
 * @param dragExponent    p of eq. 2 (the paper uses 1 or 2), in [1, 2]
 * @param buoyancyScale   C_b of eq. 1, >= 0
 * @param flowVelocity    horizontal fluid velocity, m/s (the current; vertical flow is always 0)
 * @param surfaceHeight   world y of the water line, m
 * @param liftCoefficient C_L of the lift term, >= 0 (0 = no lift, as in the original)
 */
public record FluidParams(double density, double dragCoefficient, double dragExponent, double buoyancyScale,
                          double flowVelocity, double surfaceHeight, double liftCoefficient) {

  public FluidParams {
    atLeast("density", density, 0);
    atLeast("dragCoefficient", dragCoefficient, 0);
    finite("dragExponent", dragExponent);
    if (dragExponent < 1 || dragExponent > 2) {
      throw new IllegalArgumentException("dragExponent must be in [1, 2], but was " + dragExponent);
    }
    atLeast("buoyancyScale", buoyancyScale, 0);
    finite("flowVelocity", flowVelocity);
    finite("surfaceHeight", surfaceHeight);
    atLeast("liftCoefficient", liftCoefficient, 0);
  }

  /** The original's fluid in effect: density 1.1, drag 0.7, p = 1, C_b = 1, still, surface y = 10, no lift. */
  public static FluidParams water() {
    return new FluidParams(1.1, 0.7, 1, 1, 0, 10, 0);
  }

  public FluidParams withDensity(double d) {
    return new FluidParams(d, dragCoefficient, dragExponent, buoyancyScale, flowVelocity, surfaceHeight,
        liftCoefficient);
  }

  public FluidParams withDragCoefficient(double c) {
    return new FluidParams(density, c, dragExponent, buoyancyScale, flowVelocity, surfaceHeight, liftCoefficient);
  }

  public FluidParams withDragExponent(double p) {
    return new FluidParams(density, dragCoefficient, p, buoyancyScale, flowVelocity, surfaceHeight, liftCoefficient);
  }

  public FluidParams withBuoyancyScale(double cb) {
    return new FluidParams(density, dragCoefficient, dragExponent, cb, flowVelocity, surfaceHeight, liftCoefficient);
  }

  public FluidParams withFlowVelocity(double v) {
    return new FluidParams(density, dragCoefficient, dragExponent, buoyancyScale, v, surfaceHeight, liftCoefficient);
  }

  public FluidParams withSurfaceHeight(double y) {
    return new FluidParams(density, dragCoefficient, dragExponent, buoyancyScale, flowVelocity, y, liftCoefficient);
  }

  public FluidParams withLiftCoefficient(double cl) {
    return new FluidParams(density, dragCoefficient, dragExponent, buoyancyScale, flowVelocity, surfaceHeight, cl);
  }

  private static void finite(String name, double value) {
    if (!Double.isFinite(value)) {
      throw new IllegalArgumentException(name + " must be finite, but was " + value);
    }
  }

  private static void atLeast(String name, double value, double min) {
    finite(name, value);
    if (value < min) {
      throw new IllegalArgumentException(name + " must be >= " + format(min) + ", but was " + value);
    }
  }

  private static String format(double v) {
    return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
  }
}
