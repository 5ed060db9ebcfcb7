package org.swim2d.optimize.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.knowm.xchart.style.XYStyler;

/** The axes of the cost charts: round evaluation ticks, a log cost axis only where costs fall by a factor. */
class ChartAxesTest {
  @Test
  void evaluationsRunFromZeroToARoundNumber() {
    XYStyler s = new XYStyler();
    ChartAxes.evaluations(s, 226); // a paddle run of 25 generations
    assertEquals(0.0, s.getXAxisMin());
    assertEquals(250.0, s.getXAxisMax());
    ChartAxes.evaluations(s, 1801);
    assertEquals(2000.0, s.getXAxisMax());
    ChartAxes.evaluations(s, 14);
    assertEquals(15.0, s.getXAxisMax());
    assertEquals(1.0, ChartAxes.roundStep(0.7));
    assertEquals(200.0, ChartAxes.roundStep(145));
    assertEquals(50.0, ChartAxes.roundStep(50));
  }

  @Test
  void aCostAxisIsLogarithmicOnlyWhenCostsFallByAFactor() {
    XYStyler flat = new XYStyler();
    assertFalse(ChartAxes.cost(flat, 175, 300));
    assertFalse(flat.isYAxisLogarithmic());
    assertFalse(ChartAxes.cost(flat, -1, 300), "a cost at or below 0 has no log axis");
    assertEquals("360000", flat.getYAxisTickLabelsFormattingFunction().apply(360000.0)); // not 3.6E5
    assertEquals("2.5", ChartAxes.plain(2.5));
    assertEquals("0", ChartAxes.plain(0));
    assertEquals("1.5e7", ChartAxes.plain(1.5e7));
    assertEquals("-2e-5", ChartAxes.plain(-2e-5));

    XYStyler paddle = new XYStyler();
    assertTrue(ChartAxes.cost(paddle, 800, 7900)); // today's paddle run: one decade, labelled at 800, 900, 1000, ...
    assertFalse(paddle.isYAxisLogarithmicDecadeOnly());
    assertEquals("800", paddle.getYAxisTickLabelsFormattingFunction().apply(800.0));

    XYStyler tadpole = new XYStyler();
    assertTrue(ChartAxes.cost(tadpole, 9.5e-6, 4.9));
    assertTrue(tadpole.isYAxisLogarithmicDecadeOnly());
    assertEquals(1e-6, tadpole.getYAxisMin(), 1e-20);
    assertEquals(10.0, tadpole.getYAxisMax(), 1e-12);
    assertEquals("1e-6", ChartAxes.decade(1e-6));
    assertEquals("0.001", ChartAxes.decade(1.0000000000000002e-3));
    assertEquals("10000", ChartAxes.decade(1e4));
    assertEquals("1e6", ChartAxes.decade(1e6));
  }
}
