package org.swim2d.report;

import java.awt.Color;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.gui.SwimGui;

/**
 * Draws every figure of the results document into {@code docs/images/} and returns, per figure, its file name
 * and caption; a figure whose runs or parameter files are missing is left out.
 */
final class Figures {
  private final Map<String, RunGroup> groups;
  private final Path params;
  private final Path images;
  private final CharacterLibrary library;

  public Figures(Map<String, RunGroup> groups, Path params, Path images, CharacterLibrary library) {
    this.groups = groups;
    this.params = params;
    this.images = images;
    this.library = library;
  }

  /** Convergence chart of each group: {@code convergence-<key>.png}. */
  public Map<String, String> convergence() throws IOException {
    Map<String, String> files = new LinkedHashMap<>();
    for (RunGroup g : groups.values()) {
      String name = "convergence-" + g.key() + ".png";
      ConvergenceChart.write(g, images.resolve(name));
      files.put(g.key(), name);
    }
    return files;
  }

  /** x(t) of the best run of paddle {@code family}1..3 ({@code speed}, {@code energy}, {@code orientation}). */
  public String paddleTraces(String family) throws IOException {
    List<TraceChart.Line> lines = new ArrayList<>();
    double[] goals = {0.5, 2, 5};
    for (int k = 1; k <= 3; k++) {
      RunGroup g = groups.get("paddle_" + family + k);
      if (g == null) {
        return null;
      }
      SeedRun best = g.best();
      lines.add(new TraceChart.Line(family + k + " (goal " + Numbers.format(goals[k - 1]) + " m/s, seed "
          + best.seed() + ")", best.trace(), goals[k - 1]));
    }
    String name = "paddle-" + family + "-x.png";
    TraceChart.write("paddle " + family + "1..3: root x(t) of the best seed (dashed: goal speed)", lines,
        images.resolve(name));
    return name;
  }

  /**
   * Paddle speed1..3 over seeds 1..30: a box per program and engine (the original program, swim2d with its
   * default engine, swim2d with Commons Math), quartiles of type 7 as {@code collect} computes them, whiskers to 1.5
   * IQR, crosses beyond; {@code paddle-speed-seeds.png}. Left out unless the runs have every speed.
   */
  public String paddleSeeds(OriginalFacts facts) throws IOException {
    org.knowm.xchart.BoxChart chart = new org.knowm.xchart.BoxChartBuilder().width(1000).height(480)
        .title("paddle speed1..3: best cost over seeds 1..30, the original program and swim2d")
        .xAxisTitle("experiment and program").yAxisTitle("best cost").build();
    org.knowm.xchart.style.BoxStyler s = chart.getStyler();
    // XChart's N_LESS_1_PLUS_1 is type 7 (the quartiles of summary.csv and the claims); its N_LESS_1 is not.
    s.setBoxplotCalCulationMethod(org.knowm.xchart.style.BoxStyler.BoxplotCalCulationMethod.N_LESS_1_PLUS_1);
    s.setChartBackgroundColor(Color.WHITE).setLegendVisible(false).setAntiAlias(true);
    s.setXAxisLabelRotation(30);
    double min = Double.POSITIVE_INFINITY;
    double max = Double.NEGATIVE_INFINITY;
    for (int k = 1; k <= 3; k++) {
      RunGroup ours = groups.get("paddle_speed" + k);
      if (ours == null) {
        return null;
      }
      RunGroup commons = groups.get("paddle_speed" + k + ".strategy-commons");
      double[][] boxes = {facts.paddleSeeds(k), Claims.costs(ours), commons == null ? null : Claims.costs(commons)};
      String[] names = {"original", "swim2d", "swim2d Commons"};
      for (int b = 0; b < 3; b++) {
        if (boxes[b] == null) {
          continue;
        }
        chart.addSeries("speed" + k + " " + names[b], boxes[b]);
        for (double v : boxes[b]) {
          min = Math.min(min, v);
          max = Math.max(max, v);
        }
      }
    }
    org.swim2d.optimize.run.ChartAxes.costOfBoxes(s, min, max);
    String name = "paddle-speed-seeds.png";
    org.knowm.xchart.BitmapEncoder.saveBitmap(chart, images.resolve(name).toString(),
        org.knowm.xchart.BitmapEncoder.BitmapFormat.PNG);
    return name;
  }

  /** The paper's Figure 5: the three speed paddles red, green, blue, snapshots over the 10 s. */
  public String figureFive() throws IOException {
    List<SceneStrip.Part> parts = new ArrayList<>();
    for (int k = 1; k <= 3; k++) {
      Path p = params.resolve("paddle_speed" + k + ".csv");
      if (!Files.isRegularFile(p)) {
        return null;
      }
      parts.add(new SceneStrip.Part("paddle", "speed" + k, p, TraceChart.COLORS[k - 1], "speed" + k));
    }
    String name = "paddle-speed-strip.png";
    new SceneStrip(library, 900, 230).write("paddle speed1 (red), speed2 (green), speed3 (blue): params/"
        + "paddle_speed1..3.csv", parts, new double[] {0, 2.5, 5, 7.5, 10}, images.resolve(name));
    return name;
  }

  /** The tadpole after 1, 5 and 50 iterations (params/tadpole_lowIters, medIters, highIters), red, green, blue. */
  public String tadpoleIterations() throws IOException {
    String[] exps = {"lowIters", "medIters", "highIters"};
    String[] labels = {"1 iteration", "5 iterations", "50 iterations"};
    List<SceneStrip.Part> parts = new ArrayList<>();
    for (int k = 0; k < 3; k++) {
      Path p = params.resolve("tadpole_" + exps[k] + ".csv");
      if (!Files.isRegularFile(p)) {
        return null;
      }
      parts.add(new SceneStrip.Part("tadpole", exps[k], p, TraceChart.COLORS[k], labels[k]));
    }
    String name = "tadpole-iterations-strip.png";
    new SceneStrip(library, 900, 230).write("tadpole after 1 (red), 5 (green) and 50 (blue) CMA-ES iterations",
        parts, new double[] {0, 2.5, 5, 7.5, 10}, images.resolve(name));
    return name;
  }

  /** The human's best stroke (params/humanFlyRefTraj.csv), a snapshot every second. */
  public String humanStroke(String character) throws IOException {
    Path p = params.resolve(character + ".csv");
    if (!Files.isRegularFile(p)) {
      return null;
    }
    String name = character + "-strip.png";
    new SceneStrip(library, 900, 170).write(character + ": best of seeds 1..5 (params/" + character + ".csv)",
        List.of(new SceneStrip.Part(character, "default", p, null, character)),
        new double[] {0, 1, 2, 3, 4, 5}, images.resolve(name));
    return name;
  }

  /** The README's animation: the 50-iteration tadpole, small (a few hundred KB). */
  public String tadpoleGif() throws IOException {
    Path p = params.resolve("tadpole_highIters.csv");
    if (!Files.isRegularFile(p)) {
      return null;
    }
    String name = "tadpole.gif";
    Files.deleteIfExists(images.resolve(name)); // the report's own picture of an earlier call: render never replaces
    int status = SwimGui.render("tadpole", "highIters", p.toString(), "--out", images.resolve(name).toString(),
        "--width", "480", "--height", "200", "--fps", "8", "--no-hud");
    if (status != 0) {
      throw new IOException("render tadpole.gif failed with status " + status);
    }
    return name;
  }

  static Color color(int i) {
    return TraceChart.COLORS[i % TraceChart.COLORS.length];
  }
}
