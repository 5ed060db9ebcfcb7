package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/** Polygon clipping against an independent Sutherland-Hodgman clip, on random convex polygons. */
class SubmergedPropertiesTest {

  /** A convex CCW polygon: 3..8 points on a circle at sorted angles, rotated, with a water line across it. */
  record Case(double[] x, double[] y, double radius, double surface) {
    int n() {
      return x.length;
    }

    @Override
    public String toString() {
      return "x=" + Arrays.toString(x) + " y=" + Arrays.toString(y) + " surface=" + surface;
    }
  }

  @Provide
  Arbitrary<Case> cases() {
    Arbitrary<double[]> angles = Arbitraries.integers().between(3, 8).flatMap(n ->
        Arbitraries.doubles().between(0, 6.283185).ofScale(9).array(double[].class).ofSize(n))
        .map(a -> {
          double[] sorted = a.clone();
          Arrays.sort(sorted);
          return sorted;
        })
        .filter(SubmergedPropertiesTest::wellSeparated);
    return Combinators.combine(
        angles,
        Arbitraries.doubles().between(0.05, 5).ofScale(9), // radius
        Arbitraries.doubles().between(-20, 20).ofScale(9), // centre x
        Arbitraries.doubles().between(-20, 20).ofScale(9), // centre y
        Arbitraries.doubles().between(-3.141592, 3.141592).ofScale(9), // rotation
        Arbitraries.doubles().between(-1.2, 1.2).ofScale(9) // surface relative to the centre, in radii
    ).as((a, r, cx, cy, rotation, s) -> {
      int n = a.length;
      double[] x = new double[n];
      double[] y = new double[n];
      for (int i = 0; i < n; i++) {
        x[i] = cx + r * Math.cos(a[i] + rotation);
        y[i] = cy + r * Math.sin(a[i] + rotation);
      }
      return new Case(x, y, r, cy + s * r);
    });
  }

  /** Angles at least 0.02 rad apart (also across 2 pi), so the polygon is strictly convex. */
  private static boolean wellSeparated(double[] a) {
    for (int i = 0; i < a.length; i++) {
      double next = i + 1 < a.length ? a[i + 1] : a[0] + 2 * Math.PI;
      if (next - a[i] < 0.02) {
        return false;
      }
    }
    return true;
  }

  @Property(tries = 2000)
  void wetPlusDryIsWhole(@ForAll("cases") Case c) {
    double whole = exactArea(c.x(), c.y(), c.n());
    double wet = wetArea(c.x(), c.y(), c.n(), c.surface());
    // The dry part is the wet part of the polygon mirrored in the water line (reversed to stay CCW).
    double[] mx = new double[c.n()];
    double[] my = new double[c.n()];
    for (int i = 0; i < c.n(); i++) {
      mx[i] = c.x()[c.n() - 1 - i];
      my[i] = 2 * c.surface() - c.y()[c.n() - 1 - i];
    }
    double dry = wetArea(mx, my, c.n(), c.surface());
    // A vertex within WET_EPSILON of the surface is dry on both sides, so a band of that half-width (at most
    // 2 r long) may be lost.
    double band = 2 * Submerged.WET_EPSILON * 2 * c.radius();
    assertEquals(whole, wet + dry, 1e-9 * c.radius() * c.radius() + band);
  }

  @Property(tries = 2000)
  void areaAndCentroidMatchSutherlandHodgman(@ForAll("cases") Case c) {
    double[] chainX = new double[c.n() + 1];
    double[] chainY = new double[c.n() + 1];
    double[] centroid = new double[2];
    int m = Submerged.clipPolygon(c.x(), c.y(), c.n(), c.surface(), chainX, chainY);
    double area = Submerged.areaAndCentroid(chainX, chainY, m, centroid);

    double[][] clipped = sutherlandHodgman(c.x(), c.y(), c.surface());
    double[] expected = shoelace(clipped[0], clipped[1]);
    double r = c.radius();
    assertEquals(expected[0], area, 1e-9 * r * r);
    if (expected[0] > 1e-6 * r * r) {
      assertEquals(expected[1], centroid[0], 1e-7 * r);
      assertEquals(expected[2], centroid[1], 1e-7 * r);
    }
  }

