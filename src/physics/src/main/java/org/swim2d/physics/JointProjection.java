package org.swim2d.physics;

import java.util.Arrays;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.JointEdge;
import org.jbox2d.dynamics.joints.RevoluteJoint;

/**
 * The hydrodynamic model's implicit step over a jointed body (docs/physics.md section 12, "On a jointed body").
 * Given each body's implicit velocity alone, {@code v_i = v0_i + K_i^-1 M'_i dv_i} with K = M + A + dt D, it solves
 * the revolute joints again with those masses: impulses lambda with {@code v = v_i + K_i^-1 J_i^T lambda} such that
 * {@code J v = J v_raw}, i.e. the anchors keep the relative velocity the world step's joint solver gave them (at the
 * step's start, where that solver saw them, so the positions stay joined to first order), and so does the relative
 * turn rate where a servo motor below its torque limit or a joint limit held it. Solved exactly this is the
 * semi-implicit Euler step of the whole chain with each body's mass K and the joints as constraints, whatever the
 * ratio of added to own mass; it is solved by sequential impulses (projected Gauss-Seidel, the method Box2D solves
 * its joints with: Catto 2005, Iterative dynamics with temporal coherence), with each body's full 3 x 3 inverse K,
 * the motor's torque limit and the limit's one-sided impulse respected.
 *
 * <p>A joint to a body the fluid does not know (static, or not registered) treats that body as immovable. Allocates
 * nothing once its arrays hold the world's joints.
 *
 * @implNote Not thread-safe; one per {@link FluidController}.
 */
final class JointProjection {
  /**
   * Gauss-Seidel sweeps over the joints per physics step, as many as JBox2D's velocity iterations: 24 change the
   * gallery's speeds at 60 x 16 by at most 0.2 % (the tadpoleGait's by 3 %, as much as any step change moves it) and
   * cost a tenth more of the step.
   */
  static final int ITERATIONS = 8;
  /** A sweep in which no joint is off by more than this (m/s, rad/s; float rounding of 1 m/s is 6e-8) ends it. */
  static final double SETTLED = 1e-8;

  private int count;
  private RevoluteJoint[] joints = new RevoluteJoint[8];
  private int[] endA = new int[8];
  private int[] endB = new int[8];
  // Per joint, the point constraint: [0, 1] the anchors' relative velocity to keep, [2..5] W^-1 (its 2 x 2
  // effective mass, W = J_A K_A^-1 J_A^T + J_B K_B^-1 J_B^T), [6, 7] r_A, [8, 9] r_B (anchor from centre of mass),
  // [10..15] X_A = K_A^-1 J_A^T, [16..21] X_B (3 x 2, row-major), J = [[1, 0, -r_y], [0, 1, r_x]].
  private double[] point = new double[8 * P];
  // Per joint, the turn rate: [0] the relative turn rate to keep, [1] 1 / s (s = e_w^T (K_A^-1 + K_B^-1) e_w),
  // [2..4] K_A^-1 e_w, [5..7] K_B^-1 e_w, [8] on (1) or off (0), [9, 10] the bounds of the accumulated impulse
  // (the servo's torque limit, a limit's one-sided push), [11] the accumulated impulse.
  private double[] angular = new double[8 * Q];
  private double[] fixed = new double[8 * 2]; // per joint the immovable ends' part of the anchors' relative velocity
  private final Vec2 anchor = new Vec2();
  private final double[] rel = new double[2];
  private double change; // the largest joint error the current sweep met

  private static final int P = 22;
  private static final int Q = 12;

  /**
   * Projects {@code v} (3 per body: vx, vy, w), the bodies' implicit velocities alone, onto the joints' constraints.
   *
   * @param invK per body the 3 x 3 inverse of K, row-major
   * @param raw per body the velocity the world step left (the joints' reference)
   * @param turnCos per body the cosine of its angle at the start of the step (the joint solver's geometry)
   * @param turnSin the same sine
   * @param dt the physics step
   */
  void project(Body[] bodies, int bodyCount, double[] invK, double[] v, double[] raw, double[] turnCos,
               double[] turnSin, double dt) {
    collect(bodies, bodyCount);
    if (count == 0) {
      return;
    }
    for (int j = 0; j < count; j++) {
      prepare(j, invK, raw, turnCos, turnSin, dt);
    }
    for (int it = 0; it < ITERATIONS; it++) {
      change = 0;
      for (int j = 0; j < count; j++) {
        solveAngular(j, v);
        solvePoint(j, v);
      }
      if (change < SETTLED) {
        break; // no joint was off by more than float rounding of the velocities
      }
    }
  }

  /** The revolute joints that touch a registered body, each once. */
  private void collect(Body[] bodies, int bodyCount) {
    count = 0;
    for (int i = 0; i < bodyCount; i++) {
      for (JointEdge e = bodies[i].getJointList(); e != null; e = e.next) {
        if (!(e.joint instanceof RevoluteJoint)) {
          continue;
        }
        int other = indexOf(bodies, bodyCount, e.other);
        if (other >= 0 && other < i) {
          continue; // counted from the other body
        }
        RevoluteJoint joint = (RevoluteJoint) e.joint;
        if (count == joints.length) {
          grow();
        }
        boolean first = joint.getBodyA() == bodies[i];
        joints[count] = joint;
        endA[count] = first ? i : other;
        endB[count] = first ? other : i;
        count++;
      }
    }
  }

