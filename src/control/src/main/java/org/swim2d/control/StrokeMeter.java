package org.swim2d.control;

import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.collision.shapes.ShapeType;
import org.jbox2d.common.Transform;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.Fixture;
import org.swim2d.physics.FluidParams;

/**
 * Measures a swimmer's stroke over the steps that end after {@code settle} (the experiment's counted window):
 * its joint power per kg ({@link PowerMeter}) and its kinematics, f, A and U, from which {@link StrokeMetrics}
 * gives St, Re and Sw (docs/formats.md, "The stroke object").
 *
 * <ul>
 *   <li>The tail tip is the rearmost point of the build pose (least x: the swimmers face +x): the midpoint of the
 *       rearmost vertices of the body that has them (a box's two back corners give the middle of its back edge), a
 *       circle's back point; it is followed in that body's frame.
 *   <li>The swimming direction d is the centre of mass's velocity low-passed with a time constant of
 *       {@link #HEADING_TIME} (+x before the swimmer moves); the tail's lateral position is
 *       h = (tip - centre of mass) . n, with n the normal of d, so that recoil and a turning course drop out.
 *   <li>A tail beat runs from one upward crossing of h through its running mean (low-passed over {@link #MEAN_TIME})
 *       to the next, with a hysteresis band of {@link #HYSTERESIS} body lengths or {@link #BAND} of the last beat's
 *       peak-to-peak, whichever is wider (so that a wobble within a beat is not a beat of its own), the crossing's
 *       time interpolated between steps: the tail frequency is (beats) / (time from the first counted crossing to
 *       the last).
 *   <li>The stroke's frequency f is the gait clock's, 1/T averaged over the counted steps, for a swimmer on a gait
 *       (its tail may wobble within a cycle, its stroke is the clock's), else the tail frequency. A is the mean of
 *       max h - min h over each cycle: the clock's cycles (its phase advanced by dt / T each step) on a gait, else
 *       the tail beats. Without a whole cycle f or A is NaN.
 *   <li>U is the mean of v_cm . d over the counted steps; L is the build pose's extent along x.
 * </ul>
 * Sets itself up at the first step; allocates nothing per step.
 */
final class StrokeMeter implements StepObserver {
  /** Time constant of the swimming direction's low-pass, s. */
  static final double HEADING_TIME = 1.0;
  /** Time constant of the tail's mean lateral position, s. */
  static final double MEAN_TIME = 2.0;
  /** Least half-width of the crossings' hysteresis band, in body lengths. */
  static final double HYSTERESIS = 0.005;
  /** Half-width of the crossings' hysteresis band, in units of the last beat's peak-to-peak. */
  static final double BAND = 0.125;
  /** Vertices within this of the rearmost one are the tail tip's too, m. */
  private static final double TIE = 1e-4;

  private final int swimmer;
  private final double settle;
  private double viscosity = FluidParams.WATER_VISCOSITY;
  private final PowerMeter power = new PowerMeter();
  private final Vec2 local = new Vec2();
  private final Vec2 world = new Vec2();

  private boolean started;
  private Body tail;
  private double mass;
  private double length;
  private double band;
  private double headingGain;
  private double meanGain;
  private double vx;
  private double vy;
  private double mean;
  private boolean haveMean;
  private int state; // -1 below the band, +1 above it, 0 not yet either
  private double lastU = Double.NaN;
  private double lastT;
  private double crossing = Double.NaN; // the last downward-to-upward zero crossing's time
  private double first = Double.NaN;
  private double last = Double.NaN;
  private int beats;
  private double beatMax = Double.NaN;
  private double beatMin = Double.NaN;
  private double beatAmplitudes;
  private double lastBeat;
  private double cyclePhase;
  private int cycles;
  private double cycleMax = Double.NaN;
  private double cycleMin = Double.NaN;
  private double cycleAmplitudes;
  private double along;
  private double seconds;
  private double gaitFrequencies;
  private boolean hasGait;

