package org.swim2d.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Constraint handling by an adaptive augmented Lagrangian, after Atamna, Auger and Hansen (2016, "Augmented
 * Lagrangian constraint handling for CMA-ES — case of a single linear constraint"; 2017, "Linearly convergent
 * evolution strategies via augmented Lagrangian constraint handling", FOGA, Algorithm 1), as pycma's
 * {@code ConstrainedFitnessAL} and {@code AugmentedLagrangian} implement it (its "algorithm 1"), with pycma's
 * find-feasible-first. A {@link ValueTransform}: the engine is told, for f(x) and g(x) (g_i &lt;= 0 holds),
 *
 * <pre>
 *   h(x) = f(x) + Σ_i p_i(g_i(x)),   p_i(g) = λ_i g + μ_i g² / 2   if μ_i g &gt;= -λ_i,
 *                                            -λ_i² / (2 μ_i)       otherwise (the constraint is inactive there)
 * </pre>
 *
 * and after each generation the coefficients adapt from the (f, g) of the generation's best by h (pycma's
 * {@code which='best'}: no extra evaluation), g⁻ and h⁻ those of the generation before, n the dimension:
 *
 * <ul>
 *   <li>λ_i += μ_i g_i / 5 (if some candidate of the generation lay where p_i is not constant, μ_i g &gt; -λ_i);
 *       clamped at 0, and then μ_i is left as it is;
 *   <li>unless μ_i g_i &lt; -λ_i: μ_i times χ^(1/4) if μ_i g_i² &lt; k1 |h - h⁻| / n or k2 |g_i - g⁻_i| &lt; |g⁻_i|,
 *       else μ_i / χ; χ = 2^(1/(5n)), k1 = 3, k2 = 5 (Atamna et al. 2017);
 *   <li>ours: if every candidate of the generation violates requirement i and its best's g_i &gt;= g⁻_i (the
 *       violation did not fall), μ_i then doubles ({@link #PENALTY_GROWTH}), the penalty increase of augmented
 *       Lagrangian methods (Nocedal and Wright 2006, Algorithm 17.4), and is no longer re-estimated;
 *   <li>ours: after {@link #RECOVER_AFTER} generations in a row without a feasible candidate (the candidates may
 *       violate different requirements, none of them all), μ_i doubles for each requirement the best violates
 *       (pycma raises μ_i while the update point's g_i &gt; 0) and the handler looks for a feasible candidate
 *       again, told the squared violation as before the first (pycma's {@code find_feasible}).
 * </ul>
 *
 * <b>Find feasible first</b>: until the candidates of an ask hold a feasible one, the engine is told the violation
 * Σ_i max(0, g_i)² alone, and nothing adapts. <b>Initial coefficients</b> (after pycma's {@code set_coefficients},
 * without its division by n), from the spread of the candidates (iqr: the interquartile range): at the end of the
 * feasibility phase and after every generation, for every constraint not yet set whose candidates are not 90 %
 * feasible (mean sign of g_i above -0.8): λ_i = iqr(f) / (iqr(g_i) + 1e-11 (iqr(f) + 1)), μ_i = 2 iqr(f) / (5
 * (iqr(g_i) + 1e-6 iqr(g_i²) + 1e-11 (iqr(f) + 1))); it counts as set once between 10 % and 90 % of the
 * candidates satisfy it, or after 2 + n updates. A constraint that the candidates keep satisfying thus keeps λ_i =
 * μ_i = 0: it costs nothing until it is violated.
 *
 * <p>Why not pycma's 1/n: where f and g_i are about linear across the population and the constraint binds (∇f =
 * -λ* ∇g_i at the optimum), iqr(f) = λ* iqr(g_i), so the ratio itself estimates the multiplier; pycma divides it by
 * n ("taken out of thin air", its comment says). With Atamna et al.'s rates, μ changes by χ^(1/4) = 2^(1/(20 n))
 * per generation and λ by μ g / 5, so a start n times too small is not made up within a search: the eel's speed
 * requirement (n = 58) started at λ = 0.014 (0.82 without the 1/n; the search that now settles ends at 0.24), the
 * engine's mean went among nearly motionless strokes (objective 0.01, penalty 0.01 to 0.05, far below the
 * feasible 0.61), no candidate was feasible again, and the first feasible stroke stayed the best until the search
 * ended (docs/optimizer.md, "Augmented Lagrangian").
 *
 * <p>Where this departs from pycma: pycma tells h from the first feasible candidate on, with coefficients still
 * zero for the rest of that generation, and sets them after it; here the generation that holds the first feasible
 * candidate is told h with coefficients from its own spread already (as the prototype that first made the
 * gallery's creatures swim did). A generation that is feasible throughout is thus never told zeros, which the
 * engine's TolFun test would take for convergence. With an engine that asks one candidate at a time (Commons
 * Math) the phase ends at the first feasible candidate, as in pycma. The initial coefficients are not divided
 * by n (above), and μ doubles while the whole population violates a requirement (above): the manta of the gallery
 * (seed 1, 7 requirements, population 13) first met them at generation 13 (objective 0.298 from generation 18),
 * its depth requirement started at μ = 0.001, and no candidate was feasible from generation 17 to 179, when the
 * run was stopped; with the doubling, feasible candidates came back at generation 61 and the objective fell to
 * 0.119 by generation 98. The rest is pycma's algorithm 1 with Atamna et al.'s constants.
 *
 * <p>The state ({@link #state()}: the phase, the update count, λ, μ, which constraints are set, the previous
 * (f, g), the stretch without a feasible candidate) goes into every checkpoint, so a resumed search continues bit
 * for bit; a state of the version before the stretch was kept (one number shorter) reads with a stretch of 0.
 *
 * @implNote One instance per restart, used from that restart's thread only.
 */
public final class AugmentedLagrangian implements ValueTransform {
  /** k1 of the μ update: μ grows while μ g² &lt; k1 |Δh| / n. */
  public static final double K1 = 3;
  /** k2 of the μ update: μ grows while k2 |Δg| &lt; |g|. */
  public static final double K2 = 5;
  /** The damping of the λ update: λ += μ g / this. */
  public static final double LAMBDA_DAMPING = 5;
  /** μ of a requirement whose violation did not fall, after a generation without a feasible candidate. */
  public static final double PENALTY_GROWTH = 2;
  /**
   * Generations in a row without a feasible candidate after which the handler looks for a feasible one again (told
   * the squared violation, as before the first): {@link #PENALTY_GROWTH} had as many doublings to bring one back.
   */
  public static final int RECOVER_AFTER = 10;

  private final int n;
  private final int m;
  private final double chi;
  private boolean finding;
  private long updates;
  private final double[] lambda;
  private final double[] mu;
  private final boolean[] set;
  private boolean hasPrevious;
  private double previousF;
  private final double[] previousG;
  /** Generations of the Lagrangian phase in a row, up to the last, that sampled no feasible candidate. */
  private int infeasibleStreak;

  private AugmentedLagrangian(int dimension, int constraints) {
    if (dimension < 1 || constraints < 1) {
      throw new IllegalArgumentException("an augmented Lagrangian needs a dimension and constraints >= 1, was "
          + dimension + ", " + constraints);
    }
    n = dimension;
    m = constraints;
    chi = StrictMath.pow(2, 1.0 / (5 * n));
    finding = true;
    lambda = new double[m];
    mu = new double[m];
    set = new boolean[m];
    previousG = new double[m];
  }

  /** A fresh handler for a problem of {@code dimension} variables and {@code constraints} constraints. */
  public static AugmentedLagrangian start(int dimension, int constraints) {
    return new AugmentedLagrangian(dimension, constraints);
  }

  /**
   * The handler whose {@link #state()} is {@code state}, continuing exactly as it would have.
   *
   * @throws IllegalArgumentException if {@code state} is not the state of a handler of this size
   */
  public static AugmentedLagrangian restore(int dimension, int constraints, List<Double> state) {
    AugmentedLagrangian a = new AugmentedLagrangian(dimension, constraints);
    if (state.size() != 5 + 4 * constraints && state.size() != 4 + 4 * constraints) {
      throw new IllegalArgumentException("an augmented Lagrangian of " + constraints + " constraints has "
          + (5 + 4 * constraints) + " numbers of state (" + (4 + 4 * constraints) + " before its infeasible streak "
          + "was kept), the checkpoint holds " + state.size());
    }
    a.finding = flag(state.get(0));
    double updates = state.get(1);
    if (!(updates >= 0) || updates != Math.rint(updates)) {
      throw new IllegalArgumentException("an augmented Lagrangian's update count is a whole number >= 0, was "
          + updates);
    }
    a.updates = (long) updates;
    a.hasPrevious = flag(state.get(2));
    a.previousF = state.get(3);
    for (int i = 0; i < constraints; i++) {
      a.lambda[i] = state.get(4 + i);
      a.mu[i] = state.get(4 + constraints + i);
      a.set[i] = flag(state.get(4 + 2 * constraints + i));
      a.previousG[i] = state.get(4 + 3 * constraints + i);
      if (!(a.lambda[i] >= 0) || !(a.mu[i] >= 0) || !Double.isFinite(a.lambda[i]) || !Double.isFinite(a.mu[i])) {
        throw new IllegalArgumentException("an augmented Lagrangian's coefficients are finite and >= 0, constraint "
            + i + " has lambda " + a.lambda[i] + ", mu " + a.mu[i]);
      }
    }
    if (state.size() == 5 + 4 * constraints) {
      double streak = state.get(4 + 4 * constraints);
      if (!(streak >= 0 && streak < RECOVER_AFTER) || streak != Math.rint(streak)) {
        throw new IllegalArgumentException("an augmented Lagrangian's infeasible streak is a whole number in [0, "
            + RECOVER_AFTER + "), was " + streak);
      }
      a.infeasibleStreak = (int) streak;
    }
    return a;
  }

  /** Makes one handler per restart, fresh or from a checkpoint, for {@code constraints} constraints. */
  public static ValueTransform.Factory factory(int constraints) {
    if (constraints < 1) {
      throw new IllegalArgumentException("an augmented Lagrangian needs constraints >= 1, was " + constraints);
    }
    return new ValueTransform.Factory() {
      @Override
      public ValueTransform start(RestartPlan plan, int dimension) {
        return AugmentedLagrangian.start(dimension, constraints);
      }

      @Override
      public ValueTransform restore(RestartPlan plan, int dimension, List<Double> state) {
        return AugmentedLagrangian.restore(dimension, constraints, state);
      }
    };
  }

  /**
   * The values to tell: the squared violation while no feasible candidate was seen; else h with the current
   * coefficients. The first candidates that hold a feasible one end the feasibility phase and are told h already,
   * with the first coefficients set from their own spread (so a generation that is feasible throughout is not told
   * zeros, which the engine's TolFun test would take for convergence).
   */
  @Override
  public double[] values(List<Evaluation> evaluations) {
    int size = evaluations.size();
    double[] f = new double[size];
    double[][] g = new double[size][];
    for (int k = 0; k < size; k++) {
      f[k] = evaluations.get(k).value();
      g[k] = constraints(evaluations.get(k));
    }
    if (finding && evaluations.stream().anyMatch(Evaluation::feasible)) {
      finding = false;
      setCoefficients(f, g);
    }
    double[] v = new double[size];
    for (int k = 0; k < size; k++) {
      v[k] = finding ? squaredViolation(g[k]) : f[k] + penalty(g[k]);
    }
    return v;
  }

  /**
   * After a generation of the AL phase: the coefficients of constraints not yet set, from its spread; then the
   * λ and μ update from its best by h.
   */
  @Override
  public void update(Generation generation) {
    if (finding) {
      return;
    }
    List<Evaluation> evaluations = generation.evaluations();
    int size = evaluations.size();
    double[] f = new double[size];
    double[][] g = new double[size][];
    for (int k = 0; k < size; k++) {
      f[k] = evaluations.get(k).value();
      g[k] = constraints(evaluations.get(k));
    }
    setCoefficients(f, g);
    int best = 0;
    double bestH = f[0] + penalty(g[0]);
    for (int k = 1; k < size; k++) {
      double h = f[k] + penalty(g[k]);
      if (h < bestH) {
        best = k;
        bestH = h;
      }
    }
    boolean[] grow = new boolean[m];
    if (hasPrevious) {
      // Every candidate of the generation violates requirement i, and the best by h violates it no less than the
      // generation before: the whole population has left its feasible side, so its penalty is too weak. Atamna et
      // al.'s rate, μ times 2^(1/(20 n)) a generation, would take thousands of generations to make up a start a
      // hundred times too small, so μ doubles, the penalty increase of augmented Lagrangian methods when the
      // violation does not fall (Nocedal and Wright 2006, Algorithm 17.4). Not while some candidates hold it, nor
      // while its violation falls: a μ grown beyond need walls the boundary in, and the engine's step collapses
      // there before the other coordinates settle.
      for (int i = 0; i < m; i++) {
        boolean allViolate = true;
        for (double[] gk : g) {
          allViolate &= gk[i] > 0;
        }
        grow[i] = allViolate && g[best][i] >= previousG[i] && mu[i] > 0;
      }
    }
    // A stretch without any feasible candidate, the candidates violating different requirements (none of them all,
    // so none doubled above: the frog's speed, pitch and depth) or their doublings not bringing one back: look for
    // a feasible candidate again, told the squared violation as before the first (pycma's
    // ConstrainedFitnessAL.find_feasible), and double μ_i of each requirement the best by h violates, the update
    // point by which pycma raises μ_i while its g_i > 0. Once per stretch, not per generation: around a vertex of
    // k active requirements a population holds a feasible candidate with odds of about 2^-k, and a doubling each
    // generation without one would wall the vertex in.
    boolean sampledFeasible = evaluations.stream().anyMatch(Evaluation::feasible);
    infeasibleStreak = sampledFeasible ? 0 : infeasibleStreak + 1;
    boolean recover = infeasibleStreak >= RECOVER_AFTER;
    if (recover) {
      for (int i = 0; i < m; i++) {
        grow[i] |= g[best][i] > 0 && mu[i] > 0;
      }
    }
    adapt(f[best], g[best], penalised(g));
    for (int i = 0; i < m; i++) {
      if (grow[i]) {
        mu[i] *= PENALTY_GROWTH;
        set[i] = true; // no longer re-estimated from the spread
      }
    }
    if (recover) {
      infeasibleStreak = 0;
      finding = true; // h again from the first generation that holds a feasible candidate, with these coefficients
    }
  }

  /**
   * After pycma's {@code set_coefficients} (without its 1/n): λ_i and μ_i from the interquartile ranges of f, g_i
   * and g_i² in this generation, for each constraint not yet set whose candidates are not 90 % feasible.
   */
  private void setCoefficients(double[] f, double[][] g) {
    double df = Double.NaN;
    for (int i = 0; i < m; i++) {
      if (set[i] && mu[i] != 0) {
        continue;
      }
      double[] gi = new double[f.length];
      double[] gi2 = new double[f.length];
      double signs = 0;
      for (int k = 0; k < f.length; k++) {
        gi[k] = g[k][i];
        gi2[k] = gi[k] * gi[k];
        signs += Math.signum(gi[k]);
      }
      double signAverage = signs / f.length;
      if (!(signAverage > -0.8)) {
        continue; // (almost) always satisfied so far: no penalty yet
      }
      if (Double.isNaN(df)) {
        df = iqr(f);
      }
      double dg = iqr(gi);
      double tiny = 1e-11 * (df + 1);
      lambda[i] = df / (dg + tiny); // the multiplier where f and g_i are linear and opposed: iqr(f) = λ* iqr(g_i)
      mu[i] = 2.0 / 5 * df / (dg + 1e-6 * iqr(gi2) + tiny);
      if (updates > 2 + n || Math.abs(signAverage) < 0.8) {
        set[i] = true;
      }
    }
  }

  /** Whether some candidate lies where p_i is not constant (μ_i g &gt; -λ_i), per constraint. */
  private boolean[] penalised(double[][] g) {
    boolean[] any = new boolean[m];
    for (double[] gk : g) {
      for (int i = 0; i < m; i++) {
        any[i] |= mu[i] * gk[i] > -lambda[i];
      }
    }
    return any;
  }

  /** Atamna et al. (2017), Algorithm 1, with pycma's guards: the λ and μ update from the generation's best. */
  private void adapt(double f, double[] g, boolean[] penalised) {
    boolean anyMu = false;
    for (double v : mu) {
      anyMu |= v > 0;
    }
    if (hasPrevious && anyMu) {
      double dh = f + penalty(g) - previousF - penalty(previousG); // with the same coefficients
      for (int i = 0; i < m; i++) {
        if (mu[i] == 0) {
          continue; // not set yet: every update would be zero
        }
        if (penalised[i]) {
          lambda[i] += mu[i] * g[i] / LAMBDA_DAMPING;
        }
        if (lambda[i] < 0) {
          lambda[i] = 0; // kept feasible: λ would diverge to -inf, and μ to +inf
          continue;
        }
        if (mu[i] * g[i] < -lambda[i]) {
          continue; // inactive here: μ would grow without purpose
        }
        if (mu[i] * g[i] * g[i] < K1 * Math.abs(dh) / n || K2 * Math.abs(g[i] - previousG[i]) < Math.abs(previousG[i])) {
          mu[i] *= StrictMath.pow(chi, 0.25);
        } else {
          mu[i] /= chi;
        }
      }
      updates++;
    }
    hasPrevious = true;
    previousF = f;
    System.arraycopy(g, 0, previousG, 0, m);
  }

  /** Σ_i p_i(g_i) with the current coefficients. */
  private double penalty(double[] g) {
    double sum = 0;
    for (int i = 0; i < m; i++) {
      if (mu[i] * g[i] < -lambda[i]) {
        sum += -lambda[i] * lambda[i] / (2 * mu[i]);
      } else {
        sum += lambda[i] * g[i] + mu[i] * g[i] * g[i] / 2;
      }
    }
    return sum;
  }

  private static double squaredViolation(double[] g) {
    double sum = 0;
    for (double v : g) {
      if (v > 0) {
        sum += v * v;
      }
    }
    return sum;
  }

  private double[] constraints(Evaluation e) {
    List<Double> c = e.constraints();
    if (c.size() != m) {
      throw new IllegalArgumentException("an evaluation has " + c.size() + " constraint values, the augmented "
          + "Lagrangian handles " + m);
    }
    double[] g = new double[m];
    for (int i = 0; i < m; i++) {
      g[i] = c.get(i);
    }
    return g;
  }

  /**
   * The interquartile range with numpy's default percentile (linear interpolation between order statistics at
   * position p (N - 1)).
   */
  static double iqr(double[] values) {
    double[] s = values.clone();
    Arrays.sort(s);
    return percentile(s, 0.75) - percentile(s, 0.25);
  }

  private static double percentile(double[] sorted, double p) {
    double position = p * (sorted.length - 1);
    int below = (int) Math.floor(position);
    int above = Math.min(below + 1, sorted.length - 1);
    return sorted[below] + (sorted[above] - sorted[below]) * (position - below);
  }

  /** Whether the search still looks for its first feasible candidate (the engine is told the violation). */
  public boolean findingFeasible() {
    return finding;
  }

  /** λ, a copy. */
  public double[] lambda() {
    return lambda.clone();
  }

  /** μ, a copy. */
  public double[] mu() {
    return mu.clone();
  }

  /**
   * [finding (1/0), updates, has previous (1/0), previous f, λ_0..λ_{m-1}, μ_0..μ_{m-1}, set_0..set_{m-1} (1/0),
   * previous g_0..g_{m-1}, infeasible streak].
   */
  @Override
  public List<Double> state() {
    List<Double> s = new ArrayList<>(5 + 4 * m);
    s.add(finding ? 1.0 : 0.0);
    s.add((double) updates);
    s.add(hasPrevious ? 1.0 : 0.0);
    s.add(hasPrevious ? previousF : 0.0);
    for (double v : lambda) {
      s.add(v);
    }
    for (double v : mu) {
      s.add(v);
    }
    for (boolean b : set) {
      s.add(b ? 1.0 : 0.0);
    }
    for (double v : previousG) {
      s.add(v);
    }
    s.add((double) infeasibleStreak);
    return List.copyOf(s);
  }

  private static boolean flag(double v) {
    if (v != 0 && v != 1) {
      throw new IllegalArgumentException("an augmented Lagrangian's flags are 0 or 1, was " + v);
    }
    return v == 1;
  }
}
