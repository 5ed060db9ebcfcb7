package org.swim2d.control;

import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.swim2d.control.spec.DeepGait;

/**
 * One actuated joint: a torque motor, or a trajectory tracked by PD control, applying its torque tau to the
 * joint's child body and -tau to the parent (correction 2: no net torque on the character).
 *
 * <p>Sign convention: tau is the torque on the child, so it increases the joint angle. A torque motor's eq. 3-5
 * value acts on the parent, as in the original (its parameter files keep their meaning), so tau = -motor(t).
 *
 * <p>A tracking drive may add balance and depth feedback to its reference ({@link
 * org.swim2d.control.spec.FeedbackSpec}): {@code q_r = trajectory(Phi) + k_a e + k_w omega + k_d depth}, with the
 * root's orientation error e, angular velocity omega and depth handed in by the {@link Swimmer} each step. It may
 * also have a deep gait ({@link DeepGait}): a second reference of its own that takes over as the root sinks, with
 * weight b = smoothstep(depth): target q_s + b wrap(q_d - q_s), torque (1 - b) PD_s + b PD_d.
 */
final class JointDrive implements Drive {
  private final int jointIndex;
  private final RevoluteJoint joint;
  private final Body parent;
  private final Body child;
  private final TorqueMotor motor;
  private final PhaseSource motorPhase;
  private final Reference surface;
  private final Reference deep;
  private final double deepFrom;
  private final double deepTo;
  private final boolean reaction;
  private final boolean passive;

  private double lastPhase;
  private double lastTarget = Double.NaN;
  private double lastTorque;
  private double lastDeepWeight;

  /** A PD reference: trajectory(Phi) plus feedback, and the gains that track it (eqs. 6-8). */
  static final class Reference {
    private final PhaseSource phase;
    private final Trajectory trajectory;
    private final PdController pd;
    private final double angleGain;
    private final double rateGain;
    private final double depthGain;
    private final boolean feedback;
    private double lastPhase;

    /** {@code gains} = {k_a, k_w, k_d} (rad/rad, rad per rad/s, rad/m), or null for none. */
    Reference(PhaseSource phase, Trajectory trajectory, PdController pd, double[] gains) {
      if (gains != null) {
        if (gains.length != 3) {
          throw new IllegalArgumentException("expected 3 feedback gains, got " + gains.length);
        }
        for (double g : gains) {
          if (!Double.isFinite(g)) {
            throw new IllegalArgumentException(
                "feedback gains must be finite, were " + java.util.Arrays.toString(gains));
          }
        }
      }
      this.phase = phase;
      this.trajectory = trajectory;
      this.pd = pd;
      this.angleGain = gains == null ? 0 : gains[0];
      this.rateGain = gains == null ? 0 : gains[1];
      this.depthGain = gains == null ? 0 : gains[2];
      this.feedback = angleGain != 0 || rateGain != 0 || depthGain != 0;
    }

    double target(double t, PhaseSource.JointAngles angles, double rootError, double rootRate, double depth) {
      lastPhase = phase.phase(t, angles);
      double q = trajectory.target(lastPhase);
      if (feedback) {
        q += angleGain * rootError + rateGain * rootRate + depthGain * depth;
      }
      return q;
    }

    boolean hasFeedback() {
      return feedback;
    }
  }

  private JointDrive(int jointIndex, RevoluteJoint joint, TorqueMotor motor, PhaseSource motorPhase,
      Reference surface, Reference deep, double deepFrom, double deepTo, boolean reaction, boolean passive) {
    this.jointIndex = jointIndex;
    this.joint = joint;
    this.parent = joint.getBodyA();
    this.child = joint.getBodyB();
    this.motor = motor;
    this.motorPhase = motorPhase;
    this.surface = surface;
    this.deep = deep;
    this.deepFrom = deepFrom;
    this.deepTo = deepTo;
    this.reaction = reaction;
    this.passive = passive;
  }

  static JointDrive tracking(int jointIndex, RevoluteJoint joint, PhaseSource phase, Trajectory trajectory,
      PdController pd, boolean reaction, boolean passive) {
    return tracking(jointIndex, joint, new Reference(phase, trajectory, pd, null), reaction, passive);
  }

  /**
   * A tracking drive with feedback gains {@code {k_a, k_w, k_d}} (rad/rad, rad per rad/s, rad/m) on the root's
   * orientation error, angular velocity and depth.
   */
  static JointDrive tracking(int jointIndex, RevoluteJoint joint, PhaseSource phase, Trajectory trajectory,
      PdController pd, boolean reaction, boolean passive, double[] gains) {
    return tracking(jointIndex, joint, new Reference(phase, trajectory, pd, gains), reaction, passive);
  }

