package org.swim2d.physics;

import java.util.Arrays;
import java.util.Objects;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.collision.shapes.ShapeType;
import org.jbox2d.common.Settings;
import org.jbox2d.common.Sweep;
import org.jbox2d.common.Transform;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.Fixture;

/**
 * Applies the fluid's forces to the registered bodies, fixture by fixture, from their current state (step 1 of
 * the original's order of operations; docs/original.md section 2):
 * <ul>
 *   <li>buoyancy (eq. 1): {@code rho C_b A_sub |g|} straight up at the submerged centroid;</li>
 *   <li>drag (eq. 2): at both ends of each submerged leading edge, weight 1/2 each,
 *       {@code F = -C_d L_perp (1/2) |v.n|^p n} along the outward normal n;</li>
 *   <li>lift (off unless {@code liftCoefficient > 0}): at the same points,
 *       {@code C_L (1/2) (n.v^)(e^.v^) |e| |v|^p} along v^ turned +90 degrees.</li>
 * </ul>
 * Polygons are clipped exactly; circles get the exact circular-segment buoyancy and drag on 16 chords of their
 * wet arc. Only dynamic, active bodies feel the fluid. {@link #apply()} allocates nothing (arrays grow only in
 * {@link #add} or when a fixture was added to a body after it was registered), computes in double and applies
 * float forces. What it applied stays readable until the next call, for drawing and tests (unless recording is
 * switched off).
 *
 * @implNote Not thread-safe; one controller per world.
 */
public final class FluidController {
  /** Longest wet chain of one fixture: a circle's 16 chords (17 points) or an 8-gon's 9. */
  private static final int MAX_CHAIN = Math.max(Settings.maxPolygonVertices, Submerged.CIRCLE_CHORDS) + 1;
  private static final int MAX_SAMPLES = 2 * (MAX_CHAIN - 1);

  private FluidParams params;
  private boolean recording = true;
  private Body[] bodies = new Body[8];
  private int bodyCount;

  // Per-fixture scratch, in double.
  private final double[] vertexX = new double[MAX_CHAIN];
  private final double[] vertexY = new double[MAX_CHAIN];
  private final double[] chainX = new double[MAX_CHAIN];
  private final double[] chainY = new double[MAX_CHAIN];
  private final double[] velocityX = new double[MAX_CHAIN];
  private final double[] velocityY = new double[MAX_CHAIN];
  private final double[] centroid = new double[2];
  private final Vec2 point = new Vec2();
  private final Vec2 force = new Vec2();

  private final SubmergedPieces pieces = new SubmergedPieces();
  private final ForceSamples drag = new ForceSamples();
  private final ForceSamples lift = new ForceSamples();
  private final ForceSamples friction = new ForceSamples();

  // The hydrodynamic model: its forces, and per registered body the added-mass tensor about the centre of mass
  // (xx, xy, yy, xw, yw, ww) and the velocity (vx, vy, w) that the last apply() saw, for the implicit step.
  private final Hydrodynamics hydro = new Hydrodynamics();
  private double[] addedMass = new double[6 * 8];
  private double[] damping = new double[9 * 8]; // -dF/d(v, w) of drag, friction and lift, 3 x 3 row-major
  private double[] before = new double[3 * 8];
  // integrateAddedMass's scratch per body: the velocity the world step left, the implicit one, K^-1 (3 x 3).
  private double[] raw = new double[3 * 8];
  private double[] solved = new double[3 * 8];
  private double[] inverseK = new double[9 * 8];
  private double[] startCos = new double[8]; // each body's orientation at apply(), the step's start
  private double[] startSin = new double[8];
  private final JointProjection joints = new JointProjection();
  private final Limbs limbs = new Limbs();
  private boolean addedMassPending;
  // lendAddedMass: per body the mass and rotational inertia lent for the step, and the body's own, given back after.
  private double[] lentMass = new double[8];
  private double[] lentInertia = new double[8];
  private float[] savedMass = new float[8];
  private float[] savedInertia = new float[8];
  private boolean massLent;
  private boolean implicitDrag; // Integration.IMPLICIT: the paper's drag integrated by linearised backward Euler
  private double step; // the physics step h of the implicit drag, s
  private double dragX; // the body's drag of this apply() as a force at its centre of mass and a torque about it
  private double dragY;
  private double dragTorque;
  private final double[] system = new double[9]; // K of a 3 x 3 solve, row-major
  private final double[] solution = new double[3];
  private final Vec2 velocity = new Vec2();

