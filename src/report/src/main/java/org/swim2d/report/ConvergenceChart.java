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
 * labelled when the costs span a factor of 3, evaluations on round ticks).
 */
public final class ConvergenceChart {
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
    for (int i = 0; i < x.length; i++) {
      List<Double> v = new ArrayList<>();
      for (SeedRun r : group.runs()) {
        v.add(r.history().bestAt(x[i]));
      }
      Summary s = Summary.of(v);
      med[i] = s.median();
      lo[i] = s.min();
      hi[i] = s.max();
    }
    XYChart chart = new XYChartBuilder().width(WIDTH).height(HEIGHT)
        .title(words(group) + ": best cost so far, seeds " + seedList(group))
        .xAxisTitle("evaluations").yAxisTitle("cost").build();
    chart.getStyler().setLegendPosition(Styler.LegendPosition.InsideNE).setMarkerSize(0).setAntiAlias(true)
        .setChartBackgroundColor(Color.WHITE);
    ChartAxes.cost(chart.getStyler(), Arrays.stream(lo).min().orElse(0), Arrays.stream(hi).max().orElse(0));
    ChartAxes.evaluations(chart.getStyler(), x.length == 0 ? 1 : x[x.length - 1]);
    XYSeries range = chart.addSeries("range over seeds", x, hi);
    range.setMarker(SeriesMarkers.NONE).setLineColor(new Color(120, 150, 220)).setLineWidth(1f);
    XYSeries low = chart.addSeries("lowest", x, lo);
    low.setMarker(SeriesMarkers.NONE).setLineColor(new Color(120, 150, 220)).setLineWidth(1f).setShowInLegend(false);
    XYSeries m = chart.addSeries("median", x, med);
    m.setMarker(SeriesMarkers.NONE).setLineColor(new Color(20, 40, 140)).setLineWidth(2.5f);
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
