package org.swim2d.control;

import java.util.List;
import java.util.Set;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.jbox2d.dynamics.joints.RevoluteJointDef;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.base.SetPoint;
import org.swim2d.control.spec.BodyPlan;
import org.swim2d.control.spec.BodySpec;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.JointSpec;
import org.swim2d.control.spec.Point;
import org.swim2d.physics.SwimWorld;

/**
 * A character built into a world: its bodies, joints and one {@link Drive} per controller or gait joint, made from a
 * {@link CharacterSpec} and a parameter vector (whose morphology slots, if any, give the body: {@link BodyPlan}).
 * {@link #actuate} is step 2 of the original's order of operations (docs/original.md section 1) and allocates
 * nothing.
 */
public final class Swimmer {
  private final CharacterSpec spec;
  private final BodyPlan plan;
  private final Body[] bodies;
  private final RevoluteJoint[] joints;
  private final Drive[] drives;
  private final boolean[] servo;
  private final RootState rootState = new RootState();
  private final BlowUpDetector blowUps;
  private final Body root;
  private final float startX;
  private float startY;
  private final float startAngle;
  private final PhaseSource.JointAngles jointAngles;
  private boolean readsRootState;
  private boolean steerable;
  private final double surface;
  private final double gravity;
  private final boolean pdSign;

  private double stepEnergy;
  private double legacyStepEnergy;
  private double stepWork;
  private double stepPositiveWork;
  // The control step's totals over its physics sub-steps (see sense): what actuate applied, the sums so far.
  private double applied;
  private double appliedLegacy;
  private double energySum;
  private double legacySum;
  private int sensed;
  private double subStepWork;
  private double setPitch = SetPoint.SURFACE.pitch();
  private double setDepth = SetPoint.SURFACE.depth();

  private Swimmer(CharacterSpec spec, BodyPlan plan, Body[] bodies, RevoluteJoint[] joints, Drive[] drives,
      Body root, double surface, double gravity, boolean pdSign, org.swim2d.physics.FluidController fluid) {
    this.spec = spec;
    this.plan = plan;
    this.bodies = bodies;
    this.joints = joints;
    this.drives = drives;
    this.root = root;
    this.startX = root.getPosition().x;
    this.startY = root.getPosition().y;
    this.startAngle = root.getAngle();
    this.jointAngles = j -> this.joints[j].getJointAngle();
    this.surface = surface;
    this.gravity = gravity;
    this.pdSign = pdSign;
    this.servo = new boolean[drives.length];
    for (int i = 0; i < drives.length; i++) {
      servo[i] = drives[i] instanceof GaitDrive g && g.isServo();
    }
    this.blowUps = new BlowUpDetector(bodies, joints, Episode.RUNAWAY_DISTANCE, fluid);
    readDrives();
  }

  /** Which drives read the root and whether a balance layer steers (again after {@link #drive}). */
  private void readDrives() {
    boolean any = false;
    boolean steers = false;
    for (Drive d : drives) {
      any |= d.readsRoot();
      steers |= d instanceof GaitDrive g && g.readsRoot();
    }
    this.readsRootState = any;
    this.steerable = steers;
  }

  /**
   * Builds {@code spec} into {@code world} driven by {@code params}, placed so that the root body's origin sits
   * at {@code (x, surface)} (docs/original.md section 1: the root centre exactly on the water line).
   */
  public static Swimmer build(SwimWorld world, CharacterSpec character, double[] params, Set<Legacy> legacy,
      double x) {
    CharacterSpec spec = character.forLegacy(legacy);
    return build(world, spec, spec.bodyPlan(params), params, legacy, x);
  }

