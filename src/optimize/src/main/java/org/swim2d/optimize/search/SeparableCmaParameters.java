package org.swim2d.optimize.search;

import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * The strategy parameters of separable CMA-ES as Hansen's Java CMA-ES 0.99.40 sets them by default
 * ({@code cma.CMAParameters.supplementRemainders}), which is what the original program ran with
 * (docs/original.md section 8). Written from the published formulas, not from that source; "tutorial" is Hansen,
 * The CMA Evolution Strategy: A Tutorial (arXiv:1604.00772), whose current defaults differ in weights, c_c, c_1
 * and c_mu.
 *
 * <p>For n = 7 and λ = 9 (the paddle): μ = 4, μ_eff = 2.84 (the original printed "(4,9)-CMA-ES(mu_eff=2.8)"),
 * c_σ = 0.377, d_σ = 1.342 with a 200-generation cap, c_c = 0.364, c_cov = 0.0461, c_cov,sep = 0.131.
 *
 * @param dimension n
 * @param lambda offspring per generation λ
 * @param mu parents μ = floor(λ / 2)
 * @param weights recombination weights w_i ∝ ln(μ + 1) − ln i, i = 1..μ, summing to 1 (the tutorial's current
 *     default is ln((λ + 1) / 2) − ln i)
 * @param mueff variance-effective selection mass μ_eff = 1 / Σ w_i²
 * @param cs cumulation constant of the step-size path, c_σ = (μ_eff + 2) / (n + μ_eff + 3) (tutorial eq. 55)
 * @param damps step-size damping d_σ = (1 + 2 max(0, sqrt((μ_eff − 1) / (n + 1)) − 1)) · max(0.3, 1 − n /
 *     (1e-6 + G)) + c_σ, G the generation cap: the tutorial's eq. 55 times 0.99.40's short-run factor
 * @param cc cumulation constant of the covariance path, c_c = 4 / (n + 4) (the tutorial's older default)
 * @param mucov μ_cov = μ_eff
 * @param ccov the older combined learning rate c_cov = 2 / (n + 1.41)² / μ_cov + (1 − 1 / μ_cov) · min(1,
 *     (2 μ_eff − 1) / ((n + 2)² + μ_eff)) (Hansen and Kern 2004)
 * @param ccovSep the separable rate c_cov,sep = min(1, c_cov (n + 1.5) / 3) (Ros and Hansen 2008)
 * @param c1 its rank-one part, min(1, c_cov,sep / μ_cov)
 * @param cmu its rank-μ part, min(1 − c1, c_cov,sep (1 − 1 / μ_cov))
 * @param chiN E‖N(0, I)‖ ≈ sqrt(n) (1 − 1 / (4n) + 1 / (21 n²))
 * @param hsigThreshold h_σ = 1 while ‖p_σ‖ / sqrt(1 − (1 − c_σ)^(2g)) / chiN is below 1.4 + 2 / (n + 1)
 */
record SeparableCmaParameters(
    int dimension, int lambda, int mu, List<Double> weights, double mueff, double cs, double damps, double cc,
    double mucov, double ccov, double ccovSep, double c1, double cmu, double chiN, double hsigThreshold) {

  SeparableCmaParameters {
    weights = List.copyOf(Objects.requireNonNull(weights, "weights"));
    if (dimension < 1 || lambda < 2 || mu < 1 || mu > lambda || weights.size() != mu) {
      throw new IllegalArgumentException("inconsistent CMA-ES parameters: n " + dimension + ", lambda " + lambda
          + ", mu " + mu + ", " + weights.size() + " weights");
    }
  }

  /** The defaults for dimension n, population λ and a cap of {@code iterations} generations. */
  static SeparableCmaParameters of(int dimension, int lambda, int iterations) {
    if (dimension < 1 || lambda < 2 || iterations < 1) {
      throw new IllegalArgumentException("need n >= 1, lambda >= 2 and iterations >= 1, was " + dimension + ", "
          + lambda + ", " + iterations);
    }
    double n = dimension;
    int mu = lambda / 2;
    double[] w = new double[mu];
    double sum = 0;
    for (int i = 0; i < mu; i++) {
      w[i] = Math.log(mu + 1) - Math.log(i + 1);
      sum += w[i];
    }
    double squares = 0;
    for (int i = 0; i < mu; i++) {
      w[i] /= sum;
      squares += w[i] * w[i];
    }
    double mueff = 1 / squares;
    double cs = (mueff + 2) / (n + mueff + 3);
    // The cap of the original's runs is the generation count (no evaluation budget), so
    // min(stopMaxIter, stopMaxFunEvals / lambda) is the cap itself.
    double damps = (1 + 2 * Math.max(0, Math.sqrt((mueff - 1) / (n + 1)) - 1))
        * Math.max(0.3, 1 - n / (1e-6 + iterations)) + cs;
    double cc = 4 / (n + 4);
    double mucov = mueff;
    double ccov = 2 / (n + 1.41) / (n + 1.41) / mucov
        + (1 - 1 / mucov) * Math.min(1, (2 * mueff - 1) / (mueff + (n + 2) * (n + 2)));
    double ccovSep = Math.min(1, ccov * (n + 1.5) / 3);
    double c1 = Math.min(1, ccovSep / mucov);
    double cmu = Math.min(1 - c1, ccovSep * (1 - 1 / mucov));
    double chiN = Math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
    double hsigThreshold = 1.4 + 2 / (n + 1);
    return new SeparableCmaParameters(dimension, lambda, mu, Arrays.stream(w).boxed().toList(), mueff,
        cs, damps, cc, mucov, ccov, ccovSep, c1, cmu, chiN, hsigThreshold);
  }

  /** The weights as an array (a fresh copy). */
  double[] weightArray() {
    return weights.stream().mapToDouble(Double::doubleValue).toArray();
  }

  /**
   * Length of the history of generation-best costs the TolFun tests look at: 10 + floor(30 n / λ) (33 for the
   * paddle).
   */
  int historyLength() {
    return 10 + (int) (30.0 * dimension / lambda);
  }
}
