package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

/**
 * The root's x(t) from an {@code evaluate --trace} CSV (columns time, x, ...; docs/formats.md).
 *
 * @param time s, one row per step after the step
 * @param x world x of the root, m (every episode starts with the root at x = 0)
 */
record Trace(double[] time, double[] x) {
  /** Reads the time and x columns of a trace. */
  public static Trace read(Path file) throws IOException {
    List<String> lines = Files.readAllLines(file);
    if (lines.size() < 2) {
      throw new IOException(file + ": no rows");
    }
    List<String> header = Arrays.asList(lines.get(0).split(","));
    int t = header.indexOf("time");
    int x = header.indexOf("x");
    if (t < 0 || x < 0) {
      throw new IOException(file + ": needs columns time and x, has " + header);
    }
    double[] ts = new double[lines.size() - 1];
    double[] xs = new double[ts.length];
    int n = 0;
    for (String line : lines.subList(1, lines.size())) {
      if (line.isBlank()) {
        continue;
      }
      String[] f = line.split(",", -1);
      ts[n] = Double.parseDouble(f[t]);
      xs[n] = Double.parseDouble(f[x]);
      n++;
    }
    return new Trace(Arrays.copyOf(ts, n), Arrays.copyOf(xs, n));
  }
}
