package org.swim2d.report;

import java.util.Locale;

/** Number formatting for the results document: about four significant digits, plain or scientific. */
final class Numbers {
  private Numbers() {}

  /** {@code 266}, {@code 0.5612}, {@code 4.77e-4}, {@code 1.2e+05}; "n/a" for NaN, "0" for zero. */
  public static String format(double v) {
    if (Double.isNaN(v)) {
      return "n/a";
    }
    if (v == 0) {
      return "0";
    }
    double a = Math.abs(v);
    if (a >= 1e5 || a < 1e-3) {
      return String.format(Locale.ROOT, "%.2e", v).replaceAll("e([+-])0*(\\d)", "e$1$2");
    }
    if (a >= 1000) {
      return String.format(Locale.ROOT, "%.0f", v);
    }
    if (a >= 100) {
      return String.format(Locale.ROOT, "%.1f", v);
    }
    if (a >= 10) {
      return String.format(Locale.ROOT, "%.2f", v);
    }
    return String.format(Locale.ROOT, "%.3f", v);
  }
}
