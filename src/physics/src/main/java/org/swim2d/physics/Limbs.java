package org.swim2d.physics;

import java.util.Arrays;
import org.jbox2d.common.Transform;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.Joint;
import org.jbox2d.dynamics.joints.JointEdge;
import org.jbox2d.dynamics.joints.RevoluteJoint;

/**
 * The hydrodynamic model's limbs (docs/physics.md section 12, "Limbs"): a limb is a run of bodies joined end to
 * end. Two bodies are linked when neither has more than two joints to other registered bodies (a branching body,
 * a torso with fins, is a limb of its own) and the joint between them lies outside the inner half of each one's
 * equivalent ellipse, the same way on both: the end of a long piece at the end of the next, the flank of a wide
 * piece at the flank of the next (a snout cut into thin slices), a round piece either way, but not the end of a fin
 * at the flank of a torso.
 * The fluid sees a limb as one slender body cut into pieces, not as so many separate plates:
 * <ul>
 *   <li>a face at which a piece is linked to the next (facing the link, within 45 degrees, with the link's anchor on
 *       it, as where two boxes of a chain meet) is covered by the neighbour as far as the neighbour's extent along
 *       it reaches: pressure drag and friction act only on the rest of it;</li>
 *   <li>the boundary layer grows along the whole limb: the skin friction's Reynolds number takes the limb's length;
 *   </li>
 *   <li>a piece's chord for the circulatory lift runs along the limb (link to link, or from its link through its
 *       ellipse's centre for an end piece), its length the piece's along the limb, and its plate weight is the
 *       limb's, 1 - (the piece's half-width across the limb) / (half the limb's length).</li>
 * </ul>
 * The limb's length is the sum of its pieces' lengths along it (link to link; link to the far side of the
 * (largest) fixture's equivalent ellipse for an end piece), so none of this depends on how many pieces a body is
 * cut into. A body without links keeps its own ellipse for all three, so its forces are what they were. Only
 * revolute joints link (their anchors are fixed in the bodies' frames).
 *
 * <p>All of this is a function of the bodies' own frames (the ellipses, the joints' local anchors), so it is worked
 * out once and kept while the registered bodies, their joints and their largest fixtures' ellipses stay the same
 * (checked each step, a walk over the joint lists); each step only turns the kept axes and anchors into the world.
 * Allocates nothing once its arrays hold the registered bodies and joints.
 *
 * @implNote Not thread-safe; one per {@link FluidController}.
 */
final class Limbs {
  private static final int E = 6; // per body: centre x, y, unit axis x, y (body frame), semi-axes a, b

  private static final int INSIDE = 0;
  private static final int END = 1;
  private static final int FLANK = 2;
  private static final int ROUND = 3;
  private static final int OBLIQUE = 4;

  private int size;
  // Per registered body, offered this step: its largest fixture's equivalent ellipse, body frame.
  private double[] ellipse = new double[E * 8];
  // What the kept topology was worked out from: the bodies, their ellipses and the joints in their joint lists.
  private int keptSize = -1;
  private Body[] keptBodies = new Body[8];
  private double[] keptEllipse = new double[E * 8];
  private int[] jointStart = new int[9];
  private Joint[] keptJoints = new Joint[16];
  // The kept topology, per body: its links (revolute joints end to end with a body of at most two joints itself:
  // how many, their anchors on it in its frame, the bodies at their other ends); along its limb, its unit axis
  // (body frame), its length and plate weight; its limb's length.
  private int[] links = new int[8];
  private int[] neighbour = new int[2 * 8];
  private double[] localAnchors = new double[4 * 8];
  private double[] piece = new double[5 * 8]; // axis x, y (body frame), length, plate weight, limb length
  private int[] degree = new int[8];
  private int[] limb = new int[8];
  private double[] limbLength = new double[8];
  private int[] stack = new int[8];
  // This step, per body with links: its ellipse's centre, its axis along the limb, its anchors, all in the world;
  // per body its ellipse's axis in the world (for the support of a neighbour along a face).
  private double[] world = new double[10 * 8];

