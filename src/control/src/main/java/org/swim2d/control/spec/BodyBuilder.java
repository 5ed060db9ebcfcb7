package org.swim2d.control.spec;

import java.util.ArrayList;
import java.util.List;

/**
 * Builds the body of one parameter vector ({@link Morphology#plan}):
 *
 * <ol>
 *   <li>each slot's value is its mapping of the raw coordinate;
 *   <li>a total held by normalising: the scalable values (the free sizes; holding the mass with free densities,
 *       the free densities) are multiplied by the factor c that gives the file's total back. Every area is a
 *       polynomial of degree at most 2 in c (a box's sides, a disc's radius, a polygon's scales or its vertex
 *       coordinates enter the shoelace formula at most twice), so c is the root of a quadratic, polished by Newton;
 *   <li>every value must be within its hard bounds, every polygon strictly convex, every lower limit below its
 *       upper one;
 *   <li>the chain is put back together from the root: a joint's anchor, in each of its two bodies' frames, is
 *       stretched with that body's outline (a box's x by its new length over the old, y by width; a disc by its
 *       radius; a polygon by its scales), so a child keeps its joint at its parent's end; the child is then placed so
 *       that its own stretched anchor lands there, and its descendants follow. Build angles never change.
 * </ol>
 *
 * Not thread-bound and not cached: a few dozen numbers per evaluation, against an episode of thousands of steps.
 */
final class BodyBuilder {
  private final Morphology morphology;
  private final List<BodySpec> bodies;
  private final List<JointSpec> joints;
  private final int root;
  /** Body (or, for joint slots, joint) index of each slot. */
  private final int[] owner;
  /** Which slots the normalising factor multiplies. */
  private final boolean[] scalable;

  BodyBuilder(Morphology morphology, List<BodySpec> bodies, List<JointSpec> joints, String root) {
    this.morphology = morphology;
    this.bodies = bodies;
    this.joints = joints;
    this.root = bodyIndex(bodies, root);
    List<BodySlot> slots = morphology.slots();
    owner = new int[slots.size()];
    for (int k = 0; k < owner.length; k++) {
      BodySlot s = slots.get(k);
      owner[k] = s.kind().ofJoint() ? jointIndex(joints, s.owner()) : bodyIndex(bodies, s.owner());
    }
    scalable = scalableSlots(morphology, owner);
  }

  /**
   * The slots a normalising hold multiplies: holding the mass with some free density, the densities; otherwise
   * the sizes, where a polygon with a free scale scales by it (its vertex slots then stay as mapped).
   */
  static boolean[] scalableSlots(Morphology m, int[] owner) {
    List<BodySlot> slots = m.slots();
    boolean[] s = new boolean[slots.size()];
    if (m.hold() == null || m.hold().method() != Morphology.Method.NORMALISE) {
      return s;
    }
    boolean densities = m.hold().quantity() == Morphology.Quantity.MASS
        && slots.stream().anyMatch(x -> x.kind() == BodySlot.Kind.DENSITY);
    for (int k = 0; k < s.length; k++) {
      BodySlot slot = slots.get(k);
      if (densities) {
        s[k] = slot.kind() == BodySlot.Kind.DENSITY;
      } else if (slot.kind() == BodySlot.Kind.VERTEX_X || slot.kind() == BodySlot.Kind.VERTEX_Y) {
        int body = owner[k];
        boolean scaled = false;
        for (int j = 0; j < slots.size(); j++) {
          scaled |= slots.get(j).kind().isPolygonScale() && owner[j] == body;
        }
        s[k] = !scaled;
      } else {
        s[k] = slot.kind().isSize();
      }
    }
    return s;
  }

  /** True if a normalising hold has something to rescale. */
  boolean rescales() {
    for (boolean b : scalable) {
      if (b) {
        return true;
      }
    }
    return false;
  }

