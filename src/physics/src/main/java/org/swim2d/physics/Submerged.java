package org.swim2d.physics;

/**
 * The geometry of the wet part of a shape under a horizontal water line {@code y = surface} (fluid below): the
 * submerged outline, its area and centroid (paper eq. 1, figure 2). Pure functions on caller-provided arrays, no
 * JBox2D and no allocation, so the fluid can call them every step.
 *
 * <p>The wet outline is written as a <em>chain</em>: points whose consecutive segments are exactly the submerged
 * edges, the ones that feel drag (eq. 2). For a shape cut by the surface the chain runs counter-clockwise from the
 * point where the outline dives into the fluid to the point where it leaves, so closing the chain (last point back
 * to the first) is the water-line chord, which is not an edge. For a wholly wet shape the chain is the whole outline
 * with its first point repeated at the end, so every outline edge is a segment. Either way the chain, read as a
 * polygon, is the submerged region.
 */
final class Submerged {

  /** A point is wet when {@code y < surface - WET_EPSILON}: the original's float epsilon on signed depth. */
  public static final double WET_EPSILON = Math.ulp(1.0f);

  /** Chords that stand in for a circle's submerged arc when drag is sampled. */
  public static final int CIRCLE_CHORDS = 16;

  private Submerged() {}

  /** Whether height {@code y} is below the surface by more than {@link #WET_EPSILON}. */
  public static boolean isWet(double y, double surface) {
    return y - surface < -WET_EPSILON;
  }

  /**
   * Clips a convex counter-clockwise polygon to the fluid and writes its wet chain (see the class comment).
   * Crossing points are found by linear interpolation of the vertices' signed depths, as the original does.
   * The vertices {@code (x[i], y[i])}, {@code i < n}, must form a convex counter-clockwise polygon (JBox2D's are);
   * {@code chainX} and {@code chainY} need room for {@code n + 1} points.
   *
   * @return number of chain points: 0 when dry, {@code n + 1} when wholly wet, else wet vertices + 2
   */
  public static int clipPolygon(double[] x, double[] y, int n, double surface, double[] chainX, double[] chainY) {
    int wet = 0;
    int into = -1; // edge (into, into + 1) dives into the fluid
    int out = -1; // edge (out, out + 1) leaves it
    for (int i = 0; i < n; i++) {
      int j = i + 1 == n ? 0 : i + 1;
      boolean wetI = isWet(y[i], surface);
      boolean wetJ = isWet(y[j], surface);
      if (wetI) {
        wet++;
      }
      if (!wetI && wetJ) {
        into = i;
      } else if (wetI && !wetJ) {
        out = i;
      }
    }
    if (wet == 0) {
      return 0;
    }
    if (wet == n) {
      System.arraycopy(x, 0, chainX, 0, n);
      System.arraycopy(y, 0, chainY, 0, n);
      chainX[n] = x[0];
      chainY[n] = y[0];
      return n + 1;
    }
    int m = 0;
    m = crossing(x, y, n, into, surface, chainX, chainY, m);
    for (int i = into + 1 == n ? 0 : into + 1; ; i = i + 1 == n ? 0 : i + 1) {
      chainX[m] = x[i];
      chainY[m] = y[i];
      m++;
      if (i == out) {
        break;
      }
    }
    return crossing(x, y, n, out, surface, chainX, chainY, m);
  }

  /** Writes the surface crossing on edge (a, a + 1) at chain index m; returns m + 1. */
  private static int crossing(double[] x, double[] y, int n, int a, double surface,
                              double[] chainX, double[] chainY, int m) {
    int b = a + 1 == n ? 0 : a + 1;
    double depthA = y[a] - surface;
    double depthB = y[b] - surface;
    double lambda = -depthA / (depthB - depthA);
    chainX[m] = x[a] + lambda * (x[b] - x[a]);
    chainY[m] = y[a] + lambda * (y[b] - y[a]);
    return m + 1;
  }

  /** Whether a chain returns to its first point, i.e. the shape is wholly wet and the last point is a repeat. */
  public static boolean isClosed(double[] chainX, double[] chainY, int m) {
    return m > 1 && chainX[m - 1] == chainX[0] && chainY[m - 1] == chainY[0];
  }