  /**
   * Builds {@code character} with the body {@code plan} (its {@link CharacterSpec#bodyPlan} for {@code params},
   * resolved by the caller before anything is added to the world) driven by {@code params}.
   */
  public static Swimmer build(SwimWorld world, CharacterSpec character, BodyPlan plan, double[] params,
      Set<Legacy> legacy, double x) {
    CharacterSpec spec = character.forLegacy(legacy);
    if (params.length != spec.layout().size()) {
      throw new IllegalArgumentException(
          spec.id() + ": expected " + spec.layout().size() + " parameters, got " + params.length);
    }
    Point rootPos = plan.bodies().get(spec.bodyIndex(spec.root())).position();
    double surface = world.fluid().params().surfaceHeight();
    double dx = x - rootPos.x();
    double dy = surface - rootPos.y();

    List<BodySpec> bs = plan.bodies();
    Body[] bodies = new Body[bs.size()];
    for (int i = 0; i < bodies.length; i++) {
      BodySpec b = bs.get(i);
      BodyDef def = JBox2DDefs.body(b, dx, dy);
      bodies[i] = world.createBody(def, JBox2DDefs.shape(b.shape()), (float) b.density(), true);
      bodies[i].setUserData(b);
    }

    List<JointSpec> js = plan.joints();
    RevoluteJoint[] joints = new RevoluteJoint[js.size()];
    for (int i = 0; i < joints.length; i++) {
      JointSpec j = js.get(i);
      RevoluteJointDef def =
          JBox2DDefs.revolute(j, bodies[spec.bodyIndex(j.parent())], bodies[spec.bodyIndex(j.child())], dx, dy);
      for (int c = 0; c < j.copies(); c++) {
        // The original attached its trajectory to the last copy of a duplicated joint.
        joints[i] = (RevoluteJoint) world.world().createJoint(def);
      }
    }

    GaitDrive[] gait = spec.gait() == null ? new GaitDrive[0]
        : GaitBuilder.build(spec.gait(), params, spec.gaitOffset(), js, bodies, joints,
            world.world().getGravity().length(), legacy.contains(Legacy.PD_SIGN));
    JointDrive[] controlled = ControllerBuilder.build(spec, params, joints, legacy);
    Drive[] drives = new Drive[controlled.length + gait.length];
    System.arraycopy(controlled, 0, drives, 0, controlled.length);
    System.arraycopy(gait, 0, drives, controlled.length, gait.length);
    return new Swimmer(spec, plan, bodies, joints, drives, bodies[spec.bodyIndex(spec.root())], surface,
        world.world().getGravity().length(), legacy.contains(Legacy.PD_SIGN), world.fluid());
  }

  /**
   * Begins a control step: computes and applies every joint torque for character time {@code t} (s) and starts the
   * step's totals of energy and work (see {@link #sense}). The energy of what it applied:
   * the sum of |tau_j| (correction 8) and the original's |sum of signed PD torques| + sum of |motor torques|.
   * Drives with feedback or a deep gait see the root's orientation error wrap(theta - theta_0), angular velocity
   * and depth (surface height - root centre y) at the start of the step.
   */
  public void actuate(double t) {
    energySum = 0;
    legacySum = 0;
    stepWork = 0;
    stepPositiveWork = 0;
    sensed = 0;
    redrive(t);
  }

  /**
   * Within a control step {@link #actuate} began, before another of its physics steps (a world of {@link
   * org.swim2d.physics.DriveUpdate#SUBSTEP} drive): computes and applies every joint torque again for time {@code t}
   * (s) with the root's state now, keeping the step's totals and its set-point. The energy the next {@link #sense}
   * adds is that of these torques. Allocates nothing.
   */
  public void redrive(double t) {
    double sum = 0;
    double signedPd = 0;
    double motors = 0;
    double error = 0;
    double rate = 0;
    double depth = 0;
    if (readsRootState) {
      error = Angles.wrap((double) root.getAngle() - startAngle);
      rate = root.getAngularVelocity();
      depth = surface - root.getPosition().y;
    }
    rootState.angleError = error;
    rootState.rate = rate;
    rootState.depth = depth;
    rootState.setPitch = setPitch;
    rootState.setDepth = setDepth;
    for (Drive d : drives) {
      double tau = d.actuate(t, jointAngles, rootState);
      sum += Math.abs(tau);
      if (d.isMotor()) {
        motors += Math.abs(tau);
      } else {
        signedPd += tau;
      }
    }
    applied = sum;
    appliedLegacy = Math.abs(signedPd) + motors;
    stepEnergy = sum;
    legacyStepEnergy = appliedLegacy;
  }

