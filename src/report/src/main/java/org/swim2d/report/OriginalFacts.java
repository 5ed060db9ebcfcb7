package org.swim2d.report;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;

/**
 * What the paper says and what the original program achieves per experiment, from docs/original.md section 13
 * (the resource {@code original.tsv}, one line per experiment key).
 */
final class OriginalFacts {
  /**
   * One experiment's line; the numbers are text as the facts give them (a median and range, or a range).
   *
   * @param paper what the paper says
   * @param source how the original's numbers were measured ("5 runs", "shipped file", ...)
   */
  public record Entry(String key, String paper, String source, String cost, String meanSpeed, String displacement,
      String energy, String finalAngle) {}

  private final Map<String, Entry> entries;
  private final double[][] paddleSeeds;

  private OriginalFacts(Map<String, Entry> entries, double[][] paddleSeeds) {
    this.entries = entries;
    this.paddleSeeds = paddleSeeds;
  }

  /** The facts shipped with the report. */
  public static OriginalFacts load() {
    try (InputStream in = OriginalFacts.class.getResourceAsStream("original.tsv");
        InputStream seeds = OriginalFacts.class.getResourceAsStream("original-paddle-seeds.tsv")) {
      if (in == null || seeds == null) {
        throw new IllegalStateException("original.tsv or original-paddle-seeds.tsv missing from the report jar");
      }
      return new OriginalFacts(parse(reader(in)).entries, paddleSeeds(reader(seeds)));
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  private static BufferedReader reader(InputStream in) {
    return new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
  }

  /**
   * The original's best cost of paddle speed{@code k} (1..3) for randomSeed 1..30, by seed (docs/original.md
   * section 14).
   */
  public double[] paddleSeeds(int k) {
    return paddleSeeds[k - 1].clone();
  }

  /** original-paddle-seeds.tsv: seed, then the best cost of speed1, speed2, speed3; seeds 1..30 in order. */
  static double[][] paddleSeeds(BufferedReader r) throws IOException {
    java.util.List<double[]> rows = new java.util.ArrayList<>();
    String line;
    while ((line = r.readLine()) != null) {
      if (line.isBlank() || line.startsWith("#")) {
        continue;
      }
      String[] f = line.split("\t", -1);
      if (f.length != 4 || Integer.parseInt(f[0]) != rows.size() + 1) {
        throw new IOException("original-paddle-seeds.tsv: expected seed " + (rows.size() + 1) + " and 3 costs: "
            + line);
      }
      rows.add(new double[] {Double.parseDouble(f[1]), Double.parseDouble(f[2]), Double.parseDouble(f[3])});
    }
    double[][] byK = new double[3][rows.size()];
    for (int s = 0; s < rows.size(); s++) {
      for (int k = 0; k < 3; k++) {
        byK[k][s] = rows.get(s)[k];
      }
    }
    return byK;
  }

  static OriginalFacts parse(BufferedReader r) throws IOException {
    Map<String, Entry> m = new LinkedHashMap<>();
    String line;
    while ((line = r.readLine()) != null) {
      if (line.isBlank() || line.startsWith("#")) {
        continue;
      }
      String[] f = line.split("\t", -1);
      if (f.length != 8) {
        throw new IOException("original.tsv: expected 8 columns, got " + f.length + ": " + line);
      }
      m.put(f[0], new Entry(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7]));
    }
    return new OriginalFacts(m, new double[3][0]);
  }

  /** The entry of {@code key} ({@code tadpole_highIters}), if the facts have one. */
  public Optional<Entry> get(String key) {
    return Optional.ofNullable(entries.get(key));
  }
}
