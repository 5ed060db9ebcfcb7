package org.swim2d.physics;

import java.util.Arrays;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.collision.shapes.ShapeType;
import org.jbox2d.common.Transform;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;

/**
 * The hydrodynamic model's forces on one wet fixture ({@link FluidModel#HYDRODYNAMIC}; docs/physics.md section 12):
 * per submerged edge, pressure drag on the normal velocity and skin friction on the tangential one; per fixture,
 * from its equivalent ellipse, the added mass (its tensor for the implicit step, and the velocity-dependent
 * Kirchhoff terms applied here), the circulatory lift of a plate-like part and the Magnus lift. Allocates nothing.
 *
 * @implNote Not thread-safe; one per {@link FluidController}.
 */
final class Hydrodynamics {
  /** Blasius (1908) holds below this Reynolds number; above it the larger of Blasius and Prandtl-Schlichting. */
  static final double TRANSITION_RE = 5e5;

  private final Vec2 point = new Vec2();
  // The equivalent ellipse of each fixture slot (FluidController's walk order), kept with the shape it is of:
  // centre, axis, semi-axes, area (7 each).
  private Shape[] keptShape = new Shape[16];
  private double[] kept = new double[7 * 16];
  private final Vec2 force = new Vec2();

  // The fixture's equivalent ellipse, in the body frame: centre, unit major axis, semi-axes, full area.
  private double localCx;
  private double localCy;
  private double localUx;
  private double localUy;
  private double semiMajor;
  private double semiMinor;
  private double fullArea;
  // The next fixtureForces' chord for the lift, if the fixture is a piece of a limb (world unit axis, half length,
  // plate weight); otherwise the ellipse's own.
  private boolean limbChord;
  private double chordUx;
  private double chordUy;
  private double halfChord;
  private double plateWeight;

  /**
   * The next {@link #fixtureForces}' lift sees the fixture as a piece of a limb: chord along unit (ux, uy) (world)
   * of length {@code chord}, plate weight {@code plate} (1 - half-width / half the limb's length).
   */
  void limbChord(double ux, double uy, double chord, double plate) {
    limbChord = true;
    chordUx = ux;
    chordUy = uy;
    halfChord = chord / 2;
    plateWeight = plate;
  }

  /** The next {@link #fixtureForces}' lift uses the fixture's own ellipse. */
  void ownChord() {
    limbChord = false;
  }

  /**
   * Skin-friction coefficient of one side of a flat plate at Reynolds number {@code re}: Blasius (1908)
   * {@code 1.328 / sqrt(Re)} (laminar), and above {@link #TRANSITION_RE} the larger of that and Prandtl-Schlichting's
   * {@code 0.455 / (log10 Re)^2.58 - 1700 / Re} (transition at 5e5, turbulent beyond; Schlichting, Boundary-Layer
   * Theory), so the law is continuous. The turbulent term's {@code 0.455 (log10 Re)^-2.58} is read from
   * {@link #turbulentTable} (within 2e-6 of it), not computed by three transcendental functions per sample.
   */
  static double frictionCoefficient(double re) {
    double laminar = 1.328 / Math.sqrt(re);
    if (re <= TRANSITION_RE) {
      return laminar;
    }
    return Math.max(laminar, turbulentPowerLaw(re) - 1700 / re);
  }

  // 0.455 (log10 Re)^-2.58 tabulated per binary exponent e of Re (Re = m 2^e, 1 <= m < 2) at TABLE_POINTS + 1
  // equally spaced mantissas, read by linear interpolation in m: the law's curvature in m keeps that within 2e-6
  // of the law (measured over Re 5e5 to 1e15 in HydroDragTest), well inside the law's own few per cent.
  private static final int TABLE_POINTS = 128;
  private static final int TABLE_FIRST_EXPONENT = 18; // 2^18 < 5e5
  private static final int TABLE_LAST_EXPONENT = 50; // Re below 2^51 = 2.3e15
  private static final double[] TURBULENT = turbulentTable();

  /** The table: row e - 18 holds 0.455 (log10 (m 2^e))^-2.58 at m = 1 + i / 128, i = 0..128 (StrictMath). */
  private static double[] turbulentTable() {
    int rows = TABLE_LAST_EXPONENT - TABLE_FIRST_EXPONENT + 1;
    double[] t = new double[rows * (TABLE_POINTS + 1)];
    for (int r = 0; r < rows; r++) {
      for (int i = 0; i <= TABLE_POINTS; i++) {
        double re = StrictMath.scalb(1 + (double) i / TABLE_POINTS, TABLE_FIRST_EXPONENT + r);
        t[r * (TABLE_POINTS + 1) + i] = 0.455 * StrictMath.pow(StrictMath.log10(re), -2.58);
      }
    }
    return t;
  }

