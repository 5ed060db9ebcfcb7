package org.swim2d.control;

import java.util.List;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.common.Vec2;
import org.swim2d.control.spec.Point;
import org.swim2d.control.spec.ShapeSpec;

/** A character file's shape as the JBox2D shape it builds (boxes as JBox2D's own boxes, so vertex order matches). */
public final class JBox2DShapes {
  private JBox2DShapes() {}

  public static Shape of(ShapeSpec s) {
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
