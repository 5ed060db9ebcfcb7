package org.swim2d.control;

import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.RevoluteJoint;

/**
 * One actuated joint: a torque motor, or a trajectory tracked by PD control, applying its torque tau to the
 * joint's child body and -tau to the parent (correction 2: no net torque on the character).
 *
 * <p>Sign convention: tau is the torque on the child, so it increases the joint angle. A torque motor's eq. 3-5
 * value acts on the parent, as in the original (its parameter files keep their meaning), so tau = -motor(t).
 *
 * <p>A tracking drive may add balance and depth feedback to its reference ({@link
 * org.swim2d.control.spec.FeedbackSpec}): {@code q_r = trajectory(Phi) + k_a e + k_w omega + k_d depth}, with the
 * root's orientation error e, angular velocity omega and depth handed in by the {@link Swimmer} each step.
 */
public final class JointDrive {
  private final int jointIndex;
  private final RevoluteJoint joint;
  private final Body parent;
  private final Body child;
  private final PhaseSource phase;
  private final Trajectory trajectory;
  private final PdController pd;
  private final TorqueMotor motor;
  private final boolean reaction;
  private final boolean passive;
  private final boolean feedback;
  private final double angleGain;
  private final double rateGain;
  private final double depthGain;

  private double lastPhase;
  private double lastTarget = Double.NaN;
  private double lastTorque;

  private JointDrive(int jointIndex, RevoluteJoint joint, PhaseSource phase, Trajectory trajectory,
      PdController pd, TorqueMotor motor, boolean reaction, boolean passive, double[] gains) {
    this.jointIndex = jointIndex;
    this.joint = joint;
    this.parent = joint.getBodyA();
    this.child = joint.getBodyB();
    this.phase = phase;
    this.trajectory = trajectory;
    this.pd = pd;
    this.motor = motor;
    this.reaction = reaction;
    this.passive = passive;
    this.angleGain = gains == null ? 0 : gains[0];
    this.rateGain = gains == null ? 0 : gains[1];
    this.depthGain = gains == null ? 0 : gains[2];
    this.feedback = angleGain != 0 || rateGain != 0 || depthGain != 0;
  }

  static JointDrive tracking(int jointIndex, RevoluteJoint joint, PhaseSource phase, Trajectory trajectory,
      PdController pd, boolean reaction, boolean passive) {
    return new JointDrive(jointIndex, joint, phase, trajectory, pd, null, reaction, passive, null);
  }

  /**
   * A tracking drive with feedback gains {@code {k_a, k_w, k_d}} (rad/rad, rad per rad/s, rad/m) on the root's
   * orientation error, angular velocity and depth.
   */
  static JointDrive tracking(int jointIndex, RevoluteJoint joint, PhaseSource phase, Trajectory trajectory,
      PdController pd, boolean reaction, boolean passive, double[] gains) {
    if (gains.length != 3) {
      throw new IllegalArgumentException("expected 3 feedback gains, got " + gains.length);
    }
    for (double g : gains) {
      if (!Double.isFinite(g)) {
        throw new IllegalArgumentException("feedback gains must be finite, were " + java.util.Arrays.toString(gains));
      }
    }
    return new JointDrive(jointIndex, joint, phase, trajectory, pd, null, reaction, passive, gains.clone());
  }

  static JointDrive motor(int jointIndex, RevoluteJoint joint, PhaseSource phase, TorqueMotor motor,
      boolean reaction, boolean passive) {
    return new JointDrive(jointIndex, joint, phase, null, null, motor, reaction, passive, null);
  }

  /** Computes and applies this step's torque with the root at rest and level; returns tau (see below). */
  double actuate(double t, PhaseSource.JointAngles angles) {
    return actuate(t, angles, 0, 0, 0);
  }

  /**
   * Computes and applies this step's torque; returns tau (torque on the child, N·m). {@code rootError} is
   * wrap(theta_root - theta_0) (rad), {@code rootRate} the root's angular velocity (rad/s), {@code depth} the
   * root's depth below the surface (m); only drives with feedback read them.
   */
  double actuate(double t, PhaseSource.JointAngles angles, double rootError, double rootRate, double depth) {
    lastPhase = phase.phase(t, angles);
    double tau;
    if (motor != null) {
      tau = -motor.torque(lastPhase);
    } else {
      lastTarget = trajectory.target(lastPhase);
      if (feedback) {
        lastTarget += angleGain * rootError + rateGain * rootRate + depthGain * depth;
      }
      tau = pd.torque(joint.getJointAngle(), lastTarget, joint.getJointSpeed());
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

  public int jointIndex() {
    return jointIndex;
  }

  public boolean isMotor() {
    return motor != null;
  }

  /** True if the reference has feedback terms (some gain is non-zero). */
  public boolean hasFeedback() {
    return feedback;
  }

  public Trajectory trajectory() {
    return trajectory;
  }

  public TorqueMotor motor() {
    return motor;
  }

  /** Phase input of the last step (s, or the joint-angle phase in (0, 1]). */
  public double lastPhase() {
    return lastPhase;
  }

  /** Target angle of the last step in rad, NaN for a torque motor. */
  public double lastTarget() {
    return lastTarget;
  }

  /** Torque on the child in the last step, N·m. */
  public double lastTorque() {
    return lastTorque;
  }
}