  BodyPlan build(double[] params, int offset) {
    List<BodySlot> slots = morphology.slots();
    int n = slots.size();
    double[] v = new double[n];
    for (int k = 0; k < n; k++) {
      v[k] = slots.get(k).mapping().apply(params[offset + k]);
    }
    Morphology.Hold hold = morphology.hold();
    boolean normalised = hold != null && hold.method() == Morphology.Method.NORMALISE;
    double c = 1;
    if (normalised) {
      c = normalisingFactor(v, hold);
      for (int k = 0; k < n; k++) {
        if (scalable[k]) {
          v[k] *= c;
        }
      }
    }
    for (int k = 0; k < n; k++) {
      BodySlot s = slots.get(k);
      if (!s.inBounds(v[k])) {
        throw new ImpossibleBodyException(k, s.name(), BodySlot.format(v[k]) + " is outside its bounds "
            + s.bounds() + (normalised && scalable[k] ? " once the total " + hold.quantity().key() + " is held"
                + " (every free " + (s.kind() == BodySlot.Kind.DENSITY ? "density" : "size") + " times "
                + BodySlot.format(c) + ")" : ""));
      }
    }
    Outlines o = outlines(v);
    for (int b = 0; b < bodies.size(); b++) {
      if (o.shapes[b] instanceof ShapeSpec.Polygon p) {
        int bad = p.notConvexAt();
        if (bad >= 0) {
          int k = firstSlotOf(b);
          throw new ImpossibleBodyException(k, slots.get(k).name(), "the polygon of '" + bodies.get(b).name()
              + "' is no longer strictly convex (at vertex " + bad + ")");
        }
      }
    }
    List<JointSpec> built = place(o, limits(v));
    List<BodySpec> out = new ArrayList<>(bodies.size());
    for (int b = 0; b < bodies.size(); b++) {
      BodySpec f = bodies.get(b);
      out.add(new BodySpec(f.name(), o.shapes[b], o.positions[b], f.angle(), o.densities[b], f.color()));
    }
    double area = BodyPlan.totalArea(out);
    double mass = BodyPlan.totalMass(out);
    double penalty = 0;
    if (hold != null && hold.method() == Morphology.Method.PENALTY) {
      double total = hold.quantity() == Morphology.Quantity.AREA ? area : mass;
      penalty = hold.weight() * Math.abs(total - hold.target()) / hold.target();
    }
    return new BodyPlan(out, built, v, area, mass, penalty);
  }

  /** The factor c on the scalable values that gives back the held total (see the class comment). */
  private double normalisingFactor(double[] v, Morphology.Hold hold) {
    double target = hold.target();
    double t0 = total(scaled(v, 0), hold.quantity());
    double t1 = total(scaled(v, 1), hold.quantity());
    double tm = total(scaled(v, -1), hold.quantity());
    double a0 = t0 - target;
    double a1 = (t1 - tm) / 2;
    double a2 = (t1 + tm) / 2 - t0;
    double c = Double.NaN;
    if (Math.abs(a2) <= 1e-14 * Math.abs(a1)) {
      c = -a0 / a1;
    } else {
      double disc = a1 * a1 - 4 * a2 * a0;
      if (disc >= 0) {
        double q = -0.5 * (a1 + Math.copySign(Math.sqrt(disc), a1));
        double r1 = q / a2;
        double r2 = q != 0 ? a0 / q : Double.NaN;
        c = closestPositive(r1, r2);
      }
    }
    for (int i = 0; i < 3 && c > 0 && Double.isFinite(c); i++) { // Newton on the exact total
      double f = total(scaled(v, c), hold.quantity()) - target;
      double slope = a1 + 2 * a2 * c;
      if (f == 0 || slope == 0) {
        break;
      }
      c -= f / slope;
    }
    if (!(c > 0 && Double.isFinite(c))
        || !(Math.abs(total(scaled(v, c), hold.quantity()) - target) <= 1e-12 * target)) {
      int k = firstScalable();
      throw new ImpossibleBodyException(k, morphology.slots().get(k).name(), "cannot hold the total "
          + hold.quantity().key() + " at " + BodySlot.format(target) + " by rescaling (the fixed parts alone have "
          + BodySlot.format(t0) + ")");
    }
    return c;
  }

  private static double closestPositive(double a, double b) {
    boolean okA = a > 0 && Double.isFinite(a);
    boolean okB = b > 0 && Double.isFinite(b);
    if (okA && okB) {
      return Math.abs(a - 1) <= Math.abs(b - 1) ? a : b;
    }
    return okA ? a : okB ? b : Double.NaN;
  }

  private int firstScalable() {
    for (int k = 0; k < scalable.length; k++) {
      if (scalable[k]) {
        return k;
      }
    }
    return 0;
  }

  private int firstSlotOf(int body) {
    for (int k = 0; k < owner.length; k++) {
      if (!morphology.slots().get(k).kind().ofJoint() && owner[k] == body) {
        return k;
      }
    }
    return 0;
  }

  private double[] scaled(double[] v, double c) {
    double[] s = v.clone();
    for (int k = 0; k < s.length; k++) {
      if (scalable[k]) {
        s[k] *= c;
      }
    }
    return s;
  }

  private double total(double[] v, Morphology.Quantity q) {
    Outlines o = outlines(v);
    double t = 0;
    for (int b = 0; b < bodies.size(); b++) {
      double a = o.shapes[b].area();
      t += q == Morphology.Quantity.AREA ? a : a * o.densities[b];
    }
    return t;
  }

