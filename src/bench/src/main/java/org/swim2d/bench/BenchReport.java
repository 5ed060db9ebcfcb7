package org.swim2d.bench;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.HashMap;
import java.util.Iterator;
import java.util.Locale;
import java.util.Map;

/**
 * Prints the benchmark table of scripts/bench.sh from the interleaved harness's output ({@link Interleaved}) and
 * JMH's JSON results (run with {@code -prof gc}).
 *
 * <p>Usage: {@code BenchReport <interleaved.txt> <jmh.json>}.
 */
public final class BenchReport {
  private BenchReport() {}

  public static void main(String[] args) throws IOException {
    Map<String, double[]> medians = new HashMap<>(); // case/variant -> median, p10, p90, n
    Map<String, double[]> ratios = new HashMap<>(); // case -> episode/bare, steps only, episode/replayQuiet, rounds
    for (String line : Files.readAllLines(Paths.get(args[0]))) {
      String[] f = line.split("\t");
      if (f[0].equals("RESULT")) {
        medians.put(f[1] + "/" + f[2], new double[] {d(f[3]), d(f[4]), d(f[5]), d(f[6])});
      } else if (f[0].equals("RATIO")) {
        ratios.put(f[1], new double[] {d(f[2]), d(f[3]), d(f[4]), d(f[5])});
      }
    }
    Map<String, double[]> jmh = readJmh(Paths.get(args[1])); // method/case -> score, alloc B/op

    System.out.println("| character | steps | episode ms | bare ms | ratio | ratio, steps only | fluid-only ms "
        + "| original ms | orig / episode | alloc B/step |");
    System.out.println("|---|---|---|---|---|---|---|---|---|---|");
    for (BenchCase c : BenchCase.values()) {
      double[] ep = medians.get(c.id + "/episode");
      double[] bare = medians.get(c.id + "/bare");
      double[] fluid = medians.get(c.id + "/fluid");
      double[] r = ratios.get(c.id);
      if (ep == null || bare == null || fluid == null || r == null) {
        System.out.printf(Locale.ROOT, "| %s | %d | (not measured) | | | | | %.2f | | |%n", c.id, c.steps,
            c.originalMs);
        continue;
      }
      System.out.printf(Locale.ROOT, "| %s | %d | %.3f | %.3f | %.2f | %.2f | %.3f | %.2f | %.2f | %s |%n", c.id,
          c.steps, ep[0], bare[0], r[0], r[1], fluid[0], c.originalMs, c.originalMs / ep[0],
          alloc(jmh, "episodeStep", c));
    }
    System.out.println();
    System.out.println("ms: medians of per-episode times over all interleaved rounds (p10-p90 below); ratio: median"
        + " over rounds of the round's episode / bare medians.");
    for (BenchCase c : BenchCase.values()) {
      double[] r = ratios.get(c.id);
      if (r == null) {
        continue;
      }
      double[] ep = medians.get(c.id + "/episode");
      double[] bare = medians.get(c.id + "/bare");
      System.out.printf(Locale.ROOT, "%-16s episode p10-p90 %s, bare %s (least disturbed, p10 / p10: %.2f); steps"
              + " only %.3f vs %.3f ms; JBox2D on the episode's own trajectory %.3f ms (stock broad phase %.3f) ->"
              + " episode / it %.2f; controllers %.3f ms; %d rounds%n",
          c.id, range(ep), range(bare), ep[1] / bare[1], medians.get(c.id + "/episodeSteps")[0],
          medians.get(c.id + "/bareSteps")[0], medians.get(c.id + "/replayQuiet")[0],
          medians.get(c.id + "/replay")[0], r[2], medians.get(c.id + "/control")[0], (int) r[3]);
    }
    System.out.println();
    System.out.println("Allocation (JMH -prof gc, gc.alloc.rate.norm): per step in the steady state"
        + " (SteadyStepBench, one step per op of a long episode) and per evaluation (EpisodeBench).");
    for (BenchCase c : BenchCase.values()) {
      System.out.printf(Locale.ROOT, "%-16s per step: episode %s B, bare JBox2D %s B, fluid %s B, controllers %s B,"
              + " observers %s B; per evaluation: episode %s B, bare %s B; JMH avgt: episode %s ms, bare %s ms,"
              + " step %s / %s ns%n", c.id,
          alloc(jmh, "episodeStep", c), alloc(jmh, "bareStep", c), alloc(jmh, "fluid", c),
          alloc(jmh, "controllers", c), alloc(jmh, "observers", c), alloc(jmh, "episode", c), alloc(jmh, "bare", c),
          score(jmh, "episode", c), score(jmh, "bare", c), score(jmh, "episodeStep", c), score(jmh, "bareStep", c));
    }
  }

  private static double d(String s) {
    return Double.parseDouble(s);
  }

  private static String range(double[] m) {
    return String.format(Locale.ROOT, "%.3f-%.3f", m[1], m[2]);
  }

  private static Map<String, double[]> readJmh(Path file) throws IOException {
    Map<String, double[]> out = new HashMap<>();
    if (!Files.isRegularFile(file)) {
      return out;
    }
    JsonNode root = new ObjectMapper().readTree(file.toFile());
    for (JsonNode b : root) {
      String name = b.path("benchmark").asText();
      String method = name.substring(name.lastIndexOf('.') + 1);
      String character = b.path("params").path("character").asText();
      double score = b.path("primaryMetric").path("score").asDouble(Double.NaN);
      double alloc = Double.NaN;
      for (Iterator<Map.Entry<String, JsonNode>> it = b.path("secondaryMetrics").fields(); it.hasNext(); ) {
        Map.Entry<String, JsonNode> m = it.next();
        if (m.getKey().replace("\u00b7", "").equals("gc.alloc.rate.norm")) {
          alloc = m.getValue().path("score").asDouble(Double.NaN);
        }
      }
      out.put(method + "/" + character, new double[] {score, alloc});
    }
    return out;
  }

  private static String alloc(Map<String, double[]> jmh, String method, BenchCase c) {
    double[] v = jmh.get(method + "/" + c.id);
    return v == null || Double.isNaN(v[1]) ? "n/a" : String.format(Locale.ROOT, "%.1f", v[1]);
  }

  private static String score(Map<String, double[]> jmh, String method, BenchCase c) {
    double[] v = jmh.get(method + "/" + c.id);
    return v == null ? "n/a" : String.format(Locale.ROOT, "%.3f", v[0]);
  }
}
