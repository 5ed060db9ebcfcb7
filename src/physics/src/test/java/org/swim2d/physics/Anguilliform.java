package org.swim2d.physics;

import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.jbox2d.dynamics.joints.RevoluteJointDef;

/**
 * A self-propelled anguilliform swimmer: a chain of {@code n} boxes along the body axis joined by servo-driven
 * revolute joints whose angles follow the body wave of Carling, Williams and Bowtell (1998, J. Exp. Biol. 201,
 * 3143-3166, their eq. 2; the wave Kern and Koumoutsakos 2006 and Gazzola et al. 2011 took from them):
 * {@code y(s, t) = A(s) sin(2 pi (s/lambda - t/T))}, {@code A(s) = 0.125 L (s/L + 0.03125) / 1.03125}, lambda = L,
 * the wave running from head (s = 0) to tail, so the swimmer goes towards -x. The body is neutrally buoyant, deep
 * and free: only the fluid and the joints act on it. Each joint's motor is a stiff servo, speed
 * {@code phi_ref'(t) + (phi_ref(t) - phi) / TAU} with a torque limit far above what the fluid asks, so the joint
 * angles are the prescribed ones within a small lag; the wave's amplitude ramps in over the first period.
 *
 * <p>The width is that of the two-dimensional eel of Bhalla, Bale, Griffith and Patankar (2013): half-width
 * {@code sqrt(2 w_h s - s^2)} over the head (s below w_h = 0.04 L), then tapering linearly to the tail.
 */
final class Anguilliform {
  static final double LENGTH = 1.0;
  static final double PERIOD = 1.0;
  // s, the servo's time constant: 20/s, like the gallery's gait servos (2 pi tracking / period); a stiffer one
  // (0.01 s) held over the 60-Hz control step does not settle below 60 x 32 with any implicit scheme tried
  static final double TAU = 0.05;
  static final double HEAD_HALF_WIDTH = 0.04;

  final SwimWorld world;
  final Body[] segments;
  final RevoluteJoint[] joints;
  final int n;
  private final double[] tangent;
  private final Vec2 scratch = new Vec2();

  Anguilliform(WorldSettings settings, FluidParams fluid, int n, float density) {
    this.n = n;
    world = new SwimWorld(settings.withGravityY(0), fluid);
    segments = new Body[n];
    joints = new RevoluteJoint[n - 1];
    tangent = new double[n];
    double ds = LENGTH / n;
    for (int i = 0; i < n; i++) {
      double mid = (i + 0.5) * ds;
      double thickness = Math.max(2 * halfWidth(mid), 0.004 * LENGTH);
      segments[i] = Scenes.box(world, ds, thickness, density, mid, 0, 0);
    }
    for (int j = 0; j < n - 1; j++) {
      RevoluteJointDef def = new RevoluteJointDef();
      def.initialize(segments[j], segments[j + 1], new Vec2((float) ((j + 1) * ds), 0));
      def.enableMotor = true;
      def.maxMotorTorque = 1e4f;
      joints[j] = (RevoluteJoint) world.world().createJoint(def);
    }
  }

  static double halfWidth(double s) {
    if (s < HEAD_HALF_WIDTH) {
      return Math.sqrt(2 * HEAD_HALF_WIDTH * s - s * s);
    }
    return HEAD_HALF_WIDTH * (LENGTH - s) / (LENGTH - HEAD_HALF_WIDTH);
  }

  /** The wave's slope angle at s and t, amplitude ramped in over the first period. */
  static double slopeAngle(double s, double t) {
    double ramp = t >= PERIOD ? 1 : 0.5 - 0.5 * Math.cos(Math.PI * t / PERIOD);
    double amplitude = 0.125 * LENGTH * (s / LENGTH + 0.03125) / 1.03125;
    double k = 2 * Math.PI / LENGTH;
    double phase = k * s - 2 * Math.PI * t / PERIOD;
    double slope = ramp * (0.125 / 1.03125 * Math.sin(phase) + amplitude * k * Math.cos(phase));
    return Math.atan(slope);
  }

  /** Joint j's prescribed angle (segment j + 1 against segment j), from the slope at the segments' middles. */
  double jointAngle(int j, double t) {
    double ds = LENGTH / n;
    return slopeAngle((j + 1.5) * ds, t) - slopeAngle((j + 0.5) * ds, t);
  }

  /** One control step: the servos' speeds from the prescribed wave, then the world's physics steps. */
  void step() {
    steer();
    world.step();
  }

  /** The servos' speeds from the prescribed wave at the world's time. */
  void steer() {
    double t = world.time();
    double h = 1e-4;
    for (int j = 0; j < n - 1; j++) {
      double ref = jointAngle(j, t);
      double rate = (jointAngle(j, t + h) - jointAngle(j, t - h)) / (2 * h);
      joints[j].setMotorSpeed((float) (rate + (ref - joints[j].getJointAngle()) / TAU));
    }
  }

  /** The centre of mass: x, y. */
  double[] centre() {
    double m = 0;
    double x = 0;
    double y = 0;
    for (Body b : segments) {
      m += b.getMass();
      x += b.getMass() * b.getWorldCenter().x;
      y += b.getMass() * b.getWorldCenter().y;
    }
    return new double[] {x / m, y / m};
  }

  /** Largest gap between a joint's two anchors, m. */
  double widestGap() {
    double gap = 0;
    for (RevoluteJoint j : joints) {
      Vec2 a = scratch;
      j.getAnchorA(a);
      float ax = a.x;
      float ay = a.y;
      j.getAnchorB(a);
      gap = Math.max(gap, Math.hypot(a.x - ax, a.y - ay));
    }
    return gap;
  }

  /**
   * Swims from rest for {@code periods} periods; returns the mean speed (m/s, positive forwards, i.e. towards -x)
   * of the centre of mass over the last {@code measured} whole periods, NaN if the chain blew up (a non-finite
   * state or a joint gap above a tenth of a segment).
   */
  double cruise(int periods, int measured) {
    int perPeriod = (int) Math.round(PERIOD * world.settings().hz());
    double start = Double.NaN;
    for (int k = 0; k < periods * perPeriod; k++) {
      if (k == (periods - measured) * perPeriod) {
        start = centre()[0];
      }
      step();
      double x = centre()[0];
      if (!Double.isFinite(x) || widestGap() > 0.1 * LENGTH / n) {
        return Double.NaN;
      }
    }
    return -(centre()[0] - start) / (measured * PERIOD);
  }
}