  private static int indexOf(Body[] bodies, int bodyCount, Body b) {
    for (int i = 0; i < bodyCount; i++) {
      if (bodies[i] == b) {
        return i;
      }
    }
    return -1;
  }

  private void grow() {
    int n = 2 * joints.length;
    joints = Arrays.copyOf(joints, n);
    endA = Arrays.copyOf(endA, n);
    endB = Arrays.copyOf(endB, n);
    point = Arrays.copyOf(point, n * P);
    angular = Arrays.copyOf(angular, n * Q);
    fixed = Arrays.copyOf(fixed, n * 2);
  }

  /** r = R (local anchor - local centre), with body i's orientation at the step's start. */
  private void offset(Body body, Vec2 localAnchor, int i, double[] turnCos, double[] turnSin, int at) {
    double c = i >= 0 ? turnCos[i] : body.getTransform().q.c;
    double s = i >= 0 ? turnSin[i] : body.getTransform().q.s;
    Vec2 centre = body.getLocalCenter();
    double lx = localAnchor.x - centre.x;
    double ly = localAnchor.y - centre.y;
    point[at] = c * lx - s * ly;
    point[at + 1] = s * lx + c * ly;
  }

  private void prepare(int j, double[] invK, double[] raw, double[] turnCos, double[] turnSin, double dt) {
    RevoluteJoint joint = joints[j];
    int p = j * P;
    // The anchors as the world step's joint solver saw them: at the start of the step, where the bodies'
    // orientation was (cos, sin) (a body the fluid does not know: its present one).
    offset(joint.getBodyA(), joint.getLocalAnchorA(), endA[j], turnCos, turnSin, p + 6);
    offset(joint.getBodyB(), joint.getLocalAnchorB(), endB[j], turnCos, turnSin, p + 8);
    double w00 = 0;
    double w01 = 0;
    double w10 = 0;
    double w11 = 0;
    int q = j * Q;
    double s = 0;
    for (int end = 0; end < 2; end++) {
      int body = end == 0 ? endA[j] : endB[j];
      double rx = point[p + 6 + 2 * end];
      double ry = point[p + 7 + 2 * end];
      int x = p + 10 + 6 * end;
      int y = q + 2 + 3 * end;
      if (body < 0) { // immovable
        Arrays.fill(point, x, x + 6, 0);
        Arrays.fill(angular, y, y + 3, 0);
        continue;
      }
      int k = 9 * body;
      double x00 = invK[k] - invK[k + 2] * ry;
      double x10 = invK[k + 3] - invK[k + 5] * ry;
      double x20 = invK[k + 6] - invK[k + 8] * ry;
      double x01 = invK[k + 1] + invK[k + 2] * rx;
      double x11 = invK[k + 4] + invK[k + 5] * rx;
      double x21 = invK[k + 7] + invK[k + 8] * rx;
      point[x] = x00;
      point[x + 1] = x01;
      point[x + 2] = x10;
      point[x + 3] = x11;
      point[x + 4] = x20;
      point[x + 5] = x21;
      w00 += x00 - ry * x20;
      w01 += x01 - ry * x21;
      w10 += x10 + rx * x20;
      w11 += x11 + rx * x21;
      angular[y] = invK[k + 2];
      angular[y + 1] = invK[k + 5];
      angular[y + 2] = invK[k + 8];
      s += invK[k + 8];
    }
    double det = w00 * w11 - w01 * w10;
    double inv = det != 0 ? 1 / det : 0;
    point[p + 2] = w11 * inv;
    point[p + 3] = -w01 * inv;
    point[p + 4] = -w10 * inv;
    point[p + 5] = w00 * inv;
    relative(j, raw);
    point[p] = rel[0];
    point[p + 1] = rel[1];
    fixed[2 * j] = 0;
    fixed[2 * j + 1] = 0;
    if (endB[j] < 0) {
      fixed[2 * j] += velocityX(-1, joint.getBodyB(), raw, point[p + 9]);
      fixed[2 * j + 1] += velocityY(-1, joint.getBodyB(), raw, point[p + 8]);
    }
    if (endA[j] < 0) {
      fixed[2 * j] -= velocityX(-1, joint.getBodyA(), raw, point[p + 7]);
      fixed[2 * j + 1] -= velocityY(-1, joint.getBodyA(), raw, point[p + 6]);
    }

    angular[q] = turn(j, raw);
    angular[q + 1] = s > 0 ? 1 / s : 0;
    angular[q + 11] = 0;
    // A servo below its torque limit held the turn rate; so did a limit that pushed (its impulse one-sided).
    float inverseDt = (float) (1 / dt);
    boolean motorOn = joint.isMotorEnabled();
    double motor = motorOn ? joint.getMotorTorque(inverseDt) * dt : 0;
    double maxMotor = joint.getMaxMotorTorque() * dt;
    double limit = joint.isLimitEnabled() ? joint.getReactionTorque(inverseDt) * dt : 0;
    boolean servo = motorOn && Math.abs(motor) < 0.999 * maxMotor;
    double lower = Double.NEGATIVE_INFINITY;
    double upper = Double.POSITIVE_INFINITY;
    if (servo) {
      lower = -maxMotor - motor;
      upper = maxMotor - motor;
    }
    if (limit > 0) {
      lower = Math.max(lower, -limit);
    } else if (limit < 0) {
      upper = Math.min(upper, -limit);
    }
    angular[q + 8] = servo || limit != 0 ? 1 : 0;
    angular[q + 9] = lower;
    angular[q + 10] = upper;
  }

