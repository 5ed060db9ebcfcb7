package org.swim2d.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.apache.commons.math3.linear.EigenDecomposition;
import org.apache.commons.math3.linear.MatrixUtils;
import org.apache.commons.math3.linear.RealMatrix;

/**
 * CMA-ES as Hansen's Java CMA-ES 0.99.40 runs it ({@code CMAEvolutionStrategy}), the optimizer of the original
 * program, as an {@link Engine}: {@link #ask()} for λ candidates, evaluate them anywhere (in parallel),
 * {@link #tell(double[])} their costs, ask {@link #stop()}; at the end evaluate the final mean
 * ({@link #finalCandidate()}, {@link #tellFinal(double)}). With the same seed it samples the same candidates and
 * reaches the same distribution as the library, bit for bit: its randomness is {@code new java.util.Random(seed).nextGaussian()}
 * ({@link JavaRandom}), drawn candidate by candidate and coordinate by coordinate, and every update is computed
 * with the library's floating-point expressions in its order (checked against traces of the library itself, in
 * the test resources; docs/optimizer.md).
 *
 * <p>Diagonal mode ({@code diagonalCovarianceMatrix = 1}, the original's) is separable CMA-ES (Ros and Hansen
 * 2008): B = I, D = sqrt(diag C). The full mode adapts the whole matrix and takes its eigendecomposition from
 * Commons Math every generation (0.99.40 postpones it by a measured time budget, which cannot be
 * reproduced; that mode is not traced). Equations cite Hansen's tutorial (arXiv:1604.00772).
 *
 * <p>What 0.99.40 does, beside the tutorial: the diagonal C forgets at the separable rate c_cov,sep but learns at
 * c_cov (rank-one c_cov / μ_cov, rank-μ c_cov (1 − 1 / μ_cov)); D, the flat-fitness kick (σ ·= exp(0.2 + c_σ /
 * d_σ) when the best and the ⌈λ/2⌉-th cost are equal) and the rescaling of C are applied when the next
 * generation is sampled, so the stop tests after an update see σ and D before them; the initial mean is not
 * evaluated; the final mean's evaluation counts and may become the best.
 *
 * @implNote Not thread-safe: one instance per restart, driven by one thread.
 */
public final class HansenCma implements Engine {
  /** How the words of a TolUpX stop begin (Hansen's wording; run folders record the words). */
  public static final String TOL_UP_X_WORDS = "TolUpX:";

  private final CmaParameters p;
  private final CmaOptions options;
  private final int n;
  private final int lambda;
  private final boolean diagonal;
  private final double[] weights;
  private final JavaRandom random;
  private final double startSigma; // every coordinate starts with the same sigma: maxstartsigma = minstartsigma

  private final double[] xmean;
  private final double[] xold;
  private final double[] pc;
  private final double[] ps;
  private final double[] diagD;
  private final double[][] c; // lower triangle used; only the diagonal in diagonal mode
  private final double[][] b; // eigenvectors as columns; null in diagonal mode
  private final double[] bdz;
  private final double[] artmp;
  private final double[] history; // generation-best costs, newest first, zero-initialised as 0.99.40
  private final double[][] arx;
  private double[] ranked = new double[0]; // the last update's costs, ascending (fit.fitness)
  private int[] order = new int[0]; // the last update's candidate indices by rank (fit.raw[k].i)
  private double sigma;
  private double maxSqrtDiagC;
  private long countIter;
  private long countEval;
  private boolean sampled;
  private double bestCost = Double.NaN;
  private long bestEval;
  private double[] bestX;
  private double meanCost = Double.NaN;