  /** Makes room for {@code n} bodies and forgets the last step's fixtures. */
  void clear(int n) {
    if (n > degree.length) {
      int c = Math.max(n, 2 * degree.length);
      ellipse = Arrays.copyOf(ellipse, E * c);
      keptBodies = Arrays.copyOf(keptBodies, c);
      keptEllipse = Arrays.copyOf(keptEllipse, E * c);
      jointStart = Arrays.copyOf(jointStart, c + 1);
      links = Arrays.copyOf(links, c);
      neighbour = Arrays.copyOf(neighbour, 2 * c);
      localAnchors = Arrays.copyOf(localAnchors, 4 * c);
      piece = Arrays.copyOf(piece, 5 * c);
      degree = Arrays.copyOf(degree, c);
      limb = Arrays.copyOf(limb, c);
      limbLength = Arrays.copyOf(limbLength, c);
      stack = Arrays.copyOf(stack, c);
      world = Arrays.copyOf(world, 10 * c);
    }
    size = n;
    Arrays.fill(ellipse, 0, E * n, 0);
  }

  /**
   * Body b has a fixture with this equivalent ellipse (body frame); the body keeps its largest. Offer every fixture
   * of every body, then {@link #limbs}.
   */
  void offer(int b, double cx, double cy, double ux, double uy, double semiMajor, double semiMinor) {
    int k = E * b;
    if (semiMajor <= ellipse[k + 4]) {
      return;
    }
    ellipse[k] = cx;
    ellipse[k + 1] = cy;
    ellipse[k + 2] = ux;
    ellipse[k + 3] = uy;
    ellipse[k + 4] = semiMajor;
    ellipse[k + 5] = semiMinor;
  }

  /** The limbs of this step: the kept topology (worked out again if anything it came from changed), in the world. */
  void limbs(Body[] bodies) {
    if (!unchanged(bodies)) {
      topology(bodies);
    }
    for (int b = 0; b < size; b++) {
      Transform xf = bodies[b].getTransform();
      double c = xf.q.c;
      double s = xf.q.s;
      double norm = Math.sqrt(c * c + s * s); // JBox2D's table rotation is not quite orthonormal
      int k = E * b;
      int w = 10 * b;
      world[w + 8] = (c * ellipse[k + 2] - s * ellipse[k + 3]) / norm;
      world[w + 9] = (s * ellipse[k + 2] + c * ellipse[k + 3]) / norm;
      if (links[b] == 0) {
        continue;
      }
      int p = 5 * b;
      world[w] = xf.p.x + c * ellipse[k] - s * ellipse[k + 1];
      world[w + 1] = xf.p.y + s * ellipse[k] + c * ellipse[k + 1];
      world[w + 2] = (c * piece[p] - s * piece[p + 1]) / norm;
      world[w + 3] = (s * piece[p] + c * piece[p + 1]) / norm;
      for (int i = 0; i < links[b]; i++) {
        double ax = localAnchors[4 * b + 2 * i];
        double ay = localAnchors[4 * b + 2 * i + 1];
        world[w + 4 + 2 * i] = xf.p.x + c * ax - s * ay;
        world[w + 5 + 2 * i] = xf.p.y + s * ax + c * ay;
      }
    }
  }

  /** Whether the bodies, their ellipses and their joint lists are those the kept topology was worked out from. */
  private boolean unchanged(Body[] bodies) {
    if (size != keptSize) {
      return false;
    }
    for (int b = 0; b < size; b++) {
      if (bodies[b] != keptBodies[b]) {
        return false;
      }
      for (int i = E * b; i < E * b + E; i++) {
        if (ellipse[i] != keptEllipse[i]) {
          return false;
        }
      }
      int j = jointStart[b];
      for (JointEdge e = bodies[b].getJointList(); e != null; e = e.next) {
        if (j == jointStart[b + 1] || keptJoints[j++] != e.joint) {
          return false;
        }
      }
      if (j != jointStart[b + 1]) {
        return false;
      }
    }
    return true;
  }