  /** Joint j's anchors' relative velocity (B's minus A's) under velocities v, into rel. */
  private void relative(int j, double[] v) {
    int p = j * P;
    double ax = velocityX(endA[j], joints[j].getBodyA(), v, point[p + 7]);
    double ay = velocityY(endA[j], joints[j].getBodyA(), v, point[p + 6]);
    double bx = velocityX(endB[j], joints[j].getBodyB(), v, point[p + 9]);
    double by = velocityY(endB[j], joints[j].getBodyB(), v, point[p + 8]);
    rel[0] = bx - ax;
    rel[1] = by - ay;
  }

  /** x-velocity of a body's point at r from its centre: from v if registered, else the body's own (immovable). */
  private static double velocityX(int i, Body body, double[] v, double ry) {
    return i >= 0 ? v[3 * i] - v[3 * i + 2] * ry : body.getLinearVelocity().x - body.getAngularVelocity() * ry;
  }

  private static double velocityY(int i, Body body, double[] v, double rx) {
    return i >= 0 ? v[3 * i + 1] + v[3 * i + 2] * rx : body.getLinearVelocity().y + body.getAngularVelocity() * rx;
  }

  private double turn(int j, double[] v) {
    int a = endA[j];
    int b = endB[j];
    double wb = b >= 0 ? v[3 * b + 2] : joints[j].getBodyB().getAngularVelocity();
    double wa = a >= 0 ? v[3 * a + 2] : joints[j].getBodyA().getAngularVelocity();
    return wb - wa;
  }

  private void solveAngular(int j, double[] v) {
    int q = j * Q;
    if (angular[q + 8] == 0 || angular[q + 1] == 0) {
      return;
    }
    double error = turn(j, v) - angular[q];
    double tau = -error * angular[q + 1];
    double old = angular[q + 11];
    double total = Math.max(angular[q + 9], Math.min(angular[q + 10], old + tau));
    tau = total - old;
    angular[q + 11] = total;
    if (tau != 0) {
      change = Math.max(change, Math.abs(error));
    }
    apply(endB[j], v, angular, q + 5, tau, 1);
    apply(endA[j], v, angular, q + 2, tau, -1);
  }

  private void solvePoint(int j, double[] v) {
    int p = j * P;
    int a = endA[j];
    int b = endB[j];
    // The anchors' relative velocity (an immovable end's part is constant: in fixed[2j, 2j + 1]).
    double relX = fixed[2 * j];
    double relY = fixed[2 * j + 1];
    if (b >= 0) {
      relX += v[3 * b] - v[3 * b + 2] * point[p + 9];
      relY += v[3 * b + 1] + v[3 * b + 2] * point[p + 8];
    }
    if (a >= 0) {
      relX -= v[3 * a] - v[3 * a + 2] * point[p + 7];
      relY -= v[3 * a + 1] + v[3 * a + 2] * point[p + 6];
    }
    double ex = relX - point[p];
    double ey = relY - point[p + 1];
    double px = -(point[p + 2] * ex + point[p + 3] * ey);
    double py = -(point[p + 4] * ex + point[p + 5] * ey);
    change = Math.max(change, Math.abs(ex) + Math.abs(ey));
    if (b >= 0) {
      int x = p + 16;
      v[3 * b] += point[x] * px + point[x + 1] * py;
      v[3 * b + 1] += point[x + 2] * px + point[x + 3] * py;
      v[3 * b + 2] += point[x + 4] * px + point[x + 5] * py;
    }
    if (a >= 0) {
      int x = p + 10;
      v[3 * a] -= point[x] * px + point[x + 1] * py;
      v[3 * a + 1] -= point[x + 2] * px + point[x + 3] * py;
      v[3 * a + 2] -= point[x + 4] * px + point[x + 5] * py;
    }
  }

  /** v_i += sign tau (column at), for a registered body i. */
  private static void apply(int i, double[] v, double[] column, int at, double tau, int sign) {
    if (i < 0) {
      return;
    }
    v[3 * i] += sign * column[at] * tau;
    v[3 * i + 1] += sign * column[at + 1] * tau;
    v[3 * i + 2] += sign * column[at + 2] * tau;
  }
}
