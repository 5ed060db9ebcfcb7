package org.swim2d.optimize.sweep;

import java.util.Arrays;

/**
 * Median, quartiles and range of a cell's values over its seeds. Quantiles are linearly interpolated: Q(p) is at
 * rank 1 + p (n - 1) of the sorted values (Hyndman and Fan's type 7, R's and NumPy's default), so the median of
 * an even count is the mean of the two middle values.
 *
 * @param n how many values (NaN values are left out)
 */
public record Quartiles(double median, double q1, double q3, double min, double max, int n) {
  /** The quartiles of {@code values}, NaN ones left out; all NaN with n = 0 if none is left. */
  public static Quartiles of(double[] values) {
    double[] v = Arrays.stream(values).filter(d -> !Double.isNaN(d)).sorted().toArray();
    if (v.length == 0) {
      return new Quartiles(Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, 0);
    }
    return new Quartiles(q(v, 0.5), q(v, 0.25), q(v, 0.75), v[0], v[v.length - 1], v.length);
  }

  private static double q(double[] sorted, double p) {
    double r = p * (sorted.length - 1);
    int lo = (int) Math.floor(r);
    if (lo + 1 >= sorted.length) {
      return sorted[sorted.length - 1];
    }
    return sorted[lo] + (r - lo) * (sorted[lo + 1] - sorted[lo]);
  }
}
