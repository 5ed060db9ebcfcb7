package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class SubmergedTest {
  // Triangle (0,0), (2,0), (0,2): area 2, centroid (2/3, 2/3).
  private static final double[] TX = {0, 2, 0};
  private static final double[] TY = {0, 0, 2};

  private final double[] chainX = new double[Submerged.CIRCLE_CHORDS + 1];
  private final double[] chainY = new double[Submerged.CIRCLE_CHORDS + 1];
  private final double[] centroid = new double[2];

  @ParameterizedTest(name = "surface {0}: area {1}, centroid ({2}, {3}), {4} chain points")
  @CsvSource({
      // above the water: dry
      "-0.5, 0,     0,        0,        0",
      "0,    0,     0,        0,        0",
      // half-way up: the trapezoid below y = 1 has area 2 - 1/2 = 1.5
      "1,    1.5,   0.7777777777777778, 0.4444444444444444, 4",
      // wholly wet: the whole triangle, chain closed by repeating its first vertex
      "2.5,  2,     0.6666666666666666, 0.6666666666666666, 4",
  })
  void triangleTable(double surface, double area, double cx, double cy, int chain) {
    int m = Submerged.clipPolygon(TX, TY, 3, surface, chainX, chainY);
    assertEquals(chain, m);
    assertEquals(area, Submerged.areaAndCentroid(chainX, chainY, m, centroid), 1e-15);
    if (area > 0) {
      assertEquals(cx, centroid[0], 1e-15);
      assertEquals(cy, centroid[1], 1e-15);
    }
  }

  @Test
  void cutChainRunsFromEntryToExitAndLeavesOutTheWaterLine() {
    int m = Submerged.clipPolygon(TX, TY, 3, 1, chainX, chainY);
    // Enters on edge (0,2)->(0,0) at (0,1), wet vertices (0,0), (2,0), leaves on edge (2,0)->(0,2) at (1,1).
    assertArrayEquals(new double[] {0, 0, 2, 1}, java.util.Arrays.copyOf(chainX, m), 1e-15);
    assertArrayEquals(new double[] {1, 0, 0, 1}, java.util.Arrays.copyOf(chainY, m), 1e-15);
    assertFalse(Submerged.isClosed(chainX, chainY, m));
  }

  @Test
  void wetChainIsTheWholeOutlineClosed() {
    int m = Submerged.clipPolygon(TX, TY, 3, 5, chainX, chainY);
    assertEquals(4, m);
    assertTrue(Submerged.isClosed(chainX, chainY, m));
  }

  @Test
  void vertexOnTheSurfaceWithinEpsilonIsDry() {
    assertFalse(Submerged.isWet(10 - 1e-7, 10)); // depth -1e-7 > -1.19e-7
    assertTrue(Submerged.isWet(10 - 1.2e-7, 10));
    assertEquals(1.1920928955078125e-7, Submerged.WET_EPSILON);
  }

  /**
   * The wet part of a circle is a segment of height k = r + h; with central angle theta = 2 acos(-h / r) it has
   * area r^2 (theta - sin theta) / 2 and its centroid 4 r sin^3(theta/2) / (3 (theta - sin theta)) below the centre.
   */
  @ParameterizedTest(name = "wet height {0} r")
  @ValueSource(doubles = {0.001, 0.01, 0.25, 0.5, 1, 1.3, 1.5, 1.9, 1.99, 1.999})
  void circleSegmentMatchesTheCentralAngleFormula(double wetHeightInRadii) {
    double r = 0.7;
    double h = (wetHeightInRadii - 1) * r; // surface height above the centre
    double theta = 2 * Math.acos(-h / r);
    double area = r * r * (theta - Math.sin(theta)) / 2;
    double below = 4 * r * Math.pow(Math.sin(theta / 2), 3) / (3 * (theta - Math.sin(theta)));
    // Both forms lose digits to cancellation in thin segments, about 1e-16 / (k / r) relative.
    double conditioning = 1 / Math.min(wetHeightInRadii, 2 - wetHeightInRadii);
    assertEquals(area, Submerged.circleWetArea(r, h), 1e-14 * r * r * conditioning);
    assertEquals(-below, Submerged.circleWetCentroidY(r, h), 1e-13 * r * conditioning);
  }

  @Test
  void circleLimits() {
    assertEquals(0, Submerged.circleWetArea(1, -1));
    assertEquals(Math.PI, Submerged.circleWetArea(1, 1), 1e-15);
    assertEquals(Math.PI, Submerged.circleWetArea(1, 7), 1e-15);
    assertEquals(Math.PI / 2, Submerged.circleWetArea(1, 0), 1e-15);
    assertEquals(-4 / (3 * Math.PI), Submerged.circleWetCentroidY(1, 0), 1e-15);
    assertEquals(0, Submerged.circleWetCentroidY(1, 1), 1e-15);
  }

  @ParameterizedTest
  @ValueSource(doubles = {-0.9, -0.3, 0, 0.4, 0.95})
  void circleArcChainLiesOnTheCircleBelowTheSurface(double h) {
    double cx = 1.5;
    double cy = -2;
    double r = 0.5;
    double surface = cy + h * r;
    int m = Submerged.clipCircle(cx, cy, r, surface, 16, chainX, chainY);
    assertEquals(17, m);
    assertFalse(Submerged.isClosed(chainX, chainY, m));
    assertEquals(surface, chainY[0]);
    assertEquals(surface, chainY[16]);
    assertTrue(chainX[0] < chainX[16], "counter-clockwise: enters on the left, leaves on the right");
    for (int k = 0; k < m; k++) {
      assertEquals(r, Math.hypot(chainX[k] - cx, chainY[k] - cy), 1e-15);
      assertTrue(chainY[k] <= surface + 1e-15);
    }
    // The 16-chord polygon approaches the exact segment area from below.
    double polygonArea = Submerged.areaAndCentroid(chainX, chainY, m, centroid);
    double exact = Submerged.circleWetArea(r, h * r);
    assertTrue(polygonArea < exact && polygonArea > 0.97 * exact, polygonArea + " vs " + exact);
  }

  @Test
  void circleDryAndWhollyWet() {
    assertEquals(0, Submerged.clipCircle(0, 0, 1, -1, 16, chainX, chainY));
    int m = Submerged.clipCircle(0, 0, 1, 1.001, 16, chainX, chainY);
    assertEquals(17, m);
    assertTrue(Submerged.isClosed(chainX, chainY, m));
    assertEquals(1, chainY[0], 1e-15); // starts at the top
  }
}
