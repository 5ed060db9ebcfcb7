package org.swim2d.report;

import java.awt.Color;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.lines.SeriesLines;
import org.knowm.xchart.style.markers.SeriesMarkers;

/**
 * x(t) of the root of a few characters (the three paddles of one paddle experiment), red, green, blue as in the
 * paper's Figure 5, each with a thin dashed line of its goal speed.
 */
final class TraceChart {
  public static final Color[] COLORS = {new Color(220, 40, 40), new Color(30, 160, 60), new Color(40, 70, 220)};

  /**
   * One line of the chart.
   *
   * @param label legend text
   * @param trace the replay's trace
   * @param goalSpeed the experiment's goal speed, m/s, or NaN for none
   */
  public record Line(String label, Trace trace, double goalSpeed) {}

  private TraceChart() {}

  public static XYChart chart(String title, List<Line> lines) {
    XYChart chart = new XYChartBuilder().width(640).height(400).title(title)
        .xAxisTitle("t (s)").yAxisTitle("root x (m)").build();
    chart.getStyler().setLegendPosition(Styler.LegendPosition.InsideNW).setMarkerSize(0).setAntiAlias(true)
        .setChartBackgroundColor(Color.WHITE);
    for (int i = 0; i < lines.size(); i++) {
      Line l = lines.get(i);
      Color c = COLORS[i % COLORS.length];
      chart.addSeries(l.label(), l.trace().time(), l.trace().x()).setMarker(SeriesMarkers.NONE).setLineColor(c)
          .setLineWidth(2f);
      if (!Double.isNaN(l.goalSpeed()) && l.trace().time().length > 0) {
        double end = l.trace().time()[l.trace().time().length - 1];
        XYSeries goal = chart.addSeries(l.label() + " goal", new double[] {0, end},
            new double[] {0, l.goalSpeed() * end});
        goal.setLineStyle(SeriesLines.DASH_DASH);
        goal.setMarker(SeriesMarkers.NONE).setLineColor(c).setLineWidth(0.8f).setShowInLegend(false);
      }
    }
    return chart;
  }

  public static void write(String title, List<Line> lines, Path file) throws IOException {
    Files.createDirectories(file.toAbsolutePath().getParent());
    Files.write(file, BitmapEncoder.getBitmapBytes(chart(title, lines), BitmapEncoder.BitmapFormat.PNG));
  }
}
