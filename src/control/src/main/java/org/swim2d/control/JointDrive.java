package org.swim2d.control;

import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.RevoluteJoint;

/**
 * One actuated joint: a torque motor, or a trajectory tracked by PD control, applying its torque tau to the
 * joint's child body and -tau to the parent (correction 2: no net torque on the character).
 *
 * <p>Sign convention: tau is the torque on the child, so it increases the joint angle. A torque motor's eq. 3-5
 * value acts on the parent, as in the original (its parameter files keep their meaning), so tau = -motor(t).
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

  private double lastPhase;
  private double lastTarget = Double.NaN;
  private double lastTorque;

  private JointDrive(int jointIndex, RevoluteJoint joint, PhaseSource phase, Trajectory trajectory,
      PdController pd, TorqueMotor motor, boolean reaction, boolean passive) {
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
  }

  static JointDrive tracking(int jointIndex, RevoluteJoint joint, PhaseSource phase, Trajectory trajectory,
      PdController pd, boolean reaction, boolean passive) {
    return new JointDrive(jointIndex, joint, phase, trajectory, pd, null, reaction, passive);
  }

  static JointDrive motor(int jointIndex, RevoluteJoint joint, PhaseSource phase, TorqueMotor motor,
      boolean reaction, boolean passive) {
    return new JointDrive(jointIndex, joint, phase, null, null, motor, reaction, passive);
  }

  /** Computes and applies this step's torque; returns tau (torque on the child, N·m). */
  double actuate(double t, PhaseSource.JointAngles angles) {
    lastPhase = phase.phase(t, angles);
    double tau;
    if (motor != null) {
      tau = -motor.torque(lastPhase);
    } else {
      lastTarget = trajectory.target(lastPhase);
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