  /** Each body's outline, density and anchor stretch for slot values {@code v} (positions not yet placed). */
  private static final class Outlines {
    final ShapeSpec[] shapes;
    final double[] densities;
    final double[] stretchX;
    final double[] stretchY;
    final Point[] positions;

    Outlines(int n) {
      shapes = new ShapeSpec[n];
      densities = new double[n];
      stretchX = new double[n];
      stretchY = new double[n];
      positions = new Point[n];
    }
  }

  private Outlines outlines(double[] v) {
    List<BodySlot> slots = morphology.slots();
    int nb = bodies.size();
    Outlines o = new Outlines(nb);
    for (int b = 0; b < nb; b++) {
      BodySpec f = bodies.get(b);
      o.densities[b] = f.density();
      o.stretchX[b] = 1;
      o.stretchY[b] = 1;
      o.shapes[b] = f.shape();
    }
    // Collect each body's values (the slots are few; one pass each).
    for (int b = 0; b < nb; b++) {
      BodySpec f = bodies.get(b);
      boolean any = false;
      double length = 0, width = 0, radius = 0, scale = 1, scaleX = 1, scaleY = 1;
      double[] vx = null;
      double[] vy = null;
      if (f.shape() instanceof ShapeSpec.Box box) {
        length = box.width();
        width = box.height();
      } else if (f.shape() instanceof ShapeSpec.Circle circle) {
        radius = circle.radius();
      } else {
        List<Point> pts = ((ShapeSpec.Polygon) f.shape()).vertices();
        vx = new double[pts.size()];
        vy = new double[pts.size()];
        for (int i = 0; i < pts.size(); i++) {
          vx[i] = pts.get(i).x();
          vy[i] = pts.get(i).y();
        }
      }
      for (int k = 0; k < slots.size(); k++) {
        BodySlot s = slots.get(k);
        if (s.kind().ofJoint() || owner[k] != b) {
          continue;
        }
        any = true;
        double x = v[k];
        switch (s.kind()) {
          case LENGTH -> length = x;
          case WIDTH -> width = x;
          case RADIUS -> radius = x;
          case SCALE -> scale = x;
          case SCALE_X -> scaleX = x;
          case SCALE_Y -> scaleY = x;
          case VERTEX_X -> {
            vx[s.vertex()] = x;
            if (s.mirror() >= 0) {
              vx[s.mirror()] = x;
            }
          }
          case VERTEX_Y -> {
            vy[s.vertex()] = x;
            if (s.mirror() >= 0 && s.mirror() != s.vertex()) {
              vy[s.mirror()] = -x;
            }
          }
          case DENSITY -> o.densities[b] = x;
          default -> throw new IllegalStateException(s.kind().toString());
        }
      }
      if (!any) {
        continue;
      }
      if (f.shape() instanceof ShapeSpec.Box box) {
        o.shapes[b] = new ShapeSpec.Box(length, width);
        o.stretchX[b] = length / box.width();
        o.stretchY[b] = width / box.height();
      } else if (f.shape() instanceof ShapeSpec.Circle circle) {
        o.shapes[b] = new ShapeSpec.Circle(radius);
        o.stretchX[b] = radius / circle.radius();
        o.stretchY[b] = o.stretchX[b];
      } else {
        double kx = scale * scaleX;
        double ky = scale * scaleY;
        List<Point> pts = new ArrayList<>(vx.length);
        for (int i = 0; i < vx.length; i++) {
          pts.add(new Point(vx[i] * kx, vy[i] * ky));
        }
        o.shapes[b] = new ShapeSpec.Polygon(pts);
        o.stretchX[b] = kx;
        o.stretchY[b] = ky;
      }
    }
    return o;
  }

  /** Each joint's {lower, upper} after the limit slots (null where the file has no limits). */
  private double[][] limits(double[] v) {
    List<BodySlot> slots = morphology.slots();
    double[][] lim = new double[joints.size()][];
    for (int j = 0; j < joints.size(); j++) {
      JointSpec f = joints.get(j);
      lim[j] = f.limited() ? new double[] {f.lower(), f.upper()} : null;
    }
    for (int k = 0; k < slots.size(); k++) {
      BodySlot s = slots.get(k);
      if (!s.kind().ofJoint()) {
        continue;
      }
      double[] l = lim[owner[k]];
      switch (s.kind()) {
        case LIMIT -> {
          l[0] = -v[k];
          l[1] = v[k];
        }
        case LOWER -> l[0] = v[k];
        case UPPER -> l[1] = v[k];
        default -> throw new IllegalStateException(s.kind().toString());
      }
    }
    for (int k = 0; k < slots.size(); k++) {
      BodySlot s = slots.get(k);
      if (s.kind().ofJoint() && lim[owner[k]][0] > lim[owner[k]][1]) {
        throw new ImpossibleBodyException(k, s.name(), "the lower limit " + BodySlot.format(lim[owner[k]][0])
            + " of joint '" + s.owner() + "' is above its upper limit " + BodySlot.format(lim[owner[k]][1]));
      }
    }
    return lim;
  }