  public FluidController(FluidParams params) {
    this.params = Objects.requireNonNull(params, "params");
  }

  public FluidParams params() {
    return params;
  }

  /** Replaces the fluid; takes effect at the next {@link #apply()} (the GUI changes it live). */
  public void setParams(FluidParams p) {
    params = Objects.requireNonNull(p, "params");
  }

  /**
   * How the paper's drag is integrated over a physics step of {@code h} seconds (the hydrodynamic model's forces are
   * always integrated implicitly, {@link #integrateAddedMass}); takes effect at the next {@link #apply()}.
   */
  public void setIntegration(Integration integration, double h) {
    if (!(h > 0) || !Double.isFinite(h)) {
      throw new IllegalArgumentException("the physics step must be finite and > 0, but was " + h);
    }
    implicitDrag = Objects.requireNonNull(integration, "integration") == Integration.IMPLICIT;
    step = h;
  }

  /**
   * {@link Integration#IMPLICIT}: replaces body {@code b}'s drag F (as a force at the centre and a torque) by
   * {@code M (M + h D)^-1 F}, D = -dF/d(v, w) its damping, so that the world step's velocity change of a free body,
   * {@code h M^-1 F'}, is the linearised backward Euler step {@code (M + h D) dv = h F}: stable for any h (the drag
   * cannot reverse the body's motion in one step, which the explicit step's {@code h D / M} of order 1 does to a
   * light fin at 60 Hz) and first order like the explicit one. The joints then solve the step with that force, so a
   * chain stays together; a body in a chain is damped as if alone (the chain's inertia would let it take more), an
   * error of order h that vanishes with the step like the explicit step's.
   */
  private void implicitDrag(Body body, int b) {
    double m = body.getMass();
    double inertia = body.m_I;
    int d = 9 * b;
    if (!(m > 0) || !(inertia > 0) || damping[d] + damping[d + 4] + damping[d + 8] == 0) {
      return;
    }
    double h = step;
    double[] k = system;
    for (int i = 0; i < 9; i++) {
      k[i] = h * damping[d + i];
    }
    k[0] += m;
    k[4] += m;
    k[8] += inertia;
    if (!solve3(k, dragX, dragY, dragTorque, solution)) {
      return;
    }
    force.set((float) (m * solution[0] - dragX), (float) (m * solution[1] - dragY));
    body.applyForceToCenter(force);
    body.applyTorque((float) (inertia * solution[2] - dragTorque));
  }

  /** Solves K x = r for a 3 x 3 K (row-major) by Cramer's rule; false if K is singular. */
  private static boolean solve3(double[] k, double r0, double r1, double r2, double[] x) {
    double c00 = k[4] * k[8] - k[5] * k[7];
    double c01 = k[5] * k[6] - k[3] * k[8];
    double c02 = k[3] * k[7] - k[4] * k[6];
    double det = k[0] * c00 + k[1] * c01 + k[2] * c02;
    if (!(Math.abs(det) > 0)) {
      return false;
    }
    x[0] = (r0 * c00 + r1 * (k[2] * k[7] - k[1] * k[8]) + r2 * (k[1] * k[5] - k[2] * k[4])) / det;
    x[1] = (r0 * c01 + r1 * (k[0] * k[8] - k[2] * k[6]) + r2 * (k[2] * k[3] - k[0] * k[5])) / det;
    x[2] = (r0 * c02 + r1 * (k[1] * k[6] - k[0] * k[7]) + r2 * (k[0] * k[4] - k[1] * k[3])) / det;
    return true;
  }

  /**
   * Whether {@link #apply()} keeps what it applied (pieces, drag and lift samples) for reading afterwards; on by
   * default. Off changes no force, only leaves the record empty: the optimizer's evaluations, which never read
   * it, save the copying (about a tenth of the fluid's time).
   */
  public void setRecording(boolean on) {
    recording = on;
  }

  public boolean recording() {
    return recording;
  }