  /**
   * Area and centroid of the polygon through {@code m} points (closed implicitly), as a triangle fan from the
   * first point (the original's tessellation, paper figure 2). Counter-clockwise gives a positive area.
   *
   * @param centroid output: {@code centroid[0], centroid[1]}; the first point when the area is 0
   * @return the signed area
   */
  public static double areaAndCentroid(double[] x, double[] y, int m, double[] centroid) {
    double x0 = m > 0 ? x[0] : 0;
    double y0 = m > 0 ? y[0] : 0;
    double twiceArea = 0;
    double sx = 0;
    double sy = 0;
    for (int i = 1; i + 1 < m; i++) {
      double ax = x[i] - x0;
      double ay = y[i] - y0;
      double bx = x[i + 1] - x0;
      double by = y[i + 1] - y0;
      double cross = ax * by - ay * bx;
      twiceArea += cross;
      sx += cross * (ax + bx);
      sy += cross * (ay + by);
    }
    if (twiceArea == 0) {
      centroid[0] = x0;
      centroid[1] = y0;
      return 0;
    }
    // Triangle (0, a, b) has centroid (a + b) / 3 relative to the first point and area cross / 2.
    centroid[0] = x0 + sx / (3 * twiceArea);
    centroid[1] = y0 + sy / (3 * twiceArea);
    return twiceArea / 2;
  }

  /**
   * Area of the part of a circle of radius r below a line at height h above its centre: the circular segment
   * r^2 acos(-h/r) + h sqrt(r^2 - h^2); h is clamped to [-r, r].
   */
  public static double circleWetArea(double r, double h) {
    double c = clamp(h, r);
    return r * r * StrictMath.acos(-c / r) + c * Math.sqrt((r - c) * (r + c));
  }

  /**
   * Height above the circle's centre (never positive) of the centroid of that wet part: the dry cap's first moment
   * (2/3)(r^2 - h^2)^(3/2) balances the wet part's, so y = -(2/3)(r^2 - h^2)^(3/2) / A_wet.
   */
  public static double circleWetCentroidY(double r, double h) {
    double c = clamp(h, r);
    double area = circleWetArea(r, c);
    if (area <= 0) {
      return -r;
    }
    double halfChord = Math.sqrt((r - c) * (r + c));
    return -2.0 / 3.0 * halfChord * halfChord * halfChord / area;
  }

  /**
   * Writes the wet chain of a circle: its submerged arc split into {@code chords} equal chords, counter-clockwise
   * from the left water-line crossing to the right one; a wholly wet circle is the closed {@code chords}-gon
   * starting at the top. The circle is wet when its lowest point is, wholly wet when its highest point is.
   * {@code chainX} and {@code chainY} need room for {@code chords + 1} points.
   *
   * @return number of chain points: 0 when dry, else {@code chords + 1}
   */
  public static int clipCircle(double cx, double cy, double r, double surface, int chords,
                               double[] chainX, double[] chainY) {
    if (!isWet(cy - r, surface)) {
      return 0;
    }
    if (isWet(cy + r, surface)) {
      double step = 2 * Math.PI / chords;
      for (int k = 0; k < chords; k++) {
        double angle = Math.PI / 2 + k * step;
        chainX[k] = cx + r * StrictMath.cos(angle);
        chainY[k] = cy + r * StrictMath.sin(angle);
      }
      chainX[chords] = chainX[0];
      chainY[chords] = chainY[0];
      return chords + 1;
    }
    double h = clamp(surface - cy, r);
    double half = StrictMath.asin(h / r); // the arc runs from pi - half to 2 pi + half
    double start = Math.PI - half;
    double step = (Math.PI + 2 * half) / chords;
    double halfChord = Math.sqrt((r - h) * (r + h));
    chainX[0] = cx - halfChord;
    chainY[0] = surface;
    for (int k = 1; k < chords; k++) {
      double angle = start + k * step;
      chainX[k] = cx + r * StrictMath.cos(angle);
      chainY[k] = cy + r * StrictMath.sin(angle);
    }
    chainX[chords] = cx + halfChord;
    chainY[chords] = surface;
    return chords + 1;
  }

  private static double clamp(double h, double r) {
    return Math.max(-r, Math.min(r, h));
  }
}