  /** 0.455 (log10 re)^-2.58 for re above 2^18, from the table (exactly computed beyond it). */
  static double turbulentPowerLaw(double re) {
    int e = Math.getExponent(re);
    if (e < TABLE_FIRST_EXPONENT || e > TABLE_LAST_EXPONENT) {
      return 0.455 * StrictMath.exp(-2.58 * StrictMath.log(StrictMath.log10(re)));
    }
    double x = (Math.scalb(re, -e) - 1) * TABLE_POINTS; // 0 <= x < TABLE_POINTS, exact
    int i = (int) x;
    double f = x - i;
    int at = (e - TABLE_FIRST_EXPONENT) * (TABLE_POINTS + 1) + i;
    return TURBULENT[at] + f * (TURBULENT[at + 1] - TURBULENT[at]);
  }

  /**
   * The fixture's equivalent ellipse: principal axes of its area's second moments, semi-axes its half extents along
   * them (a box L x t gives L/2 and t/2; a circle its radius). False for shapes without area.
   */
  boolean ellipse(Shape shape, int slot) {
    if (slot < keptShape.length && keptShape[slot] == shape) { // a fixture's shape is fixed: kept from the last step
      int k = 7 * slot;
      localCx = kept[k];
      localCy = kept[k + 1];
      localUx = kept[k + 2];
      localUy = kept[k + 3];
      semiMajor = kept[k + 4];
      semiMinor = kept[k + 5];
      fullArea = kept[k + 6];
      return fullArea > 0;
    }
    boolean has = ellipse(shape);
    if (slot >= keptShape.length) {
      keptShape = Arrays.copyOf(keptShape, Math.max(2 * keptShape.length, slot + 1));
      kept = Arrays.copyOf(kept, 7 * keptShape.length);
    }
    keptShape[slot] = shape;
    int k = 7 * slot;
    kept[k] = localCx;
    kept[k + 1] = localCy;
    kept[k + 2] = localUx;
    kept[k + 3] = localUy;
    kept[k + 4] = semiMajor;
    kept[k + 5] = semiMinor;
    kept[k + 6] = has ? fullArea : 0;
    return has;
  }

  /** {@link #ellipse(Shape, int)} without keeping it. */
  boolean ellipse(Shape shape) {
    if (shape.getType() == ShapeType.CIRCLE) {
      CircleShape c = (CircleShape) shape;
      localCx = c.m_p.x;
      localCy = c.m_p.y;
      localUx = 1;
      localUy = 0;
      semiMajor = c.m_radius;
      semiMinor = c.m_radius;
      fullArea = Math.PI * semiMajor * semiMajor;
      return fullArea > 0;
    }
    if (shape.getType() != ShapeType.POLYGON) {
      return false;
    }
    PolygonShape p = (PolygonShape) shape;
    int n = p.getVertexCount();
    Vec2[] v = p.m_vertices;
    // Area, centroid and second moments by the triangle fan from the origin.
    double area = 0;
    double sx = 0;
    double sy = 0;
    double sxx = 0;
    double syy = 0;
    double sxy = 0;
    for (int i = 0; i < n; i++) {
      double x0 = v[i].x;
      double y0 = v[i].y;
      double x1 = v[i + 1 == n ? 0 : i + 1].x;
      double y1 = v[i + 1 == n ? 0 : i + 1].y;
      double cross = x0 * y1 - x1 * y0;
      area += cross / 2;
      sx += (x0 + x1) * cross / 6;
      sy += (y0 + y1) * cross / 6;
      sxx += (x0 * x0 + x0 * x1 + x1 * x1) * cross / 12;
      syy += (y0 * y0 + y0 * y1 + y1 * y1) * cross / 12;
      sxy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cross / 24;
    }
    if (!(area > 0)) {
      return false;
    }
    double cx = sx / area;
    double cy = sy / area;
    double cxx = sxx - area * cx * cx;
    double cyy = syy - area * cy * cy;
    double cxy = sxy - area * cx * cy;
    // Major eigenvector of [[cxx, cxy], [cxy, cyy]]: the better conditioned of the two candidate forms.
    double half = (cxx - cyy) / 2;
    double major = (cxx + cyy) / 2 + Math.sqrt(half * half + cxy * cxy);
    double ax = major - cyy;
    double ay = cxy;
    double bx = cxy;
    double by = major - cxx;
    double na = ax * ax + ay * ay;
    double nb = bx * bx + by * by;
    double ux;
    double uy;
    if (Math.max(na, nb) <= 1e-24 * major * major) {
      ux = 1; // isotropic: any axis
      uy = 0;
    } else if (na >= nb) {
      double l = Math.sqrt(na);
      ux = ax / l;
      uy = ay / l;
    } else {
      double l = Math.sqrt(nb);
      ux = bx / l;
      uy = by / l;
    }
    double minU = Double.POSITIVE_INFINITY;
    double maxU = Double.NEGATIVE_INFINITY;
    double minN = Double.POSITIVE_INFINITY;
    double maxN = Double.NEGATIVE_INFINITY;
    for (int i = 0; i < n; i++) {
      double dx = v[i].x - cx;
      double dy = v[i].y - cy;
      double along = dx * ux + dy * uy;
      double across = -dx * uy + dy * ux;
      minU = Math.min(minU, along);
      maxU = Math.max(maxU, along);
      minN = Math.min(minN, across);
      maxN = Math.max(maxN, across);
    }
    localCx = cx;
    localCy = cy;
    localUx = ux;
    localUy = uy;
    semiMajor = (maxU - minU) / 2;
    semiMinor = (maxN - minN) / 2;
    fullArea = area;
    return true;
  }