  /** Registers a body with the fluid; adding a body twice has no further effect. */
  public void add(Body body) {
    Objects.requireNonNull(body, "body");
    for (int i = 0; i < bodyCount; i++) {
      if (bodies[i] == body) {
        return;
      }
    }
    if (bodyCount == bodies.length) {
      bodies = Arrays.copyOf(bodies, 2 * bodies.length);
      addedMass = Arrays.copyOf(addedMass, 6 * bodies.length);
      damping = Arrays.copyOf(damping, 9 * bodies.length);
      before = Arrays.copyOf(before, 3 * bodies.length);
      raw = Arrays.copyOf(raw, 3 * bodies.length);
      solved = Arrays.copyOf(solved, 3 * bodies.length);
      inverseK = Arrays.copyOf(inverseK, 9 * bodies.length);
      startCos = Arrays.copyOf(startCos, bodies.length);
      startSin = Arrays.copyOf(startSin, bodies.length);
      lentMass = Arrays.copyOf(lentMass, bodies.length);
      lentInertia = Arrays.copyOf(lentInertia, bodies.length);
      savedMass = Arrays.copyOf(savedMass, bodies.length);
      savedInertia = Arrays.copyOf(savedInertia, bodies.length);
    }
    bodies[bodyCount++] = body;
    // Reserve the records for the worst case of every registered fixture wet, so apply() never grows them.
    int fixtures = 0;
    for (int i = 0; i < bodyCount; i++) {
      for (Fixture f = bodies[i].getFixtureList(); f != null; f = f.getNext()) {
        fixtures++;
      }
    }
    pieces.reserve(fixtures, fixtures * MAX_CHAIN);
    drag.reserve(fixtures * MAX_SAMPLES);
    lift.reserve(fixtures * MAX_SAMPLES);
    friction.reserve(fixtures * MAX_SAMPLES);
  }

  /** Unregisters a body (call before destroying it in the world); unknown bodies are ignored. */
  public void remove(Body body) {
    for (int i = 0; i < bodyCount; i++) {
      if (bodies[i] == body) {
        System.arraycopy(bodies, i + 1, bodies, i, bodyCount - i - 1);
        System.arraycopy(addedMass, 6 * (i + 1), addedMass, 6 * i, 6 * (bodyCount - i - 1));
        System.arraycopy(damping, 9 * (i + 1), damping, 9 * i, 9 * (bodyCount - i - 1));
        System.arraycopy(before, 3 * (i + 1), before, 3 * i, 3 * (bodyCount - i - 1));
        bodies[--bodyCount] = null;
        return;
      }
    }
  }

  public int bodyCount() {
    return bodyCount;
  }

  /**
   * Computes and applies buoyancy, drag and lift to every registered body from its current state. In the
   * hydrodynamic model it also keeps each body's added-mass tensor and velocity for {@link #integrateAddedMass},
   * which the world step must follow.
   */
  public void apply() {
    FluidParams fluid = params; // one consistent fluid for the whole step
    boolean hydrodynamic = fluid.model() == FluidModel.HYDRODYNAMIC;
    boolean implicit = !hydrodynamic && implicitDrag;
    pieces.clear();
    drag.clear();
    lift.clear();
    friction.clear();
    double sinStall = hydrodynamic ? StrictMath.sin(fluid.stallAngle()) : 0;
    double cosStall = hydrodynamic ? StrictMath.cos(fluid.stallAngle()) : 1;
    int slot = 0; // each registered fixture's place in this walk, for the ellipses kept from step to step
    if (hydrodynamic) {
      findLimbs();
    }
    for (int b = 0; b < bodyCount; b++) {
      Body body = bodies[b];
      if (hydrodynamic || implicit) {
        Arrays.fill(addedMass, 6 * b, 6 * b + 6, 0);
        Arrays.fill(damping, 9 * b, 9 * b + 9, 0);
        lentMass[b] = 0;
        lentInertia[b] = 0;
      }
      if (body.getType() != BodyType.DYNAMIC || !body.isActive()) {
        continue;
      }
      if (hydrodynamic) {
        before[3 * b] = body.getLinearVelocity().x;
        before[3 * b + 1] = body.getLinearVelocity().y;
        before[3 * b + 2] = body.getAngularVelocity();
        startCos[b] = body.getTransform().q.c;
        startSin[b] = body.getTransform().q.s;
      }
      Vec2 g = body.getWorld().getGravity();
      double gravity = Math.sqrt((double) g.x * g.x + (double) g.y * g.y);
      dragX = 0;
      dragY = 0;
      dragTorque = 0;
      for (Fixture f = body.getFixtureList(); f != null; f = f.getNext()) {
        applyToFixture(body, b, f, fluid, gravity, sinStall, cosStall, slot++);
      }
      if (implicit) {
        implicitDrag(body, b);
      }
    }
    addedMassPending = hydrodynamic;
  }