  @Property(tries = 2000)
  void chainIsBelowTheSurfaceAndItsSegmentsAreTheWetOutlineWithoutTheWaterLine(@ForAll("cases") Case c) {
    double[] chainX = new double[c.n() + 1];
    double[] chainY = new double[c.n() + 1];
    int m = Submerged.clipPolygon(c.x(), c.y(), c.n(), c.surface(), chainX, chainY);
    double[][] clipped = sutherlandHodgman(c.x(), c.y(), c.surface());
    double wetPerimeter = perimeter(clipped[0], clipped[1]);
    double segments = 0;
    for (int i = 0; i + 1 < m; i++) {
      segments += Math.hypot(chainX[i + 1] - chainX[i], chainY[i + 1] - chainY[i]);
      assertTrue(chainY[i] <= c.surface() + 1e-12 * c.radius());
    }
    double waterLine = m == 0 ? 0 : Math.hypot(chainX[0] - chainX[m - 1], chainY[0] - chainY[m - 1]);
    assertEquals(wetPerimeter, segments + waterLine, 1e-9 * c.radius());
  }

  private static double wetArea(double[] x, double[] y, int n, double surface) {
    double[] chainX = new double[n + 1];
    double[] chainY = new double[n + 1];
    int m = Submerged.clipPolygon(x, y, n, surface, chainX, chainY);
    return Submerged.areaAndCentroid(chainX, chainY, m, new double[2]);
  }

  // ---- Independent reference: Sutherland-Hodgman against the half-plane, shoelace area and centroid ----

  /** Keeps the part of the polygon with wet vertices (same wetness rule as the model), crossing at y = surface. */
  private static double[][] sutherlandHodgman(double[] x, double[] y, double surface) {
    int n = x.length;
    double[] ox = new double[2 * n];
    double[] oy = new double[2 * n];
    int k = 0;
    for (int i = 0; i < n; i++) {
      int j = (i + 1) % n;
      boolean inP = y[i] < surface - Submerged.WET_EPSILON;
      boolean inQ = y[j] < surface - Submerged.WET_EPSILON;
      if (inP != inQ) {
        double t = (surface - y[i]) / (y[j] - y[i]);
        ox[k] = x[i] + t * (x[j] - x[i]);
        oy[k] = y[i] + t * (y[j] - y[i]);
        k++;
      }
      if (inQ) {
        ox[k] = x[j];
        oy[k] = y[j];
        k++;
      }
    }
    return new double[][] {Arrays.copyOf(ox, k), Arrays.copyOf(oy, k)};
  }

  /**
   * {area, centroid x, centroid y} by the shoelace formula, about the first vertex (about the origin, thin
   * slivers far from it would lose their centroid to cancellation).
   */
  private static double[] shoelace(double[] x, double[] y) {
    int n = x.length;
    if (n == 0) {
      return new double[] {0, 0, 0};
    }
    double a = 0;
    double cx = 0;
    double cy = 0;
    for (int i = 0; i < n; i++) {
      int j = (i + 1) % n;
      double xi = x[i] - x[0];
      double yi = y[i] - y[0];
      double xj = x[j] - x[0];
      double yj = y[j] - y[0];
      double cross = xi * yj - xj * yi;
      a += cross;
      cx += (xi + xj) * cross;
      cy += (yi + yj) * cross;
    }
    if (a == 0) {
      return new double[] {0, x[0], y[0]};
    }
    return new double[] {a / 2, x[0] + cx / (3 * a), y[0] + cy / (3 * a)};
  }

  private static double exactArea(double[] x, double[] y, int n) {
    return shoelace(Arrays.copyOf(x, n), Arrays.copyOf(y, n))[0];
  }

  private static double perimeter(double[] x, double[] y) {
    double p = 0;
    for (int i = 0; i < x.length; i++) {
      int j = (i + 1) % x.length;
      p += Math.hypot(x[j] - x[i], y[j] - y[i]);
    }
    return p;
  }
}