  /** Full-fixture area of the last {@link #ellipse}. */
  double fullArea() {
    return fullArea;
  }

  double semiMajor() {
    return semiMajor;
  }

  double semiMinor() {
    return semiMinor;
  }

  /** The last {@link #ellipse}'s centre and unit major axis, body frame. */
  double centreX() {
    return localCx;
  }

  double centreY() {
    return localCy;
  }

  double axisX() {
    return localUx;
  }

  double axisY() {
    return localUy;
  }

  /**
   * Pressure drag and skin friction at one end (weight 1/2) of a submerged edge e of length {@code length} with unit
   * outward normal n, at p moving at v relative to the fluid, on the part {@code wetLength} of it the fluid meets
   * (the whole edge but for a face a limb's neighbour covers, {@link Limbs}), |e| below:
   * {@code F = -1/2 rho C_D (v.n)^2 (|e|/2) n} when the face leads (v.n > 0), and on every wet edge
   * {@code F = -1/2 rho C_f(Re) |v.t| (v.t) (|e|/2) t}, t = e/|e|, Re = |v.t| L / nu with L the fixture's major
   * axis 2a.
   */
  void edgeSample(Body body, double px, double py, double vx, double vy, double ex, double ey, double length,
                  double wetLength, double nx, double ny, FluidParams fluid, double referenceLength,
                  boolean recording, ForceSamples drag, ForceSamples friction, double[] damping, int at) {
    double rho = fluid.density();
    double half = wetLength / 2;
    float sx = (float) px;
    float sy = (float) py;
    double normalSpeed = vx * nx + vy * ny;
    if (normalSpeed > 0 && fluid.pressureDrag() > 0) {
      double magnitude = 0.5 * rho * fluid.pressureDrag() * normalSpeed * normalSpeed * half;
      float fx = (float) (-magnitude * nx);
      float fy = (float) (-magnitude * ny);
      point.set(sx, sy);
      force.set(fx, fy);
      body.applyForce(force, point);
      if (recording) {
        drag.add(sx, sy, fx, fy);
      }
      // dF/dv = -2 |F| / (v.n) n n^T: the damping the implicit step takes into account.
      addDamping(body, px, py, 2 * magnitude / normalSpeed, nx, ny, damping, at);
    }
    double tx = ex / length;
    double ty = ey / length;
    double tangential = vx * tx + vy * ty;
    double nu = fluid.viscosity();
    if (nu > 0 && tangential != 0 && referenceLength > 0) {
      double speed = Math.abs(tangential);
      double re = speed * referenceLength / nu;
      double cf = frictionCoefficient(re);
      double magnitude = 0.5 * rho * cf * speed * tangential * half;
      float fx = (float) (-magnitude * tx);
      float fy = (float) (-magnitude * ty);
      point.set(sx, sy);
      force.set(fx, fy);
      body.applyForce(force, point);
      if (recording) {
        friction.add(sx, sy, fx, fy);
      }
      // |F| grows as |v.t|^1.5 (laminar) to about ^1.85 (turbulent): dF/dv = -k |F| / |v.t| t t^T.
      double k = re <= TRANSITION_RE ? 1.5 : 1.85;
      addDamping(body, px, py, k * Math.abs(magnitude) / speed, tx, ty, damping, at);
    }
  }