  /** The hydrodynamic model's limbs ({@link Limbs}): every registered fixture's ellipse, then the joints. */
  private void findLimbs() {
    limbs.clear(bodyCount);
    int slot = 0; // as apply() walks them
    for (int b = 0; b < bodyCount; b++) {
      Body body = bodies[b];
      boolean live = body.getType() == BodyType.DYNAMIC && body.isActive();
      for (Fixture f = body.getFixtureList(); f != null; f = f.getNext()) {
        if (live && hydro.ellipse(f.getShape(), slot)) {
          limbs.offer(b, hydro.centreX(), hydro.centreY(), hydro.axisX(), hydro.axisY(), hydro.semiMajor(),
              hydro.semiMinor());
        }
        if (live) {
          slot++;
        }
      }
    }
    limbs.limbs(bodies);
  }

  /**
   * The hydrodynamic model, just before the world step that follows {@link #apply()} (a no-op otherwise): lends each
   * body the isotropic part of its added mass and damping for the step, so that JBox2D's joint solver and integrator
   * see it (section 12, "On a jointed body"): the mass m + m_e with m_e the smaller eigenvalue of the translational
   * block of A + dt D, the rotational inertia I + I_e with I_e the rotational entry less its coupling to translation
   * (the Schur complement), and a force m_e |g| upwards so that the weight stays m g. {@link #integrateAddedMass}
   * gives the real mass back after the step and treats the rest of A + dt D, now small against the lent mass.
   */
  public void lendAddedMass(double dt) {
    if (!addedMassPending) {
      return;
    }
    for (int b = 0; b < bodyCount; b++) {
      Body body = bodies[b];
      lentMass[b] = 0;
      lentInertia[b] = 0;
      double m = body.m_mass;
      double inertia = body.m_I;
      if (body.getType() != BodyType.DYNAMIC || !body.isActive() || !(m > 0) || !(inertia > 0)) {
        continue;
      }
      int t = 6 * b;
      int d = 9 * b;
      double sxx = addedMass[t] + dt * damping[d];
      double syy = addedMass[t + 2] + dt * damping[d + 4];
      double sxy = addedMass[t + 1] + dt * 0.5 * (damping[d + 1] + damping[d + 3]);
      double sxw = addedMass[t + 3] + dt * 0.5 * (damping[d + 2] + damping[d + 6]);
      double syw = addedMass[t + 4] + dt * 0.5 * (damping[d + 5] + damping[d + 7]);
      double sww = addedMass[t + 5] + dt * damping[d + 8];
      double half = 0.5 * (sxx - syy);
      double me = Math.max(0, 0.5 * (sxx + syy) - Math.sqrt(half * half + sxy * sxy));
      double det = sxx * syy - sxy * sxy;
      double coupling = det > 0 ? (syy * sxw * sxw - 2 * sxy * sxw * syw + sxx * syw * syw) / det : 0;
      double ie = Math.max(0, sww - coupling);
      if (me == 0 && ie == 0) {
        continue;
      }
      lentMass[b] = me;
      lentInertia[b] = ie;
      body.m_mass = (float) (m + me);
      body.m_invMass = 1 / body.m_mass;
      body.m_I = (float) (inertia + ie);
      body.m_invI = 1 / body.m_I;
      lentMass[b] = body.m_mass - (float) m; // what the step really used
      lentInertia[b] = body.m_I - (float) inertia;
      savedMass[b] = (float) m;
      savedInertia[b] = (float) inertia;
      Vec2 g = body.getWorld().getGravity();
      force.set((float) (-lentMass[b] * g.x), (float) (-lentMass[b] * g.y));
      body.applyForceToCenter(force);
    }
    massLent = true;
  }

  /** Gives back the mass {@link #lendAddedMass} lent. */
  private void returnAddedMass() {
    if (!massLent) {
      return;
    }
    massLent = false;
    for (int b = 0; b < bodyCount; b++) {
      if (lentMass[b] != 0 || lentInertia[b] != 0) {
        Body body = bodies[b];
        body.m_mass = savedMass[b];
        body.m_invMass = 1 / savedMass[b];
        body.m_I = savedInertia[b];
        body.m_invI = 1 / savedInertia[b];
      }
    }
  }