  /**
   * Before another physics step of the control step {@link #actuate} began: every drive applies its torque again
   * (JBox2D clears forces after each step), a servo keeps its commanded speed. Allocates nothing.
   */
  public void reapply() {
    for (Drive d : drives) {
      d.reapply();
    }
  }

  /**
   * After a physics step of length {@code h} (s): reads the torques the servos applied during it, and adds to the
   * control step's totals. The step's energy is the mean over its physics steps of sum_j |tau_j| (for one physics
   * step, that step's), so that it converges as the physics step shrinks; the joints' mechanical work is the sum over
   * the physics steps of {@code sum_j |tau_j qdot_j| h} with the joint speeds after each (J), and its positive part
   * the sum of {@code sum_j max(0, tau_j qdot_j) h}: the work the joints put into the body (a joint braking its
   * motion, tau_j qdot_j < 0, absorbs work instead). Allocates nothing.
   */
  public void sense(double h) {
    double work = 0;
    double positive = 0;
    double servos = 0;
    for (int i = 0; i < drives.length; i++) {
      Drive d = drives[i];
      double tau = d.sense(1 / h);
      if (servo[i]) {
        servos += Math.abs(tau);
      }
      double power = tau * joints[d.jointIndex()].getJointSpeed();
      work += Math.abs(power);
      positive += Math.max(0, power);
    }
    sensed++;
    energySum += applied + servos;
    legacySum += appliedLegacy + servos;
    subStepWork = work * h;
    stepWork += subStepWork;
    stepPositiveWork += positive * h;
    stepEnergy = energySum / sensed;
    legacyStepEnergy = legacySum / sensed;
  }

  /**
   * Another stroke of this swimmer's gait: the gait drives {@code params} (a vector of the same character, the same
   * body) gives, built on this swimmer's joints, for {@link #drive}. The swimmer keeps driving with its current
   * drives (their torque limits are put back); nothing is added to the world.
   *
   * @throws IllegalArgumentException if the character has no gait, the vector is of the wrong length, or its
   *     morphology slots give another body
   */
  public GaitDrive[] gaitDrives(double[] params) {
    if (spec.gait() == null) {
      throw new IllegalArgumentException(spec.id() + ": has no gait to switch strokes of");
    }
    if (params.length != spec.layout().size()) {
      throw new IllegalArgumentException(
          spec.id() + ": expected " + spec.layout().size() + " parameters, got " + params.length);
    }
    if (!java.util.Arrays.equals(spec.bodyPlan(params).values(), plan.values())) {
      throw new IllegalArgumentException(spec.id() + ": a stroke's morphology slots give another body");
    }
    GaitDrive[] gait = GaitBuilder.build(spec.gait(), params, spec.gaitOffset(), plan.joints(), bodies, joints,
        gravity, pdSign);
    for (Drive d : drives) {
      if (d instanceof GaitDrive g) {
        g.limitTorque();
      }
    }
    return gait;
  }

  /**
   * Drives the gait joints with {@code gait} (from {@link #gaitDrives}) from time {@code t} (s) on: each starts a
   * stroke cycle at {@code t} and sets its servo's torque limit ({@link GaitDrive#engage}). Allocates nothing, so a
   * controller may switch strokes between any two steps.
   */
  public void drive(GaitDrive[] gait, double t) {
    int first = drives.length - gait.length;
    if (spec.gait() == null || gait.length != spec.gait().joints().size()) {
      throw new IllegalArgumentException(spec.id() + ": a stroke has one drive per gait joint");
    }
    for (int i = 0; i < gait.length; i++) {
      if (gait[i].jointIndex() != drives[first + i].jointIndex()) {
        throw new IllegalArgumentException(spec.id() + ": a stroke's drives are in the gait's joint order");
      }
    }
    for (int i = 0; i < gait.length; i++) {
      gait[i].engage(t);
      drives[first + i] = gait[i];
    }
    readDrives();
  }

