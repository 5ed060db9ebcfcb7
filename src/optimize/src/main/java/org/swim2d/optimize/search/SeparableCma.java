package org.swim2d.optimize.search;

import java.util.Arrays;
import java.util.Comparator;
import java.util.Optional;
import java.util.stream.IntStream;
import org.apache.commons.math3.random.RandomGenerator;

/**
 * Separable (diagonal) CMA-ES with the update rules of Hansen's Java CMA-ES 0.99.40 as the original ran it:
 * {@code diagonalCovarianceMatrix = 1}, so C = diag(c_1..c_n) for the whole run (Ros and Hansen 2008, "A simple
 * modification in CMA-ES achieving linear time and space complexity"). An ask/tell loop: {@link #sample()} a
 * generation, evaluate it, {@link #update} with the costs, ask {@link #converged()}.
 *
 * <p>Equations cite Hansen's tutorial (arXiv:1604.00772) with C diagonal, so B = I and D = sqrt(diag C).
 * What 0.99.40 does differently from Commons Math 3.6.1: weights ln(μ + 1) − ln i, c_c = 4 / (n + 4), the older
 * c_cov, no cap on the step-size change, the h_σ threshold 1.4 + 2 / (n + 1), the flat-fitness kick on best ==
 * median, and the initial mean is not evaluated ({@link SeparableCmaParameters}).
 *
 * @implNote Not thread-safe: one instance per restart. The only randomness is {@code random.nextGaussian()},
 *     λ·n draws a generation in the order (offspring, coordinate), so a seeded generator gives a reproducible run.
 */
final class SeparableCma {
  /** TolFun of the original's properties file: range of recent and current costs. */
  static final double TOL_FUN = 1e-12;
  /** TolFunHist: range of the history of generation-best costs. */
  static final double TOL_FUN_HIST = 1e-13;
  /** TolX is max(0, 1e-11 σ_0). */
  static final double TOL_X_FACTOR = 1e-11;
  /** TolUpX: σ max sqrt(c_i) above 1000 σ_0. */
  static final double TOL_UP_X_FACTOR = 1000;
  /** ConditionNumber: cond(C) = (max D / min D)² above 1e14. */
  static final double MAX_CONDITION = 1e14;

  private final SeparableCmaParameters p;
  private final double[] weights;
  private final RandomGenerator random;
  private final int n;
  private final double initialSigma;
  private final double[] mean;
  private double sigma;
  private final double[] c; // the diagonal of C
  private final double[] d; // sqrt(c)
  private final double[] pc;
  private final double[] ps;
  private final double[] history; // best cost of recent generations, newest first, zero-initialised as 0.99.40
  private int generation; // generations sampled so far (0.99.40's countiter)
  private double[] sorted; // the last updated generation's costs, ascending
  private double[][] population; // the last sampled generation

  SeparableCma(SeparableCmaParameters parameters, double[] start, double sigma, RandomGenerator random) {
    this.p = parameters;
    this.n = parameters.dimension();
    if (start.length != n || !(sigma > 0) || !Double.isFinite(sigma)) {
      throw new IllegalArgumentException("start has " + start.length + " values for n " + n + ", sigma " + sigma);
    }
    this.weights = parameters.weightArray();
    this.random = random;
    this.initialSigma = sigma;
    this.sigma = sigma;
    this.mean = start.clone();
    this.c = new double[n];
    this.d = new double[n];
    Arrays.fill(c, 1);
    Arrays.fill(d, 1);
    this.pc = new double[n];
    this.ps = new double[n];
    this.history = new double[parameters.historyLength()];
  }

  /** The current distribution mean m. */
  double[] mean() {
    return mean.clone();
  }

  /** The current step size σ (after {@link #sample()}: the one the generation was sampled with). */
  double sigma() {
    return sigma;
  }

  /** Generations sampled so far. */
  int generation() {
    return generation;
  }

  /**
   * λ new candidates x_k = m + σ D z_k, z_k ~ N(0, I) (tutorial eq. 40 with B = I). Before sampling, the
   * previous generation gets 0.99.40's numeric corrections ({@link #correctNumerics()}).
   */
  double[][] sample() {
    if (generation > 0) {
      correctNumerics();
    }
    generation++;
    population = new double[p.lambda()][n];
    for (int k = 0; k < p.lambda(); k++) {
      for (int i = 0; i < n; i++) {
        population[k][i] = mean[i] + sigma * d[i] * random.nextGaussian();
      }
    }
    return population;
  }

