package org.swim2d.report;

import java.awt.Color;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.TreeSet;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.markers.SeriesMarkers;
import org.swim2d.optimize.run.ChartAxes;

/**
 * Convergence of one experiment over its seeds: the median best-so-far cost against evaluations, with the range
 * (lowest and highest seed) as two thin lines, on the axes of {@link ChartAxes} (log cost axis with every decade
 * labelled when the costs span a factor of 3, evaluations on round ticks). For runs of requirements the values are
 * best feasible objectives: a seed not yet feasible at an evaluation count is left out there, and such counts are
 * red crosses along the bottom.
 */
final class ConvergenceChart {
  public static final int WIDTH = 640;
  public static final int HEIGHT = 400;

  private ConvergenceChart() {}

  /** The chart of {@code group}, evaluated at every evaluation count any seed recorded. */
  public static XYChart chart(RunGroup group) {
    TreeSet<Double> at = new TreeSet<>();
    for (SeedRun r : group.runs()) {
      for (double e : r.history().evaluations()) {
        at.add(e);
      }
    }
    List<Double> xs = new ArrayList<>(at);
    double[] x = xs.stream().mapToDouble(Double::doubleValue).toArray();
    double[] med = new double[x.length];
    double[] lo = new double[x.length];
    double[] hi = new double[x.length];
    TreeSet<Double> infeasibleAt = new TreeSet<>();
    for (int i = 0; i < x.length; i++) {
      List<Double> v = new ArrayList<>();
      for (SeedRun r : group.runs()) {
        double b = r.history().bestAt(x[i]);
        if (!Double.isNaN(b)) {
          v.add(b); // a seed still short of its requirements has no best so far
        } else {
          infeasibleAt.add(x[i]);
        }
      }
      Summary s = v.isEmpty() ? null : Summary.of(v);
      med[i] = s == null ? Double.NaN : s.median();
      lo[i] = s == null ? Double.NaN : s.min();
      hi[i] = s == null ? Double.NaN : s.max();
    }
    XYChart chart = new XYChartBuilder().width(WIDTH).height(HEIGHT)
        .title(words(group) + ": best cost so far, seeds " + seedList(group))
        .xAxisTitle("evaluations").yAxisTitle("cost").build();
    chart.getStyler().setLegendPosition(Styler.LegendPosition.InsideNE).setMarkerSize(0).setAntiAlias(true)
        .setChartBackgroundColor(Color.WHITE);
    ChartAxes.cost(chart.getStyler(), Arrays.stream(lo).filter(Double::isFinite).min().orElse(0),
        Arrays.stream(hi).filter(Double::isFinite).max().orElse(0));
    ChartAxes.evaluations(chart.getStyler(), x.length == 0 ? 1 : x[x.length - 1]);
    XYSeries range = chart.addSeries("range over seeds", x, hi);
    range.setMarker(SeriesMarkers.NONE).setLineColor(new Color(120, 150, 220)).setLineWidth(1f);
    XYSeries low = chart.addSeries("lowest", x, lo);
    low.setMarker(SeriesMarkers.NONE).setLineColor(new Color(120, 150, 220)).setLineWidth(1f).setShowInLegend(false);
    XYSeries m = chart.addSeries("median", x, med);
    m.setMarker(SeriesMarkers.NONE).setLineColor(new Color(20, 40, 140)).setLineWidth(2.5f);
    if (!infeasibleAt.isEmpty()) {
      // Where some seed has met no requirement yet: marked on the axis, and left out of the median and range.
      double[] ix = infeasibleAt.stream().mapToDouble(Double::doubleValue).toArray();
      double floor = Arrays.stream(lo).filter(Double::isFinite).min().orElse(1);
      XYSeries none = chart.addSeries("a seed not yet feasible", ix, java.util.Collections.nCopies(ix.length, floor)
          .stream().mapToDouble(Double::doubleValue).toArray());
      none.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter).setMarker(SeriesMarkers.CROSS)
          .setMarkerColor(new Color(200, 40, 40));
      chart.getStyler().setMarkerSize(5);
    }
    return chart;
  }

  /** Writes the chart of {@code group} as a PNG. */
  public static void write(RunGroup group, Path file) throws IOException {
    Files.createDirectories(file.toAbsolutePath().getParent());
    Files.write(file, BitmapEncoder.getBitmapBytes(chart(group), BitmapEncoder.BitmapFormat.PNG));
  }

  /** The group in words: {@code paddle speed2}, {@code humanFlyRefTraj, legacy reaction-torque}. */
  static String words(RunGroup g) {
    return g.character() + (g.experiment().equals("default") ? "" : " " + g.experiment())
        + (g.legacy().isEmpty() ? "" : ", legacy " + g.legacy());
  }

  static String seedList(RunGroup g) {
    List<Integer> s = g.seeds();
    boolean consecutive = true;
    for (int i = 1; i < s.size(); i++) {
      consecutive &= s.get(i) == s.get(i - 1) + 1;
    }
    return consecutive && s.size() > 2 ? s.get(0) + ".." + s.get(s.size() - 1) : s.toString();
  }
}