  /**
   * A fresh start at {@code start} with step size {@code sigma} and C = I.
   *
   * @param random the only randomness, {@code new JavaRandom(seed)} to sample as the library seeded with seed
   */
  public HansenCma(CmaParameters parameters, CmaOptions options, double[] start, double sigma, boolean diagonal,
      JavaRandom random) {
    this.p = Objects.requireNonNull(parameters, "parameters");
    this.options = Objects.requireNonNull(options, "options");
    this.n = p.dimension();
    this.lambda = p.lambda();
    if (start.length != n || !(sigma > 0) || !Double.isFinite(sigma)) {
      throw new IllegalArgumentException("start has " + start.length + " values for n " + n + ", sigma " + sigma);
    }
    this.diagonal = diagonal;
    this.weights = p.weightArray();
    this.random = Objects.requireNonNull(random, "random");
    this.startSigma = sigma;
    this.sigma = sigma;
    this.xmean = start.clone();
    this.xold = new double[n];
    this.pc = new double[n];
    this.ps = new double[n];
    this.diagD = new double[n];
    this.c = new double[n][n];
    this.b = diagonal ? null : new double[n][n];
    for (int i = 0; i < n; ++i) {
      diagD[i] = 1;
      c[i][i] = 1;
      if (b != null) {
        b[i][i] = 1;
      }
    }
    this.maxSqrtDiagC = 1;
    this.bdz = new double[n];
    this.artmp = new double[n];
    this.history = new double[p.historyLength()];
    this.arx = new double[lambda][n];
  }

  public CmaParameters parameters() {
    return p;
  }

  public CmaOptions options() {
    return options;
  }

  @Override
  public int dimension() {
    return n;
  }

  @Override
  public int population() {
    return lambda;
  }

  /** Generations sampled so far (0.99.40's countiter): between generations, those told. */
  @Override
  public long iteration() {
    return countIter;
  }

  /** Evaluations told so far, the final mean's included (counteval). */
  @Override
  public long evaluations() {
    return countEval;
  }

  /** The step size σ: after {@link #ask()}, the one this generation was sampled with. */
  @Override
  public double sigma() {
    return sigma;
  }

  /** The distribution mean m (a copy). */
  @Override
  public double[] mean() {
    return xmean.clone();
  }

  /** The square roots of C's eigenvalues as last computed, when the last generation was sampled (a copy). */
  public double[] diagD() {
    return diagD.clone();
  }

  /** The best cost told so far (NaN before the first update): of a generation's best or of the final mean. */
  @Override
  public double bestValue() {
    return bestCost;
  }

  /** The evaluation (1-based, in telling order) that gave {@link #bestValue()}; 0 before the first update. */
  public long bestEvaluation() {
    return bestEval;
  }

  /** The vector of {@link #bestValue()} (a copy); null before the first update. */
  @Override
  public double[] bestX() {
    return bestX == null ? null : bestX.clone();
  }

  /** The cost told by {@link #tellFinal}, NaN before. */
  public double meanCost() {
    return meanCost;
  }

  /** The last update's costs in ascending order (empty before the first update). */
  public double[] rankedCosts() {
    return ranked.clone();
  }

  /**
   * λ new candidates x_k = m + σ B D z_k, z_k ~ N(0, I) (tutorial eq. 40), drawn candidate by candidate and
   * coordinate by coordinate. After an update it first refreshes B and D from C and applies 0.99.40's numeric
   * corrections (flat fitness, rescaling), in that order.
   *
   * @return a fresh λ × n array the caller may keep
   */
  @Override
  public double[][] ask() {
    if (sampled) {
      throw new IllegalStateException("ask() twice without tell()");
    }
    if (countIter > 0) {
      eigendecomposition();
      testAndCorrectNumerics();
    }
    ++countIter;
    for (int k = 0; k < lambda; ++k) {
      if (diagonal) {
        for (int i = 0; i < n; ++i) {
          arx[k][i] = xmean[i] + sigma * diagD[i] * random.nextGaussian();
        }
      } else {
        for (int i = 0; i < n; ++i) {
          artmp[i] = diagD[i] * random.nextGaussian();
        }
        for (int i = 0; i < n; ++i) {
          double sum = 0;
          for (int j = 0; j < n; ++j) {
            sum += b[i][j] * artmp[j];
          }
          arx[k][i] = xmean[i] + sigma * sum;
        }
      }
    }
    sampled = true;
    double[][] copy = new double[lambda][];
    for (int k = 0; k < lambda; ++k) {
      copy[k] = arx[k].clone();
    }
    return copy;
  }