  /**
   * Places every body from the root outwards along the joints (each child where its stretched anchor meets its
   * parent's), fills {@code o.positions} and returns the joints with their new anchors and limits. A body no joint
   * path connects to the root keeps its file position and places its own component.
   */
  private List<JointSpec> place(Outlines o, double[][] limits) {
    int nb = bodies.size();
    int nj = joints.size();
    Point[] pos = o.positions;
    Point[] anchors = new Point[nj];
    int[] parent = new int[nj];
    int[] child = new int[nj];
    for (int j = 0; j < nj; j++) {
      parent[j] = bodyIndex(bodies, joints.get(j).parent());
      child[j] = bodyIndex(bodies, joints.get(j).child());
    }
    pos[root] = bodies.get(root).position();
    int placed = 1;
    while (true) {
      boolean progress = true;
      while (progress) {
        progress = false;
        for (int j = 0; j < nj; j++) {
          if (anchors[j] != null) {
            continue;
          }
          int p = parent[j];
          int c = child[j];
          if (pos[p] == null && pos[c] == null) {
            continue;
          }
          int from = pos[p] != null ? p : c;
          int to = from == p ? c : p;
          Point anchor = worldAnchor(j, from, o);
          anchors[j] = anchor;
          if (pos[to] == null) {
            Point local = stretchedLocal(j, to, o);
            pos[to] = anchor.plus(rotate(local, bodies.get(to).angle(), -1));
            placed++;
          } else {
            Point other = worldAnchor(j, to, o);
            if (Math.hypot(other.x() - anchor.x(), other.y() - anchor.y()) > 1e-9) {
              int k = firstSlotOf(to);
              throw new ImpossibleBodyException(k, morphology.slots().get(k).name(), "joint '"
                  + joints.get(j).name() + "' closes a loop of bodies that these sizes cannot close");
            }
          }
          progress = true;
        }
      }
      if (placed == nb) {
        break;
      }
      for (int b = 0; b < nb; b++) { // a component the root does not reach keeps its file position
        if (pos[b] == null) {
          pos[b] = bodies.get(b).position();
          placed++;
          break;
        }
      }
    }
    List<JointSpec> out = new ArrayList<>(nj);
    for (int j = 0; j < nj; j++) {
      JointSpec f = joints.get(j);
      Point a = anchors[j] != null ? anchors[j] : f.anchor();
      double[] l = limits[j];
      out.add(new JointSpec(f.name(), f.parent(), f.child(), a, l == null ? null : l[0], l == null ? null : l[1],
          f.copies()));
    }
    return out;
  }

  /** Joint {@code j}'s anchor in the build frame as body {@code b} (already placed) carries it. */
  private Point worldAnchor(int j, int b, Outlines o) {
    return o.positions[b].plus(rotate(stretchedLocal(j, b, o), bodies.get(b).angle(), 1));
  }

  /** Joint {@code j}'s anchor in body {@code b}'s frame, stretched with the body's outline. */
  private Point stretchedLocal(int j, int b, Outlines o) {
    BodySpec f = bodies.get(b);
    Point a = joints.get(j).anchor();
    Point local = rotate(new Point(a.x() - f.position().x(), a.y() - f.position().y()), -f.angle(), 1);
    return new Point(local.x() * o.stretchX[b], local.y() * o.stretchY[b]);
  }

  /** {@code sign * R(angle) p} (no rounding at all for the usual angle 0). */
  private static Point rotate(Point p, double angle, double sign) {
    if (angle == 0) {
      return sign == 1 ? p : new Point(-p.x(), -p.y());
    }
    double c = StrictMath.cos(angle);
    double s = StrictMath.sin(angle);
    return new Point(sign * (c * p.x() - s * p.y()), sign * (s * p.x() + c * p.y()));
  }

  static int bodyIndex(List<BodySpec> bodies, String name) {
    int i = BodyPlan.indexOf(bodies, name);
    if (i < 0) {
      throw new IllegalArgumentException("no body '" + name + "'");
    }
    return i;
  }

  static int jointIndex(List<JointSpec> joints, String name) {
    for (int i = 0; i < joints.size(); i++) {
      if (joints.get(i).name().equals(name)) {
        return i;
      }
    }
    throw new IllegalArgumentException("no joint '" + name + "'");
  }
}
