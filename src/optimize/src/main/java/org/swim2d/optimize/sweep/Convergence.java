package org.swim2d.optimize.sweep;

import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import org.swim2d.search.GenerationStats;

/**
 * A run's convergence: the best cost found so far against the evaluations spent, its restarts laid end to end
 * (their evaluations add up), from history.csv's rows.
 *
 * @param evaluations evaluations spent after each generation, increasing
 * @param best best-so-far cost after each generation, non-increasing; for a run of requirements the best
 *     feasible objective, NaN until a restart's best met every requirement
 */
record Convergence(double[] evaluations, double[] best) {
  /** From history.csv's rows (ordered by restart, then generation). */
  public static Convergence of(List<GenerationStats> rows) {
    double[] e = new double[rows.size()];
    double[] b = new double[rows.size()];
    int restart = Integer.MIN_VALUE;
    double offset = 0;
    double last = 0;
    double best = Double.POSITIVE_INFINITY;
    for (int i = 0; i < rows.size(); i++) {
      GenerationStats g = rows.get(i);
      if (g.restart() != restart) {
        offset += last;
        restart = g.restart();
      }
      last = g.evaluations();
      if (g.feasible()) { // a best that misses a requirement is no best so far
        best = Math.min(best, g.best());
      }
      e[i] = offset + g.evaluations();
      b[i] = best == Double.POSITIVE_INFINITY ? Double.NaN : best;
    }
    return new Convergence(e, b);
  }

  /** The best-so-far cost once {@code spent} evaluations are done (the first row's before that). */
  public double bestAt(double spent) {
    double b = best.length == 0 ? Double.NaN : best[0];
    for (int i = 0; i < evaluations.length && evaluations[i] <= spent; i++) {
      b = best[i];
    }
    return b;
  }

  /** Evaluations of the last row, 0 if none. */
  public double total() {
    return evaluations.length == 0 ? 0 : evaluations[evaluations.length - 1];
  }

  /** The median over {@code runs} of the best so far, at every evaluation count any run recorded. */
  public static Convergence median(List<Convergence> runs) {
    TreeSet<Double> at = new TreeSet<>();
    for (Convergence r : runs) {
      for (double x : r.evaluations) {
        at.add(x);
      }
    }
    List<Double> xs = new ArrayList<>(at);
    double[] x = new double[xs.size()];
    double[] m = new double[xs.size()];
    for (int i = 0; i < x.length; i++) {
      x[i] = xs.get(i);
      double spent = x[i];
      double[] v = runs.stream().mapToDouble(r -> r.bestAt(spent)).filter(d -> !Double.isNaN(d)).toArray();
      m[i] = v.length == 0 ? Double.NaN : Quartiles.of(v).median(); // over the runs feasible by then
    }
    return new Convergence(x, m);
  }
}
