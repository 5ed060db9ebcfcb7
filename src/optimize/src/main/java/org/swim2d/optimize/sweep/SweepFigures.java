package org.swim2d.optimize.sweep;

import java.awt.Color;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.BoxChart;
import org.knowm.xchart.BoxChartBuilder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.internal.chartpart.Chart;
import org.knowm.xchart.style.BoxStyler;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.markers.SeriesMarkers;
import org.swim2d.optimize.io.AtomicFiles;
import org.swim2d.optimize.run.ChartAxes;

/**
 * The sweep's figures, one pair per character (costs of different characters are not comparable): a box plot
 * of the best cost of each cell over its seeds, and each cell's median convergence. Drawn off screen with XChart,
 * on the axes of {@link ChartAxes}; cells are named in words.
 */
final class SweepFigures {
  static final Color[] COLORS = {new Color(31, 119, 180), new Color(214, 39, 40), new Color(44, 160, 44),
      new Color(255, 127, 14), new Color(148, 103, 189), new Color(140, 86, 75), new Color(227, 119, 194),
      new Color(127, 127, 127), new Color(188, 189, 34), new Color(23, 190, 207)};

  private SweepFigures() {}

  /** Writes the figures into {@code folder}; returns file name to caption, in order. */
  public static Map<String, String> write(Path folder, List<CellSummary> cells) {
    Map<String, List<CellSummary>> byCharacter = new LinkedHashMap<>();
    for (CellSummary c : cells) {
      if (c.completed() > 0) {
        byCharacter.computeIfAbsent(c.character(), k -> new ArrayList<>()).add(c);
      }
    }
    Map<String, String> files = new LinkedHashMap<>();
    byCharacter.forEach((character, list) -> {
      String box = "cost-" + character + ".png";
      png(folder.resolve(box), costs(character, list));
      files.put(box, character + ": best cost of each cell over its seeds");
      String conv = "convergence-" + character + ".png";
      png(folder.resolve(conv), convergence(character, list));
      files.put(conv, character + ": median best cost so far of each cell");
    });
    return files;
  }

  /**
   * Box plot: one box per cell from Q1 to Q3 with the median (as summary.csv), whiskers up to 1.5 IQR beyond the
   * box and values beyond them as crosses; on the cost axis of {@link ChartAxes}.
   */
  static BoxChart costs(String character, List<CellSummary> cells) {
    int width = Math.min(1600, Math.max(640, 160 + 110 * cells.size()));
    BoxChart chart = new BoxChartBuilder().width(width).height(480)
        .title(character + ": best cost per cell (" + seedsText(cells) + ")").xAxisTitle("cell")
        .yAxisTitle("cost").build();
    BoxStyler s = chart.getStyler();
    // XChart's N_LESS_1_PLUS_1 is the type 7 of Quartiles (checked: 1..5 gives 2, 3, 4); its N_LESS_1 is not.
    s.setBoxplotCalCulationMethod(BoxStyler.BoxplotCalCulationMethod.N_LESS_1_PLUS_1);
    s.setChartBackgroundColor(Color.WHITE).setLegendVisible(false).setAntiAlias(true);
    s.setSeriesColors(new Color[] {new Color(120, 150, 220)});
    s.setXAxisLabelRotation(cells.size() > 4 ? 30 : 0);
    double min = Double.POSITIVE_INFINITY;
    double max = Double.NEGATIVE_INFINITY;
    for (CellSummary c : cells) {
      double[] v = c.costs();
      chart.addSeries(label(character, c), v);
      for (double x : v) {
        min = Math.min(min, x);
        max = Math.max(max, x);
      }
    }
    ChartAxes.costOfBoxes(s, min, max);
    return chart;
  }

  /** One line per cell: the median over its seeds of the best cost so far, against evaluations. */
  static XYChart convergence(String character, List<CellSummary> cells) {
    XYChart chart = new XYChartBuilder().width(800).height(500)
        .title(character + ": median best cost so far (" + seedsText(cells) + ")").xAxisTitle("evaluations")
        .yAxisTitle("cost").build();
    chart.getStyler().setLegendPosition(Styler.LegendPosition.InsideNE).setMarkerSize(0).setAntiAlias(true)
        .setChartBackgroundColor(Color.WHITE);
    double min = Double.POSITIVE_INFINITY;
    double max = Double.NEGATIVE_INFINITY;
    double evaluations = 0;
    int i = 0;
    for (CellSummary c : cells) {
      Convergence m = c.convergence();
      // A run of requirements has no best so far (NaN) until one of its seeds met them: drawn from there on.
      int from = 0;
      while (from < m.best().length && Double.isNaN(m.best()[from])) {
        from++;
      }
      evaluations = Math.max(evaluations, m.total());
      if (from == m.best().length) {
        continue;
      }
      double[] bs = java.util.Arrays.copyOfRange(m.best(), from, m.best().length);
      XYSeries line = chart.addSeries(label(character, c),
          java.util.Arrays.copyOfRange(m.evaluations(), from, m.evaluations().length), bs);
      line.setMarker(SeriesMarkers.NONE).setLineColor(COLORS[i++ % COLORS.length]).setLineWidth(2f);
      for (double b : bs) {
        min = Math.min(min, b);
        max = Math.max(max, b);
      }
    }
    if (i == 0) { // XChart draws no chart without a series
      chart.addSeries("no run met its requirements", new double[] {0}, new double[] {0})
          .setMarker(SeriesMarkers.NONE);
      min = 0;
      max = 0;
    }
    ChartAxes.cost(chart.getStyler(), min, max);
    ChartAxes.evaluations(chart.getStyler(), evaluations);
    return chart;
  }

  /** The cell in words without the character the figure is about: {@code speed1, drag 0.5}. */
  static String label(String character, CellSummary c) {
    String w = c.words();
    if (w.equals(character)) {
      return "default";
    }
    return w.startsWith(character + " ") ? w.substring(character.length() + 1)
        : w.startsWith(character + ", ") ? "default, " + w.substring(character.length() + 2) : w;
  }

  private static String seedsText(List<CellSummary> cells) {
    long lo = Long.MAX_VALUE;
    long hi = 0;
    for (CellSummary c : cells) {
      lo = Math.min(lo, c.completed());
      hi = Math.max(hi, c.completed());
    }
    return (lo == hi ? lo + "" : lo + " to " + hi) + " seed" + (hi == 1 ? "" : "s") + " per cell";
  }

  private static void png(Path file, Chart<?, ?> chart) {
    try {
      AtomicFiles.writeBytes(file, BitmapEncoder.getBitmapBytes(chart, BitmapEncoder.BitmapFormat.PNG));
    } catch (IOException e) {
      throw new UncheckedIOException(file + ": cannot draw (" + e.getMessage() + ")", e);
    }
  }
}