  /**
   * Before the first step: moves every body {@code depth} m straight down, so that the root centre starts that far
   * below the surface (an experiment's {@code startDepth}); the start frame's height moves with it, its x and
   * angle do not.
   */
  public void lower(double depth) {
    if (!(depth >= 0 && Double.isFinite(depth))) {
      throw new IllegalArgumentException("a start depth must be finite and >= 0, was " + depth);
    }
    for (Body b : bodies) {
      org.jbox2d.common.Vec2 p = b.getPosition();
      b.setTransform(new org.jbox2d.common.Vec2(p.x, p.y - (float) depth), b.getAngle());
    }
    startY = root.getPosition().y;
  }

  /** The joints' mechanical work in the last control step, over its physics steps (J; see {@link #sense}). */
  public double stepWork() {
    return stepWork;
  }

  /**
   * The positive work of the joints in the last step, sum_j max(0, tau_j qdot_j) dt (J; see {@link #sense}): what
   * muscles would have to deliver, each joint on its own (none stores what another absorbs).
   */
  public double stepPositiveWork() {
    return stepPositiveWork;
  }

  /** Total mass of the bodies, kg (per metre of depth, as every 2D mass here). */
  public double mass() {
    double m = 0;
    for (Body b : bodies) {
      m += b.getMass();
    }
    return m;
  }

  /** The joints' mechanical work in the last physics step, sum_j |tau_j qdot_j| h (J). */
  public double subStepWork() {
    return subStepWork;
  }

  /** Steers the balance layer to {@code target} from the next step on (an experiment's, or a follower's). */
  public void steer(SetPoint target) {
    steer(target.pitch(), target.depth());
  }

  /**
   * Steers the balance layer to a pitch (rad from the start attitude) and a depth (m below the surface) from the
   * next step on, without allocating: a follower calls it every step.
   */
  public void steer(double pitch, double depth) {
    if (!(Double.isFinite(pitch) && Double.isFinite(depth))) {
      throw new IllegalArgumentException("set-point pitch and depth must be finite, were " + pitch + ", " + depth);
    }
    this.setPitch = pitch;
    this.setDepth = depth;
  }

  /** What the balance layer holds the swimmer to now. */
  public SetPoint setPoint() {
    return new SetPoint(setPitch, setDepth);
  }

  /**
   * True if some gait joint has a balance layer, so that {@link #steer} changes what the swimmer does (the paper's
   * controllers and their {@code feedback} hold the start attitude and the surface, whatever the set-point).
   */
  public boolean steerable() {
    return steerable;
  }

  /** The water line's height in the world, m (depths are measured down from it). */
  public double surface() {
    return surface;
  }

  public CharacterSpec spec() {
    return spec;
  }

  /** The body as built: the file's, or the one the vector's morphology slots gave. */
  public BodyPlan plan() {
    return plan;
  }

  public Body root() {
    return root;
  }

  public int bodyCount() {
    return bodies.length;
  }

  public Body body(int i) {
    return bodies[i];
  }

  public int jointCount() {
    return joints.length;
  }

  public RevoluteJoint joint(int i) {
    return joints[i];
  }

  public int driveCount() {
    return drives.length;
  }

  public Drive drive(int i) {
    return drives[i];
  }

  /** Sum over joints of |tau_j| applied in the last {@link #actuate} (N·m). */
  public double stepEnergy() {
    return stepEnergy;
  }

  /** The original's energy sample for the last step (legacy {@code energy-sum}). */
  public double legacyStepEnergy() {
    return legacyStepEnergy;
  }

  public double startX() {
    return startX;
  }

  public double startY() {
    return startY;
  }

  public double startAngle() {
    return startAngle;
  }

  /** What watches this swimmer's physics steps for a blow-up (the episode calls it around each world step). */
  public BlowUpDetector blowUps() {
    return blowUps;
  }
}