  /**
   * Updates m, the paths, C and σ from the costs of the sampled generation, in sampling order (lower is better).
   *
   * @return true: every tell completes a generation
   */
  @Override
  public boolean tell(double[] costs) {
    if (!sampled) {
      throw new IllegalStateException("tell() needs a sampled generation");
    }
    if (costs.length != lambda) {
      throw new IllegalArgumentException(costs.length + " costs for a population of " + lambda);
    }
    for (double v : costs) {
      if (Double.isNaN(v)) {
        throw new IllegalArgumentException("a cost is NaN");
      }
    }
    sampled = false;
    countEval += lambda;

    // Rank: by cost, ties by sampling index (0.99.40's IntDouble comparator).
    Integer[] idx = new Integer[lambda];
    for (int k = 0; k < lambda; ++k) {
      idx[k] = k;
    }
    Arrays.sort(idx, (x, y) -> costs[x] < costs[y] ? -1 : costs[x] > costs[y] ? 1 : Integer.compare(x, y));
    order = new int[lambda];
    ranked = new double[lambda];
    for (int k = 0; k < lambda; ++k) {
      order[k] = idx[k];
      ranked[k] = costs[idx[k]];
    }
    System.arraycopy(history, 0, history, 1, history.length - 1);
    history[0] = ranked[0];
    updateBestEver(arx[order[0]], ranked[0], countEval - lambda + order[0] + 1);

    // Recombination m' = Σ w_i x_{i:λ} (eq. 41) and BDz = sqrt(μ_eff) (m' − m) / σ.
    double sqrtMueff = Math.sqrt(p.mueff());
    for (int i = 0; i < n; ++i) {
      xold[i] = xmean[i];
      xmean[i] = 0.;
      for (int k = 0; k < p.mu(); ++k) {
        xmean[i] += weights[k] * arx[order[k]][i];
      }
      bdz[i] = sqrtMueff * (xmean[i] - xold[i]) / sigma;
    }

    // Step-size path p_σ ← (1 − c_σ) p_σ + sqrt(c_σ (2 − c_σ)) B D⁻¹ Bᵀ BDz (eq. 43).
    double cs = p.cs();
    if (diagonal) {
      for (int i = 0; i < n; ++i) {
        ps[i] = (1. - cs) * ps[i] + Math.sqrt(cs * (2. - cs)) * bdz[i] / diagD[i];
      }
    } else {
      for (int i = 0; i < n; ++i) {
        double sum = 0.;
        for (int j = 0; j < n; ++j) {
          sum += b[j][i] * bdz[j];
        }
        artmp[i] = sum / diagD[i];
      }
      for (int i = 0; i < n; ++i) {
        double sum = 0.;
        for (int j = 0; j < n; ++j) {
          sum += b[i][j] * artmp[j];
        }
        ps[i] = (1. - cs) * ps[i] + Math.sqrt(cs * (2. - cs)) * sum;
      }
    }
    double psxps = 0;
    for (int i = 0; i < n; ++i) {
      psxps += ps[i] * ps[i];
    }

    // h_σ stalls p_c while p_σ is long (eq. 45 with 0.99.40's threshold 1.4 + 2 / (n + 1)).
    int hsig = 0;
    if (Math.sqrt(psxps) / Math.sqrt(1. - Math.pow(1. - cs, 2. * countIter)) / p.chiN() < 1.4 + 2. / (n + 1.)) {
      hsig = 1;
    }
    double cc = p.cc();
    for (int i = 0; i < n; ++i) {
      pc[i] = (1. - cc) * pc[i] + hsig * Math.sqrt(cc * (2. - cc)) * bdz[i];
    }

    adaptC(hsig);

    // σ ← σ exp((c_σ / d_σ) (‖p_σ‖ / E‖N(0, I)‖ − 1)) (eq. 44), uncapped as in 0.99.40.
    sigma *= Math.exp(((Math.sqrt(psxps) / p.chiN()) - 1) * cs / p.damps());
    return true;
  }