  /** Works out and keeps each body's links, its piece of its limb and the limbs' lengths, in the bodies' frames. */
  private void topology(Body[] bodies) {
    int joints = 0;
    for (int b = 0; b < size; b++) {
      keptBodies[b] = bodies[b];
      jointStart[b] = joints;
      int d = 0;
      for (JointEdge e = bodies[b].getJointList(); e != null; e = e.next) {
        if (joints == keptJoints.length) {
          keptJoints = Arrays.copyOf(keptJoints, 2 * keptJoints.length);
        }
        keptJoints[joints++] = e.joint;
        if (indexOf(bodies, e.other) >= 0) {
          d++;
        }
      }
      degree[b] = d;
      links[b] = 0;
      limb[b] = -1;
    }
    jointStart[size] = joints;
    System.arraycopy(ellipse, 0, keptEllipse, 0, E * size);
    keptSize = size;
    for (int b = 0; b < size; b++) {
      if (degree[b] > 2) {
        continue; // a branching body is a limb of its own
      }
      Body body = bodies[b];
      for (JointEdge e = body.getJointList(); e != null; e = e.next) {
        int o = indexOf(bodies, e.other);
        if (o < 0 || degree[o] > 2 || !(e.joint instanceof RevoluteJoint)) {
          continue;
        }
        RevoluteJoint j = (RevoluteJoint) e.joint;
        boolean first = j.getBodyA() == body;
        Vec2 mine = first ? j.getLocalAnchorA() : j.getLocalAnchorB();
        Vec2 theirs = first ? j.getLocalAnchorB() : j.getLocalAnchorA();
        if (links[b] < 2 && linked(where(b, mine.x, mine.y), where(o, theirs.x, theirs.y))) {
          localAnchors[4 * b + 2 * links[b]] = mine.x;
          localAnchors[4 * b + 2 * links[b] + 1] = mine.y;
          neighbour[2 * b + links[b]] = o;
          links[b]++;
        }
      }
    }
    int limbs = 0;
    for (int b = 0; b < size; b++) {
      if (limb[b] >= 0) {
        continue;
      }
      double length = 0;
      int top = 0;
      stack[top++] = b;
      limb[b] = limbs;
      while (top > 0) {
        int i = stack[--top];
        length += pieceLength(i);
        for (int l = 0; l < links[i]; l++) {
          int o = neighbour[2 * i + l];
          if (limb[o] < 0) {
            limb[o] = limbs;
            stack[top++] = o;
          }
        }
      }
      limbLength[limbs++] = length;
    }
    for (int b = 0; b < size; b++) {
      int p = 5 * b;
      double half = limbLength[limb[b]] / 2;
      double across = support(E * b, -piece[p + 1], piece[p]);
      piece[p + 3] = half > 0 ? Math.max(0, 1 - across / half) : 0;
      piece[p + 4] = limbLength[limb[b]];
    }
  }

  /**
   * Where point (x, y) (body frame) is on body i: INSIDE its ellipse's inner half that way, else at an END (within
   * 30 degrees of the major axis) or a FLANK (within 30 degrees of the minor axis) of an elongated ellipse
   * (a > 1.5 b), anywhere on a ROUND one, or OBLIQUE.
   */
  private int where(int i, double x, double y) {
    int k = E * i;
    double dx = x - ellipse[k];
    double dy = y - ellipse[k + 1];
    double r = Math.sqrt(dx * dx + dy * dy);
    if (!(r > 0) || r < 0.5 * support(k, dx / r, dy / r)) {
      return INSIDE;
    }
    if (!(ellipse[k + 4] > 1.5 * ellipse[k + 5])) {
      return ROUND;
    }
    double along = Math.abs(dx * ellipse[k + 2] + dy * ellipse[k + 3]);
    return along >= 0.866 * r ? END : along <= 0.5 * r ? FLANK : OBLIQUE;
  }

  /**
   * Whether a joint where the two bodies have it so links them end to end: outside both's inner halves, and the
   * same way on both (the end of a long piece at the end of the next, the flank of a wide piece at the flank of the
   * next, or a round piece either way), but not the end of one at the flank of the other (a fin on a torso's side).
   */
  private static boolean linked(int p, int q) {
    if (p == INSIDE || q == INSIDE || p == OBLIQUE || q == OBLIQUE) {
      return false;
    }
    return p == q || p == ROUND || q == ROUND;
  }

  /** Body i's length along its limb, and (piece) its axis along the limb, body frame. */
  private double pieceLength(int i) {
    int k = E * i;
    int p = 5 * i;
    piece[p] = 0;
    piece[p + 1] = 0;
    piece[p + 2] = 0;
    if (links[i] == 2 || links[i] == 1) {
      double dx = ellipse[k] - localAnchors[4 * i];
      double dy = ellipse[k + 1] - localAnchors[4 * i + 1];
      if (links[i] == 2) {
        dx = localAnchors[4 * i + 2] - localAnchors[4 * i];
        dy = localAnchors[4 * i + 3] - localAnchors[4 * i + 1];
      }
      double r = Math.sqrt(dx * dx + dy * dy);
      if (r > 0) {
        piece[p] = dx / r;
        piece[p + 1] = dy / r;
        piece[p + 2] = links[i] == 2 ? r : r + support(k, dx / r, dy / r);
        return piece[p + 2];
      }
    }
    return 2 * ellipse[k + 4];
  }

