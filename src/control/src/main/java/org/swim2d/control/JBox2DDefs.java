package org.swim2d.control;

import java.util.List;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.joints.RevoluteJointDef;
import org.swim2d.control.spec.BodySpec;
import org.swim2d.control.spec.JointSpec;
import org.swim2d.control.spec.Point;
import org.swim2d.control.spec.ShapeSpec;

/**
 * A character file's bodies, shapes and joints as the JBox2D definitions they build, shared by {@link Swimmer} and
 * the benchmarks' bare world so both build exactly the same world. {@code dx, dy} move the build frame into the
 * world (the root on the water line).
 */
public final class JBox2DDefs {
  private JBox2DDefs() {}

  /** A dynamic body at the spec's position and build angle. */
  public static BodyDef body(BodySpec b, double dx, double dy) {
    BodyDef def = new BodyDef();
    def.type = BodyType.DYNAMIC;
    def.position.set((float) (b.position().x() + dx), (float) (b.position().y() + dy));
    def.angle = (float) b.angle();
    return def;
  }

  /**
   * The revolute joint between {@code parent} and {@code child}. JBox2D 2.2.1.1 sets referenceAngle = angle(B) -
   * angle(A), so q = 0 in the build pose (correction 11).
   */
  public static RevoluteJointDef revolute(JointSpec j, Body parent, Body child, double dx, double dy) {
    RevoluteJointDef def = new RevoluteJointDef();
    Vec2 anchor = new Vec2((float) (j.anchor().x() + dx), (float) (j.anchor().y() + dy));
    def.initialize(parent, child, anchor);
    def.collideConnected = false;
    if (j.limited()) {
      def.enableLimit = true;
      def.lowerAngle = (float) (double) j.lower();
      def.upperAngle = (float) (double) j.upper();
    }
    return def;
  }

  /** The shape (boxes as JBox2D's own boxes, so the vertex order matches). */
  public static Shape shape(ShapeSpec s) {
    if (s instanceof ShapeSpec.Box b) {
      PolygonShape p = new PolygonShape();
      p.setAsBox((float) (b.width() / 2), (float) (b.height() / 2));
      return p;
    }
    if (s instanceof ShapeSpec.Circle c) {
      CircleShape circle = new CircleShape();
      circle.m_radius = (float) c.radius();
      return circle;
    }
    List<Point> v = ((ShapeSpec.Polygon) s).vertices();
    Vec2[] verts = new Vec2[v.size()];
    for (int i = 0; i < verts.length; i++) {
      verts[i] = new Vec2((float) v.get(i).x(), (float) v.get(i).y());
    }
    PolygonShape p = new PolygonShape();
    p.set(verts, verts.length);
    return p;
  }
}
