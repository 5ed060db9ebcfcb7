package org.swim2d.report;

import java.io.IOException;
import java.util.List;
import java.util.Locale;
import org.swim2d.optimize.run.RunJson;

/**
 * The benchmark table of scripts/tadpole-highiters.sh: every run of the sweep folder's groups, seed by seed, with
 * the replayed cost, final x and mean speed, the optimizer's wall time (run.json) and whether the run ends within
 * {@code within} m of the goal {@code x}; then how many do.
 */
final class GoalTable {
  private GoalTable() {}

  /**
   * The table and its last line, e.g. {@code 5 of 5 runs reach |x - 5| <= 0.01 m; 24.1 s of optimizer wall time}.
   */
  public static String render(List<RunGroup> groups, double x, double within) throws IOException {
    StringBuilder b = new StringBuilder();
    b.append(String.format(Locale.ROOT, "%-5s %-12s %-10s %-10s %-8s %s%n", "seed", "cost", "final_x", "mean_v",
        "wall_s", "hit"));
    int hits = 0;
    int total = 0;
    double wall = 0;
    for (RunGroup g : groups) {
      if (groups.size() > 1) {
        b.append(g.key()).append('\n');
      }
      for (SeedRun r : g.runs()) {
        Evaluation e = r.evaluation();
        boolean hit = Math.abs(e.finalX() - x) <= within;
        double seconds = RunJson.read(r.dir()).times().wallSeconds();
        hits += hit ? 1 : 0;
        total++;
        wall += seconds;
        b.append(String.format(Locale.ROOT, "%-5d %-12s %-10.4f %-10.3f %-8.1f %s%n", r.seed(),
            fourDigits(e.cost()), e.finalX(), e.meanSpeed(), seconds, hit ? "yes" : "no"));
      }
    }
    b.append(String.format(Locale.ROOT, "%d of %d runs reach |x - %s| <= %s m; %.1f s of optimizer wall time%n",
        hits, total, plain(x), plain(within), wall));
    return b.toString();
  }

  /**
   * Four significant digits as C's {@code printf %.4g} writes them (the script's column): {@code 0.0002227},
   * {@code 0.00149}, {@code 12.5}, {@code 1.2e-05}.
   */
  static String fourDigits(double v) {
    if (v == 0 || !Double.isFinite(v)) {
      return v == 0 ? "0" : Double.toString(v);
    }
    java.math.BigDecimal b = new java.math.BigDecimal(v).round(new java.math.MathContext(4));
    int exponent = b.precision() - b.scale() - 1;
    if (exponent < -4 || exponent >= 4) {
      String[] m = String.format(Locale.ROOT, "%.3e", v).split("e");
      String mantissa = m[0].contains(".") ? m[0].replaceFirst("0+$", "").replaceFirst("\\.$", "") : m[0];
      int e = Integer.parseInt(m[1]);
      return mantissa + (e < 0 ? "e-" : "e+") + (Math.abs(e) < 10 ? "0" : "") + Math.abs(e);
    }
    return b.stripTrailingZeros().toPlainString();
  }

  /** {@code 5}, {@code 0.01}: a bound as it was given. */
  private static String plain(double v) {
    return new java.math.BigDecimal(Double.toString(v)).stripTrailingZeros().toPlainString();
  }
}