  /**
   * The part of the edge p -> q of body b (world, counter-clockwise, so (e_y, -e_x) points out) that the fluid
   * meets: 1 unless it is a face the body is linked by, one facing the link (its outward normal within 45 degrees of
   * the way from the ellipse's centre to the link's anchor) with the anchor on it (within a tenth of its length), as
   * where two boxes of a chain meet. The neighbour covers such a face as far as its own extent along it reaches
   * (twice the support of its ellipse that way), so a face as wide as the next piece feels nothing and a wider one
   * the rest.
   */
  double exposed(int b, double px, double py, double qx, double qy) {
    int d = links[b];
    double ex = qx - px;
    double ey = qy - py;
    double ll = ex * ex + ey * ey;
    if (d == 0 || !(ll > 0)) {
      return 1;
    }
    int w = 10 * b;
    for (int i = 0; i < d; i++) {
      double anchorX = world[w + 4 + 2 * i];
      double anchorY = world[w + 5 + 2 * i];
      double ax = anchorX - px;
      double ay = anchorY - py;
      double t = Math.max(0, Math.min(1, (ax * ex + ay * ey) / ll));
      double dx = ax - t * ex;
      double dy = ay - t * ey;
      if (dx * dx + dy * dy > 0.01 * ll) {
        continue; // the anchor is not on this edge (most edges: decided without a square root)
      }
      double l = Math.sqrt(ll);
      double ox = anchorX - world[w];
      double oy = anchorY - world[w + 1];
      if ((ey * ox - ex * oy) / l >= 0.7071 * Math.sqrt(ox * ox + oy * oy)) { // n.o with n = (e_y, -e_x) / l
        int o = neighbour[2 * b + i];
        double covered = 2 * worldSupport(o, ex / l, ey / l);
        return Math.max(0, 1 - covered / l);
      }
    }
    return 1;
  }

  /** Whether body b is a piece of a limb of several bodies: then its chord runs along the limb. */
  boolean inLimb(int b) {
    return links[b] > 0;
  }

  /** Body b's unit axis along its limb, world ({@link #inLimb} bodies). */
  double chordX(int b) {
    return world[10 * b + 2];
  }

  double chordY(int b) {
    return world[10 * b + 3];
  }

  /** Body b's length along its limb. */
  double chord(int b) {
    return piece[5 * b + 2];
  }

  /** Length of body b's limb (its own 2a without links). */
  double limbLength(int b) {
    return piece[5 * b + 4];
  }

  /** How plate-like body b's limb is at b: 1 - (b's half-width across the limb) / (half the limb's length). */
  double plate(int b) {
    return piece[5 * b + 3];
  }

  /** The ellipse's extent from its centre along unit e (body frame): sqrt(a^2 (e.u)^2 + b^2 (e.n)^2). */
  private double support(int k, double ex, double ey) {
    double along = ex * ellipse[k + 2] + ey * ellipse[k + 3];
    double across = -ex * ellipse[k + 3] + ey * ellipse[k + 2];
    return Math.sqrt(ellipse[k + 4] * ellipse[k + 4] * along * along
        + ellipse[k + 5] * ellipse[k + 5] * across * across);
  }

  /** Body o's ellipse's extent from its centre along unit e, world. */
  private double worldSupport(int o, double ex, double ey) {
    int k = E * o;
    double ux = world[10 * o + 8];
    double uy = world[10 * o + 9];
    double along = ex * ux + ey * uy;
    double across = -ex * uy + ey * ux;
    return Math.sqrt(ellipse[k + 4] * ellipse[k + 4] * along * along
        + ellipse[k + 5] * ellipse[k + 5] * across * across);
  }

  private int indexOf(Body[] bodies, Body body) {
    for (int i = 0; i < size; i++) {
      if (bodies[i] == body) {
        return i;
      }
    }
    return -1;
  }
}
