package org.swim2d.physics;

import java.util.Arrays;
import org.jbox2d.common.Transform;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.Joint;
import org.jbox2d.dynamics.joints.JointEdge;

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
 * cut into. A body without links keeps its own ellipse for all three, so its forces are what they were. Allocates
 * nothing once its arrays hold the registered bodies.
 *
 * @implNote Not thread-safe; one per {@link FluidController}.
 */
final class Limbs {
  private static final int E = 6; // per body: centre x, y (world), unit axis x, y (world), semi-axes a, b

  private int size;
  // Per registered body this step: its largest fixture's equivalent ellipse (body frame until limbs() moves it to
  // the world); how many joints to other registered bodies it has; its links (joints end to end with one of at
  // most two joints itself: how many, their anchors on it, world, and the bodies at their other ends); its limb and
  // each limb's length.
  private double[] ellipse = new double[E * 8];
  private int[] degree = new int[8];
  private int[] links = new int[8];
  private int[] neighbour = new int[2 * 8];
  private double[] anchors = new double[4 * 8];
  private int[] limb = new int[8];
  private double[] limbLength = new double[8];
  private double[] piece = new double[3 * 8]; // per body in a limb: its unit axis along the limb (world), its length
  private int[] stack = new int[8];
  private final Vec2 anchor = new Vec2();