  static JointDrive tracking(int jointIndex, RevoluteJoint joint, Reference reference, boolean reaction,
      boolean passive) {
    return new JointDrive(jointIndex, joint, null, null, reference, null, 0, 0, reaction, passive);
  }

  /** A tracking drive whose {@code deep} reference takes over between root depths {@code from} and {@code to}. */
  static JointDrive tracking(int jointIndex, RevoluteJoint joint, Reference surface, Reference deep, double from,
      double to, boolean reaction, boolean passive) {
    if (!(from < to)) {
      throw new IllegalArgumentException("deep gait depths must have from < to, were " + from + ", " + to);
    }
    return new JointDrive(jointIndex, joint, null, null, surface, deep, from, to, reaction, passive);
  }

  static JointDrive motor(int jointIndex, RevoluteJoint joint, PhaseSource phase, TorqueMotor motor,
      boolean reaction, boolean passive) {
    return new JointDrive(jointIndex, joint, motor, phase, null, null, 0, 0, reaction, passive);
  }

  /** Computes and applies this step's torque with the root at rest and level; returns tau (see below). */
  double actuate(double t, PhaseSource.JointAngles angles) {
    return actuate(t, angles, 0, 0, 0);
  }

  /**
   * Computes and applies this step's torque; returns tau (torque on the child, N·m). {@code rootError} is
   * wrap(theta_root - theta_0) (rad), {@code rootRate} the root's angular velocity (rad/s), {@code depth} the
   * root's depth below the surface (m); only drives with feedback or a deep gait read them.
   */
  double actuate(double t, PhaseSource.JointAngles angles, double rootError, double rootRate, double depth) {
    double tau;
    if (motor != null) {
      lastPhase = motorPhase.phase(t, angles);
      tau = -motor.torque(lastPhase);
    } else {
      double q = joint.getJointAngle();
      double qdot = joint.getJointSpeed();
      double target = surface.target(t, angles, rootError, rootRate, depth);
      lastPhase = surface.lastPhase;
      double b = deep == null ? 0 : DeepGait.weight(depth, deepFrom, deepTo);
      lastDeepWeight = b;
      if (b == 0) {
        tau = surface.pd.torque(q, target, qdot);
      } else {
        double deepTarget = deep.target(t, angles, rootError, rootRate, depth);
        if (b == 1) {
          target = deepTarget;
          tau = deep.pd.torque(q, target, qdot);
        } else {
          target += b * Angles.wrap(deepTarget - target);
          tau = (1 - b) * surface.pd.torque(q, target, qdot) + b * deep.pd.torque(q, target, qdot);
        }
      }
      lastTarget = target;
    }
    if (passive) {
      tau = 0;
    }
    lastTorque = tau;
    if (tau != 0) {
      float f = (float) tau;
      child.applyTorque(reaction ? f : -f);
      parent.applyTorque(-f);
    }
    return tau;
  }

  @Override
  public double actuate(double t, PhaseSource.JointAngles angles, RootState root) {
    return actuate(t, angles, root.angleError, root.rate, root.depth);
  }

  @Override
  public void reapply() {
    if (lastTorque != 0) {
      float f = (float) lastTorque;
      child.applyTorque(reaction ? f : -f);
      parent.applyTorque(-f);
    }
  }

  @Override
  public double sense(double invDt) {
    return lastTorque;
  }

  @Override
  public boolean readsRoot() {
    return hasFeedback() || hasDeepGait();
  }

  @Override
  public int jointIndex() {
    return jointIndex;
  }

  @Override
  public boolean isMotor() {
    return motor != null;
  }

  /** True if a reference has feedback terms (some gain is non-zero). */
  public boolean hasFeedback() {
    return surface != null && (surface.hasFeedback() || (deep != null && deep.hasFeedback()));
  }

  /** True if the drive has a deep gait (it reads the root's depth every step). */
  @Override
  public boolean hasDeepGait() {
    return deep != null;
  }

  /** The surface (own) reference trajectory, null for a torque motor. */
  public Trajectory trajectory() {
    return surface == null ? null : surface.trajectory;
  }

  public TorqueMotor motor() {
    return motor;
  }

  /** Phase input of the last step (s, or the joint-angle phase in (0, 1]) of the surface reference or motor. */
  @Override
  public double lastPhase() {
    return lastPhase;
  }

  /** Target angle of the last step in rad (blended if a deep gait is active), NaN for a torque motor. */
  @Override
  public double lastTarget() {
    return lastTarget;
  }

  /** Weight of the deep gait in the last step, 0 (surface) to 1 (deep); 0 without one. */
  @Override
  public double lastDeepWeight() {
    return lastDeepWeight;
  }

  /** Torque on the child in the last step, N·m. */
  @Override
  public double lastTorque() {
    return lastTorque;
  }
}
