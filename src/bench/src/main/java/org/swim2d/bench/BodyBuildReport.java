package org.swim2d.bench;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Paths;
import java.util.HashMap;
import java.util.Iterator;
import java.util.Locale;
import java.util.Map;

/**
 * Prints the body-building lines of scripts/bench.sh from {@link BodyBuildBench}'s JMH JSON (run with
 * {@code -prof gc}): per evaluation, what resolving and building the free tail costs against the fixed body, as a
 * share of the whole evaluation, and the allocation per steady-state step of each.
 *
 * <p>Usage: {@code BodyBuildReport <body.json>}.
 */
public final class BodyBuildReport {
  private BodyBuildReport() {}

  public static void main(String[] args) throws IOException {
    Map<String, double[]> m = new HashMap<>(); // method/character -> score (us/op), alloc (B/op)
    for (JsonNode b : new ObjectMapper().readTree(Paths.get(args[0]).toFile())) {
      String name = b.path("benchmark").asText();
      double alloc = Double.NaN;
      for (Iterator<Map.Entry<String, JsonNode>> it = b.path("secondaryMetrics").fields(); it.hasNext(); ) {
        Map.Entry<String, JsonNode> e = it.next();
        if (e.getKey().replace("\u00b7", "").equals("gc.alloc.rate.norm")) {
          alloc = e.getValue().path("score").asDouble(Double.NaN);
        }
      }
      m.put(name.substring(name.lastIndexOf('.') + 1) + "/" + b.path("params").path("character").asText(),
          new double[] {b.path("primaryMetric").path("score").asDouble(Double.NaN), alloc});
    }
    System.out.println("| body | resolve the body, us | build the world, us | evaluation (600 steps), us "
        + "| build / evaluation | alloc per build, B | alloc per step, B |");
    System.out.println("|---|---|---|---|---|---|---|");
    for (String c : new String[] {"tadpoleEnergy", "tadpoleBody"}) {
      double[] plan = m.getOrDefault("plan/" + c, new double[] {Double.NaN, Double.NaN});
      double[] build = m.getOrDefault("build/" + c, new double[] {Double.NaN, Double.NaN});
      double[] eval = m.getOrDefault("evaluate/" + c, new double[] {Double.NaN, Double.NaN});
      double[] step = m.getOrDefault("step/" + c, new double[] {Double.NaN, Double.NaN});
      System.out.printf(Locale.ROOT, "| %s | %.2f | %.1f | %.0f | %.2f %% | %.0f | %.1f |%n",
          c.equals("tadpoleBody") ? "free tail (tadpoleBody)" : "fixed (tadpoleEnergy)", plan[0], build[0],
          eval[0], 100 * build[0] / eval[0], build[1], step[1]);
    }
    double[] fixed = m.get("build/tadpoleEnergy");
    double[] free = m.get("build/tadpoleBody");
    double[] eval = m.get("evaluate/tadpoleBody");
    double[] plan = m.get("plan/tadpoleBody");
    if (fixed != null && free != null && eval != null && plan != null) {
      System.out.printf(Locale.ROOT, "per evaluation: resolving the free tail %.1f us (%.3f %% of an evaluation); "
              + "building its world %.1f us against %.1f us for the fixed body (difference %+.1f us, %+.2f %% of an "
              + "evaluation, %+.0f B)%n", plan[0], 100 * plan[0] / eval[0], free[0], fixed[0], free[0] - fixed[0],
          100 * (free[0] - fixed[0]) / eval[0], free[1] - fixed[1]);
    }
  }
}
