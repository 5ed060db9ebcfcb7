package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A run's convergence from its {@code history.csv}: the best cost found so far against the evaluations spent,
 * restarts laid end to end (their evaluations add up).
 *
 * @param evaluations evaluations spent after each row, increasing
 * @param best best-so-far cost after each row, non-increasing; for a run of requirements the best feasible
 *     objective so far, NaN until a restart's best met every requirement
 */
record History(double[] evaluations, double[] best) {
  public History {
    if (evaluations.length != best.length) {
      throw new IllegalArgumentException("evaluations and best differ in length");
    }
  }

  /** Reads a run folder's history.csv (columns restart, generation, evaluations, best, ...). */
  public static History read(Path file) throws IOException {
    List<String> lines = Files.readAllLines(file);
    if (lines.isEmpty()) {
      throw new IOException(file + ": empty history");
    }
    List<String> header = Arrays.asList(lines.get(0).split(","));
    int restartCol = column(header, "restart", file);
    int evalCol = column(header, "evaluations", file);
    // A run of requirements names its best's objective "objective" (earlier files "best") and has its violation:
    // a best so far only once it is 0; before, the row has no best (NaN).
    int bestCol = header.contains("objective") ? column(header, "objective", file) : column(header, "best", file);
    int violationCol = header.indexOf("violation");
    List<double[]> rows = new ArrayList<>();
    int restart = -1;
    double offset = 0;
    double last = 0;
    double bestSoFar = Double.POSITIVE_INFINITY;
    for (int i = 1; i < lines.size(); i++) {
      if (lines.get(i).isBlank()) {
        continue;
      }
      String[] f = lines.get(i).split(",");
      int r = Integer.parseInt(f[restartCol].trim());
      double e = Double.parseDouble(f[evalCol].trim());
      if (r != restart) {
        offset += last;
        restart = r;
      }
      last = e;
      if (violationCol < 0 || Double.parseDouble(f[violationCol].trim()) == 0) {
        bestSoFar = Math.min(bestSoFar, Double.parseDouble(f[bestCol].trim()));
      }
      rows.add(new double[] {offset + e, bestSoFar == Double.POSITIVE_INFINITY ? Double.NaN : bestSoFar});
    }
    double[] ev = rows.stream().mapToDouble(r -> r[0]).toArray();
    double[] b = rows.stream().mapToDouble(r -> r[1]).toArray();
    return new History(ev, b);
  }

  /** The best-so-far cost once {@code evaluations} have been spent (the first row's before it). */
  public double bestAt(double spent) {
    double b = best.length == 0 ? Double.NaN : best[0];
    for (int i = 0; i < evaluations.length && evaluations[i] <= spent; i++) {
      b = best[i];
    }
    return b;
  }

  /** Evaluations of the last row. */
  public double totalEvaluations() {
    return evaluations.length == 0 ? 0 : evaluations[evaluations.length - 1];
  }

  private static int column(List<String> header, String name, Path file) throws IOException {
    int i = header.indexOf(name);
    if (i < 0) {
      throw new IOException(file + ": no column '" + name + "' in " + header);
    }
    return i;
  }
}