  /**
   * The hydrodynamic model's added mass and damping, after the world step that followed {@link #apply()} (a no-op
   * otherwise). The step moved each body as if it had only its own mass M = diag(m, m, I); with the fluid's added
   * mass A (about the centre of mass, from apply()) and the drag's damping D the same impulse changes the velocity by
   * {@code dv = (M + A + dt D)^-1 M dv_step}. Being implicit in the added mass this is stable however light the body
   * is against the water it carries (the explicit form, F = -A a with last step's a, diverges once A exceeds M). On
   * a jointed body the joints' impulses are solved again with those masses ({@link JointProjection}), so the chain
   * takes the implicit step as a whole. Each body is then moved by dt times the change of its velocity.
   */
  public void integrateAddedMass(double dt) {
    if (!addedMassPending) {
      return;
    }
    addedMassPending = false;
    returnAddedMass();
    boolean any = false;
    for (int b = 0; b < bodyCount; b++) {
      any |= implicitVelocity(b, dt);
    }
    if (!any) {
      return;
    }
    joints.project(bodies, bodyCount, inverseK, solved, raw, startCos, startSin, dt);
    for (int b = 0; b < bodyCount; b++) {
      Body body = bodies[b];
      int v = 3 * b;
      if (solved[v] == raw[v] && solved[v + 1] == raw[v + 1] && solved[v + 2] == raw[v + 2]) {
        continue;
      }
      // Move the centre and angle in the sweep and the transform with them (setTransform would also re-query the
      // broad phase, which allocates; the next world step synchronizes the fixtures' boxes).
      Sweep sweep = body.m_sweep;
      sweep.c.set((float) (sweep.c.x + dt * (solved[v] - raw[v])),
          (float) (sweep.c.y + dt * (solved[v + 1] - raw[v + 1])));
      sweep.a = (float) (sweep.a + dt * (solved[v + 2] - raw[v + 2]));
      sweep.c0.set(sweep.c);
      sweep.a0 = sweep.a;
      body.synchronizeTransform();
      velocity.set((float) solved[v], (float) solved[v + 1]);
      body.setLinearVelocity(velocity);
      body.setAngularVelocity((float) solved[v + 2]);
    }
  }

  /**
   * Body b's velocity after the step (raw), its implicit velocity alone (solved) and the inverse of its K =
   * M + A + dt D (inverseK; a body the fluid leaves alone keeps its velocity and the inverse of M, an immovable one
   * zeros). True if the velocity changed.
   */
  private boolean implicitVelocity(int b, double dt) {
    Body body = bodies[b];
    int v = 3 * b;
    int n = 9 * b;
    Vec2 linear = body.getLinearVelocity();
    raw[v] = linear.x;
    raw[v + 1] = linear.y;
    raw[v + 2] = body.getAngularVelocity();
    solved[v] = raw[v];
    solved[v + 1] = raw[v + 1];
    solved[v + 2] = raw[v + 2];
    Arrays.fill(inverseK, n, n + 9, 0);
    double m = body.getMass();
    double inertia = body.m_I; // about the centre of mass
    if (body.getType() != BodyType.DYNAMIC || !body.isActive() || !(m > 0) || !(inertia > 0)) {
      return false;
    }
    inverseK[n] = 1 / m;
    inverseK[n + 4] = 1 / m;
    inverseK[n + 8] = 1 / inertia;
    int t = 6 * b;
    int d = 9 * b;
    if (addedMass[t] + addedMass[t + 2] + addedMass[t + 5] + damping[d] + damping[d + 4] + damping[d + 8] == 0) {
      return false;
    }
    // The step's impulse, with the mass it moved the body with (its own plus what was lent).
    double stepMass = m + lentMass[b];
    double rx = stepMass * (raw[v] - before[v]);
    double ry = stepMass * (raw[v + 1] - before[v + 1]);
    double rw = (inertia + lentInertia[b]) * (raw[v + 2] - before[v + 2]);
    // K = M + A + dt D (D need not be symmetric: lift), inverted by its cofactors.
    double k00 = m + addedMass[t] + dt * damping[d];
    double k01 = addedMass[t + 1] + dt * damping[d + 1];
    double k02 = addedMass[t + 3] + dt * damping[d + 2];
    double k10 = addedMass[t + 1] + dt * damping[d + 3];
    double k11 = m + addedMass[t + 2] + dt * damping[d + 4];
    double k12 = addedMass[t + 4] + dt * damping[d + 5];
    double k20 = addedMass[t + 3] + dt * damping[d + 6];
    double k21 = addedMass[t + 4] + dt * damping[d + 7];
    double k22 = inertia + addedMass[t + 5] + dt * damping[d + 8];
    double c00 = k11 * k22 - k12 * k21;
    double c01 = k12 * k20 - k10 * k22;
    double c02 = k10 * k21 - k11 * k20;
    double det = k00 * c00 + k01 * c01 + k02 * c02;
    if (!(Math.abs(det) > 0)) {
      return false;
    }
    double inv = 1 / det;
    inverseK[n] = c00 * inv;
    inverseK[n + 1] = (k02 * k21 - k01 * k22) * inv;
    inverseK[n + 2] = (k01 * k12 - k02 * k11) * inv;
    inverseK[n + 3] = c01 * inv;
    inverseK[n + 4] = (k00 * k22 - k02 * k20) * inv;
    inverseK[n + 5] = (k02 * k10 - k00 * k12) * inv;
    inverseK[n + 6] = c02 * inv;
    inverseK[n + 7] = (k01 * k20 - k00 * k21) * inv;
    inverseK[n + 8] = (k00 * k11 - k01 * k10) * inv;
    solved[v] = before[v] + inverseK[n] * rx + inverseK[n + 1] * ry + inverseK[n + 2] * rw;
    solved[v + 1] = before[v + 1] + inverseK[n + 3] * rx + inverseK[n + 4] * ry + inverseK[n + 5] * rw;
    solved[v + 2] = before[v + 2] + inverseK[n + 6] * rx + inverseK[n + 7] * ry + inverseK[n + 8] * rw;
    return true;
  }

