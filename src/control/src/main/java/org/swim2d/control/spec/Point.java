package org.swim2d.control.spec;

/** A point or vector in metres, in the character's build frame (y up, swimming towards +x). */
public record Point(double x, double y) {
  public static final Point ORIGIN = new Point(0, 0);

  public Point plus(Point o) {
    return new Point(x + o.x, y + o.y);
  }
}