  /** Makes room for {@code n} bodies and forgets the last step's fixtures. */
  void clear(int n) {
    if (n > degree.length) {
      int c = Math.max(n, 2 * degree.length);
      ellipse = Arrays.copyOf(ellipse, E * c);
      degree = Arrays.copyOf(degree, c);
      links = Arrays.copyOf(links, c);
      neighbour = Arrays.copyOf(neighbour, 2 * c);
      anchors = Arrays.copyOf(anchors, 4 * c);
      limb = Arrays.copyOf(limb, c);
      limbLength = Arrays.copyOf(limbLength, c);
      piece = Arrays.copyOf(piece, 3 * c);
      stack = Arrays.copyOf(stack, c);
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

  /**
   * The part of the edge p -> q of body b (counter-clockwise, so (e_y, -e_x) points out) that the fluid meets: 1
   * unless it is a face the body is linked by, one facing the link (its outward normal within 45 degrees of the way
   * from the ellipse's centre to the link's anchor) with the anchor on it (within a tenth of its length), as where
   * two boxes of a chain meet. The neighbour covers such a face as far as its own extent along it reaches
   * (2 support of its ellipse that way), so a face as wide as the next piece feels nothing and a wider one the rest.
   */
  double exposed(int b, double px, double py, double qx, double qy) {
    int d = links[b];
    double ex = qx - px;
    double ey = qy - py;
    double ll = ex * ex + ey * ey;
    if (d == 0 || !(ll > 0)) {
      return 1;
    }
    int k = E * b;
    double l = Math.sqrt(ll);
    double nx = ey / l;
    double ny = -ex / l;
    for (int i = 0; i < d; i++) {
      double ox = anchors[4 * b + 2 * i] - ellipse[k];
      double oy = anchors[4 * b + 2 * i + 1] - ellipse[k + 1];
      if (nx * ox + ny * oy < 0.7071 * Math.hypot(ox, oy)) {
        continue;
      }
      double ax = anchors[4 * b + 2 * i] - px;
      double ay = anchors[4 * b + 2 * i + 1] - py;
      double t = Math.max(0, Math.min(1, (ax * ex + ay * ey) / ll));
      double dx = ax - t * ex;
      double dy = ay - t * ey;
      if (dx * dx + dy * dy <= 0.01 * ll) {
        double covered = 2 * support(E * neighbour[2 * b + i], ex / l, ey / l);
        return Math.max(0, 1 - covered / l);
      }
    }
    return 1;
  }

  /**
   * Each body's ellipse in the world, its joints, its links (joints to another body end to end), its limb (an index
   * into limbLength) and the limbs' lengths.
   */
  void limbs(Body[] bodies) {
    for (int b = 0; b < size; b++) {
      Body body = bodies[b];
      int k = E * b;
      Transform xf = body.getTransform();
      double c = xf.q.c;
      double s = xf.q.s;
      double norm = Math.sqrt(c * c + s * s); // JBox2D's table rotation is not quite orthonormal
      double lx = ellipse[k];
      double ly = ellipse[k + 1];
      double lux = ellipse[k + 2];
      double luy = ellipse[k + 3];
      ellipse[k] = xf.p.x + c * lx - s * ly;
      ellipse[k + 1] = xf.p.y + s * lx + c * ly;
      ellipse[k + 2] = (c * lux - s * luy) / norm;
      ellipse[k + 3] = (s * lux + c * luy) / norm;
      int d = 0;
      for (JointEdge e = body.getJointList(); e != null; e = e.next) {
        if (indexOf(bodies, e.other) >= 0) {
          d++;
        }
      }
      degree[b] = d;
      links[b] = 0;
      limb[b] = -1;
    }
    for (int b = 0; b < size; b++) {
      if (degree[b] > 2) {
        continue; // a branching body is a limb of its own
      }
      Body body = bodies[b];
      for (JointEdge e = body.getJointList(); e != null; e = e.next) {
        int o = indexOf(bodies, e.other);
        if (o < 0 || degree[o] > 2) {
          continue;
        }
        // The joint's point, the same from either side: the middle of its two anchors.
        e.joint.getAnchorA(anchor);
        double mx = anchor.x;
        double my = anchor.y;
        e.joint.getAnchorB(anchor);
        mx = (mx + anchor.x) / 2;
        my = (my + anchor.y) / 2;
        if (links[b] < 2 && linked(b, o, mx, my)) {
          anchorOf(e.joint, body);
          anchors[4 * b + 2 * links[b]] = anchor.x;
          anchors[4 * b + 2 * links[b] + 1] = anchor.y;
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
  }

  private static final int INSIDE = 0;
  private static final int END = 1;
  private static final int FLANK = 2;
  private static final int ROUND = 3;
  private static final int OBLIQUE = 4;

  /**
   * Where point (x, y) is on body i: INSIDE its ellipse's inner half that way, else at an END (within 30 degrees of
   * the major axis) or a FLANK (within 30 degrees of the minor axis) of an elongated ellipse (a > 1.5 b), anywhere
   * on a ROUND one, or OBLIQUE.
   */
  private int where(int i, double x, double y) {
    int k = E * i;
    double dx = x - ellipse[k];
    double dy = y - ellipse[k + 1];
    double r = Math.hypot(dx, dy);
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
   * Whether the joint at (x, y) links bodies b and o end to end: outside both's inner halves, and the same way on
   * both (the end of a long piece at the end of the next, the flank of a wide piece at the flank of the next, or a
   * round piece either way), but not the end of one at the flank of the other (a fin on a torso's side).
   */
  private boolean linked(int b, int o, double x, double y) {
    int p = where(b, x, y);
    int q = where(o, x, y);
    if (p == INSIDE || q == INSIDE || p == OBLIQUE || q == OBLIQUE) {
      return false;
    }
    return p == q || p == ROUND || q == ROUND;
  }

  /** Body i's length along its limb, and (piece) its axis along the limb and that length. */
  private double pieceLength(int i) {
    int k = E * i;
    int p = 3 * i;
    piece[p + 2] = 0;
    if (links[i] == 2 || links[i] == 1) {
      double dx = ellipse[k] - anchors[4 * i];
      double dy = ellipse[k + 1] - anchors[4 * i + 1];
      if (links[i] == 2) {
        dx = anchors[4 * i + 2] - anchors[4 * i];
        dy = anchors[4 * i + 3] - anchors[4 * i + 1];
      }
      double r = Math.hypot(dx, dy);
      if (r > 0) {
        piece[p] = dx / r;
        piece[p + 1] = dy / r;
        piece[p + 2] = links[i] == 2 ? r : r + support(k, dx / r, dy / r);
        return piece[p + 2];
      }
    }
    return 2 * ellipse[k + 4];
  }

  /** Whether body b is a piece of a limb of several bodies: then its chord runs along the limb. */
  boolean inLimb(int b) {
    return piece[3 * b + 2] > 0;
  }

  /** Body b's unit axis along its limb (world) and its length along it ({@link #inLimb} bodies). */
  double chordX(int b) {
    return piece[3 * b];
  }

  double chordY(int b) {
    return piece[3 * b + 1];
  }

  double chord(int b) {
    return piece[3 * b + 2];
  }

  /** Length of body b's limb (its own 2a without links). */
  double limbLength(int b) {
    return limbLength[limb[b]];
  }

  /** How plate-like body b's limb is at b: 1 - (b's half-width across the limb) / (half the limb's length). */
  double plate(int b) {
    double half = limbLength[limb[b]] / 2;
    double across = support(E * b, -piece[3 * b + 1], piece[3 * b]);
    return half > 0 ? Math.max(0, 1 - across / half) : 0;
  }

  /** The ellipse's extent from its centre along unit e: sqrt(a^2 (e.u)^2 + b^2 (e.n)^2). */
  private double support(int k, double ex, double ey) {
    double along = ex * ellipse[k + 2] + ey * ellipse[k + 3];
    double across = -ex * ellipse[k + 3] + ey * ellipse[k + 2];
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

  private void anchorOf(Joint j, Body body) {
    if (j.getBodyA() == body) {
      j.getAnchorA(anchor);
    } else {
      j.getAnchorB(anchor);
    }
  }
}