  /**
   * Measures the {@code swimmer}-th character of an episode over the steps ending after {@code settle} s; Re and Sw
   * with the fluid's kinematic viscosity (water's, {@link FluidParams#WATER_VISCOSITY}, if it gives none).
   */
  public StrokeMeter(int swimmer, double settle) {
    if (!(settle >= 0 && Double.isFinite(settle))) {
      throw new IllegalArgumentException("settle must be finite and >= 0, was " + settle);
    }
    this.swimmer = swimmer;
    this.settle = settle;
  }

  @Override
  public void beforeStep(Episode e) {
    if (!started) {
      start(e);
    }
  }

  /** The tail tip, the body length, the filters' gains and the viscosity, from the pose before the first step. */
  private void start(Episode e) {
    started = true;
    Swimmer s = e.swimmer(swimmer);
    double dt = e.dt();
    double nu = e.world().fluid().params().viscosity();
    viscosity = nu > 0 ? nu : FluidParams.WATER_VISCOSITY;
    mass = s.mass();
    double minX = Double.POSITIVE_INFINITY;
    double maxX = Double.NEGATIVE_INFINITY;
    for (int i = 0; i < s.bodyCount(); i++) {
      Body b = s.body(i);
      for (Fixture f = b.getFixtureList(); f != null; f = f.getNext()) {
        Shape shape = f.getShape();
        if (shape.getType() == ShapeType.CIRCLE) {
          CircleShape c = (CircleShape) shape;
          b.getWorldPointToOut(c.m_p, world);
          minX = Math.min(minX, world.x - c.m_radius);
          maxX = Math.max(maxX, world.x + c.m_radius);
        } else if (shape.getType() == ShapeType.POLYGON) {
          PolygonShape p = (PolygonShape) shape;
          for (int k = 0; k < p.getVertexCount(); k++) {
            b.getWorldPointToOut(p.getVertex(k), world);
            minX = Math.min(minX, world.x);
            maxX = Math.max(maxX, world.x);
          }
        }
      }
    }
    length = maxX - minX;
    // The tip: the rearmost points of the first body that reaches minX, averaged in that body's frame.
    double sx = 0;
    double sy = 0;
    int n = 0;
    for (int i = 0; i < s.bodyCount() && n == 0; i++) {
      Body b = s.body(i);
      for (Fixture f = b.getFixtureList(); f != null; f = f.getNext()) {
        Shape shape = f.getShape();
        if (shape.getType() == ShapeType.CIRCLE) {
          CircleShape c = (CircleShape) shape;
          b.getWorldPointToOut(c.m_p, world);
          if (world.x - c.m_radius <= minX + TIE) {
            world.x -= c.m_radius;
            b.getLocalPointToOut(world, local);
            sx += local.x;
            sy += local.y;
            n++;
          }
        } else if (shape.getType() == ShapeType.POLYGON) {
          PolygonShape p = (PolygonShape) shape;
          for (int k = 0; k < p.getVertexCount(); k++) {
            b.getWorldPointToOut(p.getVertex(k), world);
            if (world.x <= minX + TIE) {
              sx += p.getVertex(k).x;
              sy += p.getVertex(k).y;
              n++;
            }
          }
        }
      }
      if (n > 0) {
        tail = b;
      }
    }
    local.set((float) (sx / n), (float) (sy / n));
    band = HYSTERESIS * length;
    headingGain = 1 - Math.exp(-dt / HEADING_TIME);
    meanGain = 1 - Math.exp(-dt / MEAN_TIME);
    for (int d = 0; d < s.driveCount(); d++) {
      hasGait |= s.drive(d) instanceof GaitDrive;
    }
  }