  /**
   * C ← forget·C + c1 (p_c p_cᵀ + (1 − h_σ) c_c (2 − c_c) C) + cμ Σ w_i y_i y_iᵀ, y_i = (x_{i:λ} − m) / σ (eq. 47
   * without negative weights), summed onto C term by term as 0.99.40 does.
   */
  private void adaptC(int hsig) {
    double ccov1 = Math.min(p.ccov() * (1. / p.mucov()), 1.);
    double ccovmu = Math.min(p.ccov() * (1 - 1. / p.mucov()), 1. - ccov1);
    double forget;
    if (diagonal) {
      double sep1 = Math.min(p.ccovSep() * (1. / p.mucov()), 1.);
      double sepmu = Math.min(p.ccovSep() * (1 - 1. / p.mucov()), 1. - sep1);
      forget = 1 - sep1 - sepmu;
    } else {
      forget = 1 - ccov1 - ccovmu;
    }
    double stall = (1 - hsig) * p.cc() * (2. - p.cc());
    for (int i = 0; i < n; ++i) {
      for (int j = diagonal ? i : 0; j <= i; ++j) {
        c[i][j] = forget * c[i][j] + ccov1 * (pc[i] * pc[j] + stall * c[i][j]);
        for (int k = 0; k < p.mu(); ++k) {
          c[i][j] += ccovmu * weights[k] * (arx[order[k]][i] - xold[i]) * (arx[order[k]][j] - xold[j])
              / sigma / sigma;
        }
      }
    }
    double max = c[0][0];
    for (int i = 1; i < n; ++i) {
      max = Math.max(max, c[i][i]);
    }
    maxSqrtDiagC = Math.sqrt(max);
  }

