package org.swim2d.optimize.run;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.markers.SeriesMarkers;
import org.swim2d.optimize.search.GenerationStats;

/**
 * convergence.png: best-so-far cost against evaluations, one line per restart, on a log axis when every
 * cost is positive (costs fall by decades). Rendered off screen with XChart, so it needs no display.
 */
public final class ConvergencePlot {
  public static final int WIDTH = 800;
  public static final int HEIGHT = 500;

  private ConvergencePlot() {}

  public static XYChart chart(List<GenerationStats> rows, String title) {
    XYChart chart = new XYChartBuilder().width(WIDTH).height(HEIGHT).title(title)
        .xAxisTitle("evaluations").yAxisTitle("best cost so far").build();
    chart.getStyler().setLegendPosition(Styler.LegendPosition.InsideNE).setMarkerSize(0).setAntiAlias(true);
    Map<Integer, List<GenerationStats>> byRestart =
        rows.stream().collect(Collectors.groupingBy(GenerationStats::restart, TreeMap::new, Collectors.toList()));
    boolean positive = !rows.isEmpty() && rows.stream().allMatch(g -> g.best() > 0);
    chart.getStyler().setYAxisLogarithmic(positive);
    if (byRestart.isEmpty()) {
      // XChart cannot draw a chart without series; a run cancelled at once still gets a (flat) picture.
      chart.getStyler().setYAxisLogarithmic(false);
      chart.addSeries("no evaluations", new double[] {0}, new double[] {0}).setMarker(SeriesMarkers.NONE);
    }
    byRestart.forEach((restart, list) -> {
      double[] x = list.stream().mapToDouble(GenerationStats::evaluations).toArray();
      double[] y = list.stream().mapToDouble(GenerationStats::best).toArray();
      XYSeries s = chart.addSeries("restart " + restart, x, y);
      s.setMarker(SeriesMarkers.NONE);
    });
    return chart;
  }

  public static byte[] png(List<GenerationStats> rows, String title) {
    try {
      return BitmapEncoder.getBitmapBytes(chart(rows, title), BitmapEncoder.BitmapFormat.PNG);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