  /**
   * The added-mass tensor of registered body {@code i} about its centre of mass from the last {@link #apply()}, in
   * the hydrodynamic model (zeros in the paper's): xx, xy, yy, xw, yw, ww, kg and kg m and kg m^2.
   */
  public double addedMass(int i, int component) {
    Objects.checkIndex(i, bodyCount);
    return addedMass[6 * i + Objects.checkIndex(component, 6)];
  }

  private void applyToFixture(Body body, int index, Fixture fixture, FluidParams fluid, double gravity,
                              double sinStall, double cosStall, int slot) {
    Shape shape = fixture.getShape();
    Transform xf = body.getTransform();
    double c = xf.q.c;
    double s = xf.q.s;
    double surface = fluid.surfaceHeight();
    int m;
    double area;
    double cx;
    double cy;
    if (shape.getType() == ShapeType.POLYGON) {
      PolygonShape polygon = (PolygonShape) shape;
      int n = polygon.getVertexCount();
      for (int i = 0; i < n; i++) {
        Vec2 v = polygon.m_vertices[i];
        vertexX[i] = xf.p.x + (c * v.x - s * v.y);
        vertexY[i] = xf.p.y + (s * v.x + c * v.y);
      }
      m = Submerged.clipPolygon(vertexX, vertexY, n, surface, chainX, chainY);
      if (m == 0) {
        return;
      }
      // JBox2D's sine table leaves the rotation slightly off orthonormal (|c^2 + s^2 - 1| <= 1.1e-4): the world
      // outline is the body's scaled by that. The original clips in the body frame, which gives the true area.
      area = Submerged.areaAndCentroid(chainX, chainY, m, centroid) / (c * c + s * s);
      cx = centroid[0];
      cy = centroid[1];
    } else if (shape.getType() == ShapeType.CIRCLE) {
      CircleShape circle = (CircleShape) shape;
      double r = circle.m_radius;
      double ox = xf.p.x + (c * circle.m_p.x - s * circle.m_p.y);
      double oy = xf.p.y + (s * circle.m_p.x + c * circle.m_p.y);
      m = Submerged.clipCircle(ox, oy, r, surface, Submerged.CIRCLE_CHORDS, chainX, chainY);
      if (m == 0) {
        return;
      }
      area = Submerged.circleWetArea(r, surface - oy);
      cx = ox;
      cy = oy + Submerged.circleWetCentroidY(r, surface - oy);
    } else {
      return; // edges and chains enclose no fluid
    }

    // No-ops unless a fixture was added to a body after it was registered.
    if (recording) {
      pieces.ensureRoom(1, m);
      drag.ensureRoom(2 * (m - 1));
      lift.ensureRoom(2 * (m - 1));
      friction.ensureRoom(2 * (m - 1));
    }
    // Velocity of each chain point relative to the fluid, v_body + w x (p - c) - flow, once per point although
    // the two edges meeting there both sample it (applying forces leaves the body's velocities as they are).
    Vec2 linear = body.getLinearVelocity();
    Vec2 center = body.getWorldCenter();
    double w = body.getAngularVelocity();
    double flow = fluid.flowVelocity();
    double flowUp = fluid.flowVelocityUp();
    for (int i = 0; i < m; i++) {
      velocityX[i] = linear.x - w * (chainY[i] - center.y) - flow;
      velocityY[i] = linear.y + w * (chainX[i] - center.x) - flowUp; // - 0 leaves a still fluid's bits
    }
    if (fluid.model() == FluidModel.HYDRODYNAMIC) {
      if (hydro.ellipse(shape, slot)) {
        double wet = Math.min(1, area / hydro.fullArea());
        boolean limb = limbs.inLimb(index);
        // A piece of a limb: the boundary layer grows along the whole limb, whose chord the lift sees.
        double reference = limb ? limbs.limbLength(index) : 2 * hydro.semiMajor();
        for (int i = 0; i + 1 < m; i++) {
          hydroEdge(body, index, i, fluid, reference);
        }
        if (limb) {
          hydro.limbChord(limbs.chordX(index), limbs.chordY(index), limbs.chord(index),
              limbs.plate(index));
        } else {
          hydro.ownChord();
        }
        hydro.fixtureForces(body, fluid, wet, cx, cy, addedMass, 6 * index, recording, lift, sinStall, cosStall,
            damping, 9 * index);
      }
    } else {
      for (int i = 0; i + 1 < m; i++) {
        edgeForces(body, index, i, fluid);
      }
    }

    // Eq. 1; below float epsilon of wet area the original gives no buoyancy.
    float buoyancy = 0;
    if (area >= Submerged.WET_EPSILON) {
      buoyancy = (float) (fluid.density() * fluid.buoyancyScale() * area * gravity);
      point.set((float) cx, (float) cy);
      force.set(0, buoyancy);
      body.applyForce(force, point);
    }
    if (recording) {
      int outline = Submerged.isClosed(chainX, chainY, m) ? m - 1 : m;
      pieces.add(body, fixture, chainX, chainY, outline, area, cx, cy, buoyancy);
    }
  }