  /** D (and B) from C: sqrt of the diagonal, or a symmetric eigendecomposition in full mode. */
  private void eigendecomposition() {
    if (diagonal) {
      for (int i = 0; i < n; ++i) {
        diagD[i] = Math.sqrt(c[i][i]);
      }
      return;
    }
    RealMatrix m = MatrixUtils.createRealMatrix(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) {
        m.setEntry(i, j, c[i][j]);
        m.setEntry(j, i, c[i][j]);
      }
    }
    EigenDecomposition e = new EigenDecomposition(m);
    double[] ev = e.getRealEigenvalues();
    RealMatrix v = e.getV();
    for (int j = 0; j < n; ++j) {
      diagD[j] = Math.sqrt(Math.max(0, ev[j]));
      for (int i = 0; i < n; ++i) {
        b[i][j] = v.getEntry(i, j);
      }
    }
  }

  /**
   * 0.99.40's testAndCorrectNumerics: the flat-fitness kick, then moving C's scale into σ when max D &lt; 1e-6 or
   * min D &gt; 1e4 (only the representation changes, not the distribution).
   */
  private void testAndCorrectNumerics() {
    if (ranked[0] == ranked[Math.min(lambda - 1, lambda / 2 + 1) - 1]) {
      sigma *= Math.exp(0.2 + p.cs() / p.damps());
    }
    double maxD = max(diagD);
    double minD = min(diagD);
    double fac = 1;
    if (maxD < 1e-6) {
      fac = 1. / maxD;
    } else if (minD > 1e4) {
      fac = 1. / minD;
    }
    if (fac != 1.) {
      sigma /= fac;
      for (int i = 0; i < n; ++i) {
        pc[i] *= fac;
        diagD[i] *= fac;
        for (int j = 0; j <= i; ++j) {
          c[i][j] *= fac * fac;
        }
      }
    }
  }

  /** Once a stop test holds, the final mean, which 0.99.40 evaluates once (setFitnessOfMeanX). */
  @Override
  public Optional<double[]> finalCandidate() {
    return stop().isEmpty() || !Double.isNaN(meanCost) ? Optional.empty() : Optional.of(xmean.clone());
  }

  /** The final mean's cost (0.99.40's setFitnessOfMeanX): one more evaluation, which may become the best. */
  @Override
  public void tellFinal(double cost) {
    if (Double.isNaN(cost)) {
      throw new IllegalArgumentException("the mean's cost is NaN");
    }
    meanCost = cost;
    ++countEval;
    updateBestEver(xmean, cost, countEval);
  }

  private void updateBestEver(double[] x, double cost, long eval) {
    if (cost < bestCost || Double.isNaN(bestCost)) {
      bestCost = cost;
      bestEval = eval;
      bestX = x.clone();
    }
  }

  /**
   * 0.99.40's stop tests after an update, each worded as the library words it with {@code " (iter=I,eval=E)"};
   * empty while none holds (always before the first generation). In the library's order: Fitness, MaxIter, TolFun,
   * TolFunHist, TolX, TolUpX, NoEffectAxis, NoEffectCoordinate, ConditionNumber.
   */
  @Override
  public List<StopCondition> stop() {
    List<StopCondition> m = new ArrayList<>();
    if (countIter == 0 || sampled) {
      return m;
    }
    String where = " (iter=" + countIter + ",eval=" + countEval + ")";
    if (ranked[0] <= options.stopFitness()) {
      m.add(new StopCondition(StopCriterion.TARGET_VALUE, options.stopFitness(),
          "Fitness: Objective function value dropped below the target function value " + options.stopFitness()
              + where));
    }
    if (countIter >= options.maxIterations()) {
      m.add(new StopCondition(StopCriterion.MAX_ITERATIONS, options.maxIterations(),
          "MaxIter: maximum number of iterations reached" + where));
    }
    double histMax = max(history);
    double histMin = min(history);
    if (Math.max(histMax, ranked[lambda - 1]) - Math.min(histMin, ranked[0]) <= options.tolFun()) {
      m.add(new StopCondition(StopCriterion.TOL_FUN, options.tolFun(),
          "TolFun: function value changes below stopTolFun=" + options.tolFun() + where));
    }
    if (options.tolFunHist() >= 0 && countIter > history.length && histMax - histMin <= options.tolFunHist()) {
      m.add(new StopCondition(StopCriterion.TOL_FUN_HIST, options.tolFunHist(),
          "TolFunHist: history of function value changes below stopTolFunHist=" + options.tolFunHist() + where));
    }
    double tolx = Math.max(options.tolX(), options.tolXFactor() * startSigma);
    double maxAbsPc = 0;
    for (double v : pc) {
      maxAbsPc = Math.max(maxAbsPc, Math.abs(v));
    }
    if (sigma * maxSqrtDiagC < tolx && sigma * maxAbsPc < tolx) {
      m.add(new StopCondition(StopCriterion.TOL_X, tolx,
          "TolX or TolXFactor: standard deviation below " + tolx + where));
    }
    if (sigma * maxSqrtDiagC > options.tolUpXFactor() * startSigma) {
      m.add(new StopCondition(StopCriterion.TOL_UP_X, options.tolUpXFactor(),
          TOL_UP_X_WORDS + " standard deviation increased by more than stopTolUpXFactor=" + options.tolUpXFactor()
              + ", larger initial standard deviation recommended" + where));
    }
    for (int axis = 0; axis < n; ++axis) {
      int lo = diagonal ? axis : 0;
      int hi = diagonal ? axis + 1 : n;
      double fac = 0.1 * sigma * diagD[axis];
      int k = lo;
      while (k < hi && xmean[k] == xmean[k] + fac * (diagonal ? 1 : b[k][axis])) {
        ++k;
      }
      if (k == hi) {
        m.add(new StopCondition(StopCriterion.NO_EFFECT_AXIS, axis, "NoEffectAxis: Mutation "
            + 0.1 * sigma * diagD[axis] + " in a principal axis " + axis + " has no effect" + where));
      }
    }
    for (int i = 0; i < n; ++i) {
      if (xmean[i] == xmean[i] + 0.2 * sigma * Math.sqrt(c[i][i])) {
        m.add(new StopCondition(StopCriterion.NO_EFFECT_COORDINATE, i, "NoEffectCoordinate: Mutation of size "
            + 0.2 * sigma * Math.sqrt(c[i][i]) + " in coordinate " + i + " has no effect" + where));
      }
    }
    if (min(diagD) <= 0) {
      m.add(new StopCondition(StopCriterion.CONDITION_NUMBER, 0,
          "ConditionNumber: smallest eigenvalue smaller or equal zero" + where));
    } else if (max(diagD) / min(diagD) > 1e7) {
      m.add(new StopCondition(StopCriterion.CONDITION_NUMBER, 1e14,
          "ConditionNumber: condition number of the covariance matrix exceeds 1e14" + where));
    }
    return m;
  }

  /** Everything this engine holds between generations, for a checkpoint; see {@link #restore}. */
  @Override
  public Optional<CmaState> state() {
    return Optional.of(snapshot());
  }

  /** {@link #state()} itself. */
  public CmaState snapshot() {
    if (sampled) {
      throw new IllegalStateException("the state between ask() and tell() is not kept");
    }
    List<Double> cov = new ArrayList<>();
    for (int i = 0; i < n; ++i) {
      for (int j = diagonal ? i : 0; j <= i; ++j) {
        cov.add(c[i][j]);
      }
    }
    List<Double> axes = new ArrayList<>();
    if (b != null) {
      for (double[] row : b) {
        axes.addAll(boxed(row));
      }
    }
    return new CmaState(n, lambda, diagonal, countIter, countEval, startSigma, sigma, boxed(xmean), boxed(pc),
        boxed(ps), boxed(diagD), cov, axes, maxSqrtDiagC, boxed(history), boxed(ranked), random.state(), bestCost,
        bestEval, bestX == null ? List.of() : boxed(bestX), meanCost);
  }

  /**
   * The engine {@link #snapshot()} described, ready to sample its next generation exactly as the engine that
   * wrote the state would have.
   *
   * @throws IllegalArgumentException if the state does not fit these parameters (another dimension, population
   *     or covariance mode)
   */
  public static HansenCma restore(CmaParameters parameters, CmaOptions options, CmaState s) {
    if (s.dimension() != parameters.dimension() || s.lambda() != parameters.lambda()) {
      throw new IllegalArgumentException("the state has n " + s.dimension() + " and lambda " + s.lambda()
          + ", the search n " + parameters.dimension() + " and lambda " + parameters.lambda());
    }
    if (s.history().size() != parameters.historyLength()) {
      throw new IllegalArgumentException("the state keeps " + s.history().size() + " generation-best costs, "
          + "these parameters " + parameters.historyLength());
    }
    HansenCma e = new HansenCma(parameters, options, unboxed(s.mean()), s.startSigma(), s.diagonal(),
        JavaRandom.restore(s.random()));
    int n = e.n;
    e.sigma = s.sigma();
    e.countIter = s.iteration();
    e.countEval = s.evaluations();
    copy(s.pc(), e.pc);
    copy(s.ps(), e.ps);
    copy(s.diagD(), e.diagD);
    int at = 0;
    for (int i = 0; i < n; ++i) {
      e.c[i][i] = 0;
      for (int j = e.diagonal ? i : 0; j <= i; ++j) {
        e.c[i][j] = s.covariance().get(at++);
      }
    }
    if (e.b != null) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          e.b[i][j] = s.axes().get(i * n + j);
        }
      }
    }
    e.maxSqrtDiagC = s.maxSqrtDiagC();
    copy(s.history(), e.history);
    e.ranked = unboxed(s.ranked());
    e.bestCost = s.bestCost();
    e.bestEval = s.bestEvaluation();
    e.bestX = s.bestX().isEmpty() ? null : unboxed(s.bestX());
    e.meanCost = s.meanCost();
    return e;
  }

  private static List<Double> boxed(double[] a) {
    return Arrays.stream(a).boxed().toList();
  }

  private static double[] unboxed(List<Double> a) {
    return a.stream().mapToDouble(Double::doubleValue).toArray();
  }

  private static void copy(List<Double> from, double[] to) {
    for (int i = 0; i < to.length; ++i) {
      to[i] = from.get(i);
    }
  }

  private static double max(double[] a) {
    double m = a[0];
    for (double v : a) {
      m = Math.max(m, v);
    }
    return m;
  }

  private static double min(double[] a) {
    double m = a[0];
    for (double v : a) {
      m = Math.min(m, v);
    }
    return m;
  }
}
