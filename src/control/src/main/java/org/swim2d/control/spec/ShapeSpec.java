package org.swim2d.control.spec;

import java.util.List;

/** A body's outline in its own frame, centred on the body origin. */
public sealed interface ShapeSpec {
  /** JBox2D's limit on polygon vertices. */
  int MAX_VERTICES = 8;

  double area();

  /** A width x height rectangle centred on the origin (every body of the paper's characters). */
  record Box(double width, double height) implements ShapeSpec {
    @Override
    public double area() {
      return width * height;
    }
  }

  /** A convex polygon, counter-clockwise, at most 8 vertices. */
  record Polygon(List<Point> vertices) implements ShapeSpec {
    public Polygon {
      vertices = List.copyOf(vertices);
    }

    @Override
    public double area() {
      double a = 0;
      for (int i = 0; i < vertices.size(); i++) {
        Point p = vertices.get(i);
        Point q = vertices.get((i + 1) % vertices.size());
        a += p.x() * q.y() - q.x() * p.y();
      }
      return a / 2;
    }

    /**
     * The first vertex at which the outline does not turn strictly left (counter-clockwise and strictly convex, as
     * JBox2D needs), or -1 if there is none.
     */
    public int notConvexAt() {
      int n = vertices.size();
      for (int i = 0; i < n; i++) {
        Point a = vertices.get(i);
        Point b = vertices.get((i + 1) % n);
        Point c = vertices.get((i + 2) % n);
        double cross = (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
        if (cross <= 1e-12) {
          return (i + 1) % n;
        }
      }
      return -1;
    }
  }

  /** A disc of the given radius. */
  record Circle(double radius) implements ShapeSpec {
    @Override
    public double area() {
      return Math.PI * radius * radius;
    }
  }
}