  @Override
  public void afterStep(Episode e) {
    if (!started) {
      start(e);
    }
    Swimmer s = e.swimmer(swimmer);
    double dt = e.dt();
    double t = e.time();
    boolean counted = t > settle + 1e-9;
    // Centre of mass and its velocity.
    double cx = 0;
    double cy = 0;
    double ux = 0;
    double uy = 0;
    for (int i = 0; i < s.bodyCount(); i++) {
      Body b = s.body(i);
      double m = b.getMass();
      cx += m * b.getWorldCenter().x;
      cy += m * b.getWorldCenter().y;
      ux += m * b.getLinearVelocity().x;
      uy += m * b.getLinearVelocity().y;
    }
    cx /= mass;
    cy /= mass;
    ux /= mass;
    uy /= mass;
    vx += headingGain * (ux - vx);
    vy += headingGain * (uy - vy);
    double speed = Math.hypot(vx, vy);
    double dx = speed > 1e-9 ? vx / speed : 1;
    double dy = speed > 1e-9 ? vy / speed : 0;
    // The tail tip in the world: the tail body's transform applied to the tip's local point.
    Transform xf = tail.getTransform();
    double px = xf.q.c * local.x - xf.q.s * local.y + xf.p.x;
    double py = xf.q.s * local.x + xf.q.c * local.y + xf.p.y;
    double h = -(px - cx) * dy + (py - cy) * dx;
    if (!haveMean) {
      mean = h;
      haveMean = true;
    } else {
      mean += meanGain * (h - mean);
    }
    double u = h - mean;
    if (counted) {
      power.add(s.stepPositiveWork(), dt, mass);
      along += (ux * dx + uy * dy) * dt;
      seconds += dt;
      if (hasGait) {
        double step = dt / gaitPeriod(s);
        gaitFrequencies += step;
        cycle(h, step);
      }
      beat(u, h, t);
    }
    lastU = u;
    lastT = t;
  }

  /** One counted step of the gait clock's cycles: the phase advanced by {@code step} (dt / T), h's extremes. */
  private void cycle(double h, double step) {
    if (Double.isNaN(cycleMax)) {
      cycleMax = h;
      cycleMin = h;
      return; // the first counted step starts the first cycle
    }
    cycleMax = Math.max(cycleMax, h);
    cycleMin = Math.min(cycleMin, h);
    cyclePhase += step;
    if (cyclePhase >= 1) {
      cyclePhase -= 1;
      cycles++;
      cycleAmplitudes += cycleMax - cycleMin;
      cycleMax = h;
      cycleMin = h;
    }
  }

  /** One counted step of the tail beat's detector at lateral position {@code h} ({@code u} from its mean). */
  private void beat(double u, double h, double t) {
    if (!Double.isNaN(lastU) && lastU < 0 && u >= 0) {
      crossing = lastT + (t - lastT) * (-lastU) / (u - lastU);
    }
    if (!Double.isNaN(beatMax)) {
      beatMax = Math.max(beatMax, h);
      beatMin = Math.min(beatMin, h);
    }
    double width = Math.max(band, BAND * lastBeat);
    if (u < -width) {
      state = -1;
    } else if (u > width) {
      if (state == -1 && !Double.isNaN(crossing)) {
        if (Double.isNaN(first)) {
          first = crossing;
        } else {
          beats++;
          lastBeat = beatMax - beatMin;
          beatAmplitudes += lastBeat;
          last = crossing;
        }
        beatMax = h;
        beatMin = h;
      }
      state = 1;
    }
  }

  private static double gaitPeriod(Swimmer s) {
    for (int d = 0; d < s.driveCount(); d++) {
      if (s.drive(d) instanceof GaitDrive g) {
        return g.period();
      }
    }
    return Double.NaN;
  }

  /** The stroke as measured so far. */
  public StrokeMetrics metrics() {
    double tail = beats > 0 && last > first ? beats / (last - first) : Double.NaN;
    double a = hasGait ? (cycles > 0 ? cycleAmplitudes / cycles : Double.NaN)
        : beats > 0 ? beatAmplitudes / beats : Double.NaN;
    return new StrokeMetrics(started ? mass : Double.NaN, power.meanPower(), power.peakPower(),
        hasGait && seconds > 0 ? gaitFrequencies / seconds : Double.NaN, tail, a,
        seconds > 0 ? along / seconds : Double.NaN, started ? length : Double.NaN, viscosity);
  }
}