  /**
   * Drag and lift on submerged edge a -> b, chain points i and i + 1 (counter-clockwise, so (e_y, -e_x) points out
   * of the body).
   */
  private void edgeForces(Body body, int index, int i, FluidParams fluid) {
    double ax = chainX[i];
    double ay = chainY[i];
    double bx = chainX[i + 1];
    double by = chainY[i + 1];
    double ex = bx - ax;
    double ey = by - ay;
    double length = Math.sqrt(ex * ex + ey * ey);
    if (length == 0) {
      return;
    }
    double nx = ey / length;
    double ny = -ex / length;
    edgeSample(body, index, ax, ay, velocityX[i], velocityY[i], ex, ey, length, nx, ny, fluid);
    edgeSample(body, index, bx, by, velocityX[i + 1], velocityY[i + 1], ex, ey, length, nx, ny, fluid);
  }

  /** The hydrodynamic model's pressure drag and skin friction on submerged edge i -> i + 1. */
  private void hydroEdge(Body body, int index, int i, FluidParams fluid, double referenceLength) {
    double ax = chainX[i];
    double ay = chainY[i];
    double bx = chainX[i + 1];
    double by = chainY[i + 1];
    double ex = bx - ax;
    double ey = by - ay;
    double length = Math.sqrt(ex * ex + ey * ey);
    if (length == 0) {
      return;
    }
    double exposed = limbs.exposed(index, ax, ay, bx, by); // 1 but for a face covered by a linked neighbour
    if (exposed == 0) {
      return;
    }
    double wetLength = exposed == 1 ? length : exposed * length;
    double nx = ey / length;
    double ny = -ex / length;
    hydro.edgeSample(body, ax, ay, velocityX[i], velocityY[i], ex, ey, length, wetLength, nx, ny, fluid,
        referenceLength, recording, drag, friction, damping, 9 * index);
    hydro.edgeSample(body, bx, by, velocityX[i + 1], velocityY[i + 1], ex, ey, length, wetLength, nx, ny, fluid,
        referenceLength, recording, drag, friction, damping, 9 * index);
  }

