package org.swim2d.control;

import java.util.List;

/**
 * Eq. 6: {@code q_r(Phi) = sum_k c_k Phi^k} (the paper's printed "c_2 c_n Phi^2" is a typo, docs/original.md
 * section 4.4).
 *
 * @param coefficients c_0, c_1, ..., c_n
 */
record PolynomialTrajectory(List<Double> coefficients) implements Trajectory {
  public PolynomialTrajectory {
    coefficients = List.copyOf(coefficients);
  }

  @Override
  public double target(double phi) {
    double q = 0; // Horner
    for (int k = coefficients.size() - 1; k >= 0; k--) {
      q = q * phi + coefficients.get(k);
    }
    return q;
  }
}