  /**
   * Adds the damping {@code c d d^T} of a force at p (dF/dv_p = -c d d^T, d a unit vector) to a body's 3 x 3
   * damping about its centre of mass, {@code J_p^T c d d^T J_p} with v_p = J_p (v, w).
   */
  static void addDamping(Body body, double px, double py, double c, double dx, double dy, double[] damping,
                                 int at) {
    // Rank one: J_p^T d = (d_x, d_y, r x d), so the term is c j j^T.
    Vec2 center = body.getWorldCenter();
    double jw = (px - center.x) * dy - (py - center.y) * dx;
    double cx = c * dx;
    double cy = c * dy;
    double cw = c * jw;
    damping[at] += cx * dx;
    damping[at + 1] += cx * dy;
    damping[at + 2] += cx * jw;
    damping[at + 3] += cy * dx;
    damping[at + 4] += cy * dy;
    damping[at + 5] += cy * jw;
    damping[at + 6] += cw * dx;
    damping[at + 7] += cw * dy;
    damping[at + 8] += cw * jw;
  }

  /**
   * Adds {@code J_p^T G J_q} to a body's 3 x 3 damping (row-major at {@code at}): the force at p whose derivative by
   * the velocity at q is {@code -G}, G = [[gxx, gxy], [gyx, gyy]].
   */
  static void addJacobian(Body body, double px, double py, double qx, double qy, double gxx, double gxy, double gyx,
                          double gyy, double[] damping, int at) {
    Vec2 center = body.getWorldCenter();
    double prx = -(py - center.y); // w-column of J_p: (-r_y, r_x)
    double pry = px - center.x;
    double qrx = -(qy - center.y);
    double qry = qx - center.x;
    // G J_q: columns (v_x, v_y, w)
    double g0w = gxx * qrx + gxy * qry;
    double g1w = gyx * qrx + gyy * qry;
    damping[at] += gxx;
    damping[at + 1] += gxy;
    damping[at + 2] += g0w;
    damping[at + 3] += gyx;
    damping[at + 4] += gyy;
    damping[at + 5] += g1w;
    damping[at + 6] += prx * gxx + pry * gyx;
    damping[at + 7] += prx * gxy + pry * gyy;
    damping[at + 8] += prx * g0w + pry * g1w;
  }

