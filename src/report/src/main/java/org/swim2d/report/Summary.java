package org.swim2d.report;

import java.util.Arrays;
import java.util.List;

/**
 * Median and range of a few values (one per seed).
 *
 * @param median the middle value; the mean of the two middle ones for an even count
 * @param min smallest value
 * @param max largest value
 * @param count how many values
 */
record Summary(double median, double min, double max, int count) {
  /** The summary of {@code values}, which must not be empty. */
  public static Summary of(List<Double> values) {
    if (values.isEmpty()) {
      throw new IllegalArgumentException("no values to summarise");
    }
    double[] v = values.stream().mapToDouble(Double::doubleValue).sorted().toArray();
    int n = v.length;
    double median = n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
    return new Summary(median, v[0], v[n - 1], n);
  }

  /** The summary of {@code values}. */
  public static Summary of(double... values) {
    return of(Arrays.stream(values).boxed().toList());
  }

  /** "median (min to max)" with {@code Numbers.format}. */
  public String text() {
    return Numbers.format(median) + " (" + Numbers.format(min) + " to " + Numbers.format(max) + ")";
  }
}
