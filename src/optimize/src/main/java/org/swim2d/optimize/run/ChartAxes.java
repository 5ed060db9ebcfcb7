package org.swim2d.optimize.run;

import org.knowm.xchart.style.AxesChartStyler;
import org.swim2d.optimize.io.Numbers;

/**
 * Axes a reader can read at a glance, for every chart of costs and evaluations (convergence.png, the sweep
 * figures, the results document): evaluations from 0 to a round number with round ticks, and a cost axis that is
 * logarithmic only when the costs span a factor of 3 or more, then from decade to decade with every decade labelled.
 * XChart left alone labels a log axis only at the decades inside the data (one label, "1000", for a paddle
 * run) and starts an evaluation axis at the first data point (ticks at 1, 145, 289, ...).
 */
public final class ChartAxes {
  /** Costs spanning at least this factor get a log axis (a paddle falls from 7900 to 800: one decade, just). */
  static final double SPAN = 3;

  private ChartAxes() {}

  /** The x axis counts evaluations up to {@code max}: from 0 to the next round number, integer labels. */
  public static void evaluations(AxesChartStyler s, double max) {
    double step = roundStep(Math.max(max, 1) / 5);
    double top = step * Math.ceil(Math.max(max, 1) / step);
    s.setXAxisMin(0.0);
    s.setXAxisMax(top);
    s.setXAxisDecimalPattern("#,##0");
  }

  /**
   * The y axis shows costs between {@code min} and {@code max}: logarithmic from the decade at or below
   * {@code min} to the one at or above {@code max}, every decade labelled, if {@code min > 0} and
   * {@code max >= 3 min}; else linear. Returns whether it is logarithmic.
   */
  public static boolean cost(AxesChartStyler s, double min, double max) {
    if (!(min > 0) || !Double.isFinite(max) || max < SPAN * min) {
      s.setYAxisLogarithmic(false);
      return false;
    }
    double lo = Math.pow(10, Math.floor(Math.log10(min) + 1e-9));
    double hi = Math.pow(10, Math.ceil(Math.log10(max) - 1e-9));
    s.setYAxisLogarithmic(true);
    s.setYAxisLogarithmicDecadeOnly(true);
    s.setYAxisMin(lo);
    s.setYAxisMax(hi);
    s.setYAxisTickLabelsFormattingFunction(ChartAxes::decade);
    return true;
  }

  /** 1, 2 or 5 times a power of ten, the smallest at or above {@code rough}. */
  static double roundStep(double rough) {
    double p = Math.pow(10, Math.floor(Math.log10(rough)));
    for (double m : new double[] {1, 2, 5, 10}) {
      if (m * p >= rough * (1 - 1e-12)) {
        return m * p;
      }
    }
    return 10 * p;
  }

  /** A decade as {@code 0.01}, {@code 1}, {@code 1000}, or {@code 1e-5}, {@code 1e6} beyond those. */
  static String decade(double v) {
    if (!(v > 0)) {
      return Numbers.format(v);
    }
    long e = Math.round(Math.log10(v));
    if (Math.abs(v / Math.pow(10, e) - 1) > 1e-6) {
      return Numbers.brief(v);
    }
    return e >= -3 && e <= 5 ? Numbers.format(Double.parseDouble("1e" + e)) : "1e" + e;
  }
}