  /**
   * One end (weight 1/2) of a submerged edge e with unit outward normal n, at world point p moving at v relative
   * to the fluid.
   */
  private void edgeSample(Body body, int index, double px, double py, double vx, double vy, double ex, double ey,
                          double length, double nx, double ny, FluidParams fluid) {
    double normalSpeed = vx * nx + vy * ny;
    if (!(normalSpeed > 0)) {
      return; // trailing face: no drag, no lift
    }
    double speed = Math.sqrt(vx * vx + vy * vy);
    double p = fluid.dragExponent();
    // Eq. 2: L_perp = |e . p^| is the edge's extent across the flow, p^ = (-v_y, v_x) / |v|.
    double extent = Math.abs(-ex * vy + ey * vx) / speed;
    double dragMagnitude = fluid.dragCoefficient() * extent * 0.5 * power(normalSpeed, p);
    float fx = (float) (-dragMagnitude * nx);
    float fy = (float) (-dragMagnitude * ny);
    float sx = (float) px;
    float sy = (float) py;
    point.set(sx, sy);
    force.set(fx, fy);
    body.applyForce(force, point);
    if (recording) {
      drag.add(sx, sy, fx, fy);
    }
    if (implicitDrag) {
      // dF/dv = -p |F| / (v.n) n n^T, L_perp held (it depends on v's direction only, so this is exact along v).
      Hydrodynamics.addDamping(body, px, py, p * dragMagnitude / normalSpeed, nx, ny, damping, 9 * index);
      Vec2 center = body.getWorldCenter();
      dragX += fx;
      dragY += fy;
      dragTorque += (px - center.x) * fy - (py - center.y) * fx;
    }

    if (fluid.liftCoefficient() > 0) {
      double ux = vx / speed;
      double uy = vy / speed;
      double alongEdge = (ex * ux + ey * uy) / length;
      double liftMagnitude = fluid.liftCoefficient() * 0.5 * (normalSpeed / speed) * alongEdge * length
          * power(speed, p);
      float lx = (float) (-uy * liftMagnitude);
      float ly = (float) (ux * liftMagnitude);
      force.set(lx, ly);
      body.applyForce(force, point);
      if (recording) {
        lift.add(sx, sy, lx, ly);
      }
    }
  }

  /** x^p for x > 0; p = 1 and p = 2 exactly, others through StrictMath for reproducibility. */
  private static double power(double x, double p) {
    if (p == 1) {
      return x;
    }
    if (p == 2) {
      return x * x;
    }
    return StrictMath.pow(x, p);
  }

  // ---- Read-only record of the last apply() ----

  /** Wet pieces of the last step, one per wet fixture of a dynamic registered body. */
  public int pieceCount() {
    return pieces.count();
  }

  public Body pieceBody(int i) {
    return pieces.body(i);
  }

  public Fixture pieceFixture(int i) {
    return pieces.fixture(i);
  }

  /** Vertices of piece i's submerged polygon (world, counter-clockwise; a circle's is its 16-chord outline). */
  public int pieceVertexCount(int i) {
    return pieces.vertexCount(i);
  }

  public float pieceVertexX(int i, int k) {
    return pieces.vertexX(i, k);
  }

  public float pieceVertexY(int i, int k) {
    return pieces.vertexY(i, k);
  }

  /** Submerged area, m^2 (exact for circles). */
  public float pieceArea(int i) {
    return pieces.area(i);
  }

  public float pieceCentroidX(int i) {
    return pieces.centroidX(i);
  }

  public float pieceCentroidY(int i) {
    return pieces.centroidY(i);
  }

  /** The upward buoyant force applied at piece i's centroid, N (0 below float epsilon of wet area). */
  public float buoyancyForceY(int i) {
    return pieces.buoyancyY(i);
  }

  /** Drag forces applied in the last step, one per leading sample point. */
  public int dragSampleCount() {
    return drag.count();
  }

  public float dragPointX(int i) {
    return drag.pointX(i);
  }

  public float dragPointY(int i) {
    return drag.pointY(i);
  }

  public float dragForceX(int i) {
    return drag.forceX(i);
  }

  public float dragForceY(int i) {
    return drag.forceY(i);
  }

  /** Skin-friction forces applied in the last step (hydrodynamic model only), one per wet sample point. */
  public int frictionSampleCount() {
    return friction.count();
  }

  public float frictionPointX(int i) {
    return friction.pointX(i);
  }

  public float frictionPointY(int i) {
    return friction.pointY(i);
  }

  public float frictionForceX(int i) {
    return friction.forceX(i);
  }

  public float frictionForceY(int i) {
    return friction.forceY(i);
  }

  /**
   * Lift forces applied in the last step (none while the lift coefficient is 0); in the hydrodynamic model the
   * circulatory lift at each plate-like fixture's quarter chord and the Magnus lift at its centroid.
   */
  public int liftSampleCount() {
    return lift.count();
  }

  public float liftPointX(int i) {
    return lift.pointX(i);
  }

  public float liftPointY(int i) {
    return lift.pointY(i);
  }

  public float liftForceX(int i) {
    return lift.forceX(i);
  }

  public float liftForceY(int i) {
    return lift.forceY(i);
  }
}