  /**
   * The fixture's forces from its equivalent ellipse ({@link #ellipse} first), wet fraction {@code wet} and wet
   * centroid (cx, cy): the added-mass tensor about the body's centre of mass, added into {@code tensor} at
   * {@code at} (xx, xy, yy, xw, yw, ww), for the implicit step; the velocity-dependent Kirchhoff terms; the
   * circulatory lift of a plate-like part at its quarter chord; the Magnus lift.
   */
  void fixtureForces(Body body, FluidParams fluid, double wet, double cx, double cy, double[] tensor, int at,
                     boolean recording, ForceSamples lift, double sinStall, double cosStall, double[] damping,
                     int dampingAt) {
    Transform xf = body.getTransform();
    double c = xf.q.c;
    double s = xf.q.s;
    double norm = Math.sqrt(c * c + s * s); // JBox2D's table rotation is not quite orthonormal
    double ux = (c * localUx - s * localUy) / norm;
    double uy = (s * localUx + c * localUy) / norm;
    double nx = -uy;
    double ny = ux;
    double a = semiMajor;
    double b = semiMinor;
    double rho = fluid.density();
    Vec2 center = body.getWorldCenter();
    double rx = cx - center.x;
    double ry = cy - center.y;
    Vec2 linear = body.getLinearVelocity();
    double w = body.getAngularVelocity();
    double vx = linear.x - w * ry - fluid.flowVelocity();
    double vy = linear.y + w * rx - fluid.flowVelocityUp(); // - 0 leaves a still fluid's bits

    // Added mass of an ellipse in potential flow (Newman 1977, Marine Hydrodynamics, section 4.13; Brennen 1982):
    // along the major axis rho pi b^2, across it rho pi a^2, in rotation rho pi (a^2 - b^2)^2 / 8; a plate (b = 0) of
    // chord c = 2a gives rho pi (c/2)^2 and rho pi c^4 / 128. Scaled by the wet fraction.
    double scale = wet * fluid.addedMass() * rho * Math.PI;
    double mu = scale * b * b;
    double mv = scale * a * a;
    double d = a * a - b * b;
    double mr = scale * d * d / 8;
    if (scale > 0) {
      // Translational tensor M_t = mu u u^T + mv n n^T at the centroid, moved to the centre of mass.
      double txx = mu * ux * ux + mv * nx * nx;
      double txy = mu * ux * uy + mv * nx * ny;
      double tyy = mu * uy * uy + mv * ny * ny;
      tensor[at] += txx;
      tensor[at + 1] += txy;
      tensor[at + 2] += tyy;
      tensor[at + 3] += -txx * ry + txy * rx;
      tensor[at + 4] += -txy * ry + tyy * rx;
      tensor[at + 5] += mr + txx * ry * ry - 2 * txy * rx * ry + tyy * rx * rx;
      // Kirchhoff's velocity terms (Lamb 1932, section 126), in the ellipse's axes with U1 = V.u, U2 = V.n:
      // F = (mv - mu) w (U2, U1), moment (Munk) (mu - mv) U1 U2; plus w^2 M_t r, the centripetal part of the
      // centroid's acceleration that the implicit step (which sees the centre's) leaves out.
      double u1 = vx * ux + vy * uy;
      double u2 = vx * nx + vy * ny;
      double k = (mv - mu) * w;
      double fx = k * (u2 * ux + u1 * nx);
      double fy = k * (u2 * uy + u1 * ny);
      double ru = rx * ux + ry * uy;
      double rn = rx * nx + ry * ny;
      fx += w * w * (mu * ru * ux + mv * rn * nx);
      fy += w * w * (mu * ru * uy + mv * rn * ny);
      point.set((float) cx, (float) cy);
      force.set((float) fx, (float) fy);
      body.applyForce(force, point);
      body.applyTorque((float) ((mu - mv) * u1 * u2));
    }

    double speed2 = vx * vx + vy * vy;
    if (speed2 == 0) {
      return;
    }
    double speed = Math.sqrt(speed2);
    // Quasi-steady circulatory lift (thin aerofoil, Kutta condition): C_L = k sin(alpha) up to the stall angle,
    // then k sin(stall) cos(alpha) / cos(stall), falling to 0 broadside; weighted by 1 - b/a (a plate 1, a circle
    // 0); at the quarter chord from the leading edge; perpendicular to the relative velocity.
    double plate = a > 0 ? Math.max(0, 1 - b / a) : 0;
    double lux = ux;
    double luy = uy;
    if (limbChord) { // a piece of a limb: its chord runs along the limb, its plate weight is the limb's
      plate = plateWeight;
      lux = chordUx;
      luy = chordUy;
      a = halfChord;
    }
    if (plate > 0 && fluid.liftSlope() > 0) {
      if (vx * lux + vy * luy < 0) { // the chord points where the part moves
        lux = -lux;
        luy = -luy;
      }
      double lnx = -luy;
      double lny = lux;
      double sinA = (vx * lnx + vy * lny) / speed;
      double cosA = (vx * lux + vy * luy) / speed;
      double cl = Math.abs(sinA) <= sinStall ? fluid.liftSlope() * sinA
          : fluid.liftSlope() * sinStall * cosA / cosStall * Math.signum(sinA);
      double magnitude = -0.5 * rho * wet * plate * 2 * a * cl * speed; // times (-v_y, v_x)
      float lx = (float) (magnitude * -vy);
      float ly = (float) (magnitude * vx);
      float px = (float) (cx + a / 2 * lux);
      float py = (float) (cy + a / 2 * luy);
      point.set(px, py);
      force.set(lx, ly);
      body.applyForce(force, point);
      if (recording) {
        lift.add(px, py, lx, ly);
      }
      // Below stall the lift is, across the chord, a damping of the normal velocity: F.n = -q |V| (V.n) cos(alpha)
      // with q = 1/2 rho wet plate 2a k. The implicit step takes q |V| n n^T (at the quarter chord, against the
      // centroid's velocity); the rest of dF/dV turns V and is left explicit, as is the lift beyond stall.
      if (Math.abs(sinA) <= sinStall) {
        double q = 0.5 * rho * wet * plate * 2 * a * fluid.liftSlope() * speed * cosA;
        addJacobian(body, px, py, cx, cy, q * lnx * lnx, q * lnx * lny, q * lny * lnx, q * lny * lny, damping,
            dampingAt);
      }
    }
    // Magnus lift, F = C_M rho A_wet w z x v (MuJoCo's form in 2-D).
    if (fluid.magnus() > 0 && w != 0) {
      double k = fluid.magnus() * rho * wet * fullArea * w;
      float lx = (float) (k * -vy);
      float ly = (float) (k * vx);
      point.set((float) cx, (float) cy);
      force.set(lx, ly);
      body.applyForce(force, point);
      if (recording) {
        lift.add((float) cx, (float) cy, lx, ly);
      }
    }
  }
}