  /** Updates m, the paths, C and σ from the costs of the last sampled generation (lower is better). */
  void update(double[] costs) {
    if (population == null || costs.length != p.lambda()) {
      throw new IllegalStateException("update needs the " + p.lambda() + " costs of a sampled generation");
    }
    // Rank by cost; a stable sort, so ties keep sampling order (0.99.40 sorts with Arrays.sort on objects).
    int[] order = IntStream.range(0, p.lambda()).boxed()
        .sorted(Comparator.comparingDouble(k -> costs[k])).mapToInt(Integer::intValue).toArray();
    sorted = new double[p.lambda()];
    for (int k = 0; k < p.lambda(); k++) {
      sorted[k] = costs[order[k]];
    }
    System.arraycopy(history, 0, history, 1, history.length - 1);
    history[0] = sorted[0];

    // Recombination, m' = Σ w_i x_{i:λ} (tutorial eq. 41, c_m = 1).
    double[] old = mean.clone();
    for (int i = 0; i < n; i++) {
      double m = 0;
      for (int j = 0; j < p.mu(); j++) {
        m += weights[j] * population[order[j]][i];
      }
      mean[i] = m;
    }
    double[] step = new double[n]; // sqrt(μ_eff) (m' − m) / σ
    for (int i = 0; i < n; i++) {
      step[i] = Math.sqrt(p.mueff()) * (mean[i] - old[i]) / sigma;
    }

    // Step-size path, p_σ ← (1 − c_σ) p_σ + sqrt(c_σ (2 − c_σ)) C^(-1/2) step (tutorial eq. 43).
    double cs = p.cs();
    double psNorm2 = 0;
    for (int i = 0; i < n; i++) {
      ps[i] = (1 - cs) * ps[i] + Math.sqrt(cs * (2 - cs)) * step[i] / d[i];
      psNorm2 += ps[i] * ps[i];
    }
    double psNorm = Math.sqrt(psNorm2);

    // h_σ stalls p_c while p_σ is long (tutorial eq. 45 with 0.99.40's threshold 1.4 + 2 / (n + 1)).
    boolean hsig = psNorm / Math.sqrt(1 - Math.pow(1 - cs, 2.0 * generation)) / p.chiN() < p.hsigThreshold();
    double cc = p.cc();
    for (int i = 0; i < n; i++) {
      pc[i] = (1 - cc) * pc[i] + (hsig ? Math.sqrt(cc * (2 - cc)) * step[i] : 0);
    }

    // C ← (1 − c1 − cμ) C + c1 (p_c p_cᵀ + (1 − h_σ) c_c (2 − c_c) C) + cμ Σ w_i y_i y_iᵀ, y_i = (x_{i:λ} − m) / σ,
    // the diagonal only (tutorial eq. 47 before its negative weights; 0.99.40's adaptC2).
    double c1 = p.c1();
    double cmu = p.cmu();
    double stall = hsig ? 0 : cc * (2 - cc);
    for (int i = 0; i < n; i++) {
      double rankMu = 0;
      for (int j = 0; j < p.mu(); j++) {
        double y = (population[order[j]][i] - old[i]) / sigma;
        rankMu += weights[j] * y * y;
      }
      c[i] = (1 - c1 - cmu) * c[i] + c1 * (pc[i] * pc[i] + stall * c[i]) + cmu * rankMu;
      d[i] = Math.sqrt(c[i]);
    }

    // σ ← σ exp((c_σ / d_σ) (‖p_σ‖ / E‖N(0, I)‖ − 1)) (tutorial eq. 44), uncapped as in 0.99.40.
    sigma *= Math.exp((psNorm / p.chiN() - 1) * cs / p.damps());
  }

  /**
   * 0.99.40's testAndCorrectNumerics, run before each new sample. A flat generation (best cost == median cost,
   * index floor(λ / 2) of the ranked costs) multiplies σ by exp(0.2 + c_σ / d_σ); and the scale of C is moved
   * into σ when max D &lt; 1e-6 or min D &gt; 1e4 (only the representation changes, not the distribution).
   */
  private void correctNumerics() {
    if (sorted[0] == sorted[p.lambda() / 2]) {
      sigma *= Math.exp(0.2 + p.cs() / p.damps());
    }
    double maxD = Arrays.stream(d).max().orElseThrow();
    double minD = Arrays.stream(d).min().orElseThrow();
    double fac = maxD < 1e-6 ? 1 / maxD : minD > 1e4 ? 1 / minD : 1;
    if (fac != 1) {
      sigma /= fac;
      for (int i = 0; i < n; i++) {
        pc[i] *= fac;
        d[i] *= fac;
        c[i] *= fac * fac;
      }
    }
  }

  /**
   * The first of 0.99.40's own stop tests that holds after an update, by its name (the original's properties:
   * TolFun 1e-12, TolFunHist 1e-13, TolX 0 with factor 1e-11, TolUpX factor 1000; then the condition number
   * and the no-effect tests). The generation cap and the stop cost are the caller's.
   */
  Optional<String> converged() {
    if (sorted == null) {
      return Optional.empty();
    }
    double histMax = Arrays.stream(history).max().orElseThrow();
    double histMin = Arrays.stream(history).min().orElseThrow();
    if (generation > 1
        && Math.max(histMax, sorted[sorted.length - 1]) - Math.min(histMin, sorted[0]) <= TOL_FUN) {
      return Optional.of("TolFun");
    }
    if (generation > history.length && histMax - histMin <= TOL_FUN_HIST) {
      return Optional.of("TolFunHist");
    }
    double maxD = Arrays.stream(d).max().orElseThrow();
    double minD = Arrays.stream(d).min().orElseThrow();
    double tolX = TOL_X_FACTOR * initialSigma;
    double maxPc = Arrays.stream(pc).map(Math::abs).max().orElseThrow();
    if (sigma * maxD < tolX && sigma * maxPc < tolX) {
      return Optional.of("TolX");
    }
    if (sigma * maxD > TOL_UP_X_FACTOR * initialSigma) {
      return Optional.of("TolUpX");
    }
    if (maxD / minD > Math.sqrt(MAX_CONDITION)) {
      return Optional.of("ConditionNumber");
    }
    int axis = generation % n; // one principal axis per generation; with B = I the axes are the coordinates
    if (mean[axis] == mean[axis] + 0.1 * sigma * d[axis]) {
      return Optional.of("NoEffectAxis");
    }
    for (int i = 0; i < n; i++) {
      if (mean[i] == mean[i] + 0.2 * sigma * d[i]) {
        return Optional.of("NoEffectCoordinate");
      }
    }
    return Optional.empty();
  }
}
