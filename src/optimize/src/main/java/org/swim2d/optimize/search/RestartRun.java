package org.swim2d.optimize.search;

import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.function.BooleanSupplier;
import org.apache.commons.math3.analysis.MultivariateFunction;
import org.apache.commons.math3.optim.InitialGuess;
import org.apache.commons.math3.optim.MaxEval;
import org.apache.commons.math3.optim.SimpleBounds;
import org.apache.commons.math3.optim.nonlinear.scalar.GoalType;
import org.apache.commons.math3.optim.nonlinear.scalar.ObjectiveFunction;
import org.apache.commons.math3.optim.nonlinear.scalar.noderiv.CMAESOptimizer;
import org.apache.commons.math3.random.MersenneTwister;

/**
 * One restart: a fresh {@code CMAESOptimizer} (strategy COMMONS) or {@link SeparableCma} (ORIGINAL), whose
 * evaluations go through one tracker that keeps the best-ever vector, turns non-finite costs into the penalty,
 * reports generations to the listener, and stops the run (by throwing) on a cancel; the stop cost ends it after
 * the generation that reached it.
 *
 * <p>Commons Math's own {@code stopFitness} is left at 0 (off): it tests "best of this generation &lt;
 * stopFitness", which misfires with negative costs (MATH-1466). The original's rule, best-ever &lt;= stop cost
 * checked after each generation, is applied here at the generation boundary instead.
 */
final class RestartRun {
  private final int restart;
  private final long seed;
  private final int lambda;
  private final SearchSettings settings;
  private final int dimension;
  private final Objective objective;
  private final SearchListener listener;
  private final BooleanSupplier stopRequested;
  private final long startNanos;

  RestartRun(int restart, long seed, int lambda, SearchSettings settings, int dimension, Objective objective,
      SearchListener listener, BooleanSupplier stopRequested, long startNanos) {
    this.restart = restart;
    this.seed = seed;
    this.lambda = lambda;
    this.settings = settings;
    this.dimension = dimension;
    this.objective = objective;
    this.listener = listener;
    this.stopRequested = stopRequested;
    this.startNanos = startNanos;
  }

  /** The restart's result, or empty if it was cancelled before its first evaluation finished. */
  Optional<RestartResult> run() {
    if (stopRequested.getAsBoolean()) {
      return Optional.empty();
    }
    Tracker tracker = new Tracker();
    StopReason stop;
    try {
      stop = settings.strategy() == SearchSettings.Strategy.ORIGINAL ? runOriginal(tracker) : runCommons(tracker);
    } catch (StopCostReached e) {
      stop = StopReason.STOP_COST;
    } catch (Cancelled e) {
      stop = StopReason.INTERRUPTED;
    }
    if (tracker.evaluations == 0) {
      return Optional.empty();
    }
    RestartResult result = RestartResult.of(restart, seed, lambda, tracker.best, tracker.bestX,
        tracker.evaluations, tracker.generations, tracker.penalised, stop);
    listener.onRestartDone(result);
    return Optional.of(result);
  }

  /** Commons Math's loop, which calls the objective; generations are cut from the evaluation count. */
  private StopReason runCommons(Tracker tracker) {
    boolean full = settings.covariance() == SearchSettings.Covariance.FULL;
    // diagonalOnly: 0 = full C from the start; 1 = diagonal for the whole run (the switch to full happens only
    // for diagonalOnly > 1, after that many generations: CMAESOptimizer.updateCovarianceDiagonalOnly).
    CMAESOptimizer optimizer = new CMAESOptimizer(settings.iterations(), 0, full, full ? 0 : 1, 0,
        new MersenneTwister(seed), true, null);
    CommonsObjective function = new CommonsObjective(optimizer, tracker);
    double[] sigmas = new double[dimension];
    Arrays.fill(sigmas, settings.sigma());
    // Enough evaluations for every generation, so MaxEval never cuts one short; no MaxIter (default
    // Integer.MAX_VALUE), since a MaxIter below the constructor's cap throws instead of stopping.
    long maxEval = Math.min(Integer.MAX_VALUE, 1 + (long) lambda * settings.iterations());
    optimizer.optimize(new MaxEval((int) maxEval), new ObjectiveFunction(function), GoalType.MINIMIZE,
        new InitialGuess(settings.initialGuess(dimension)), SimpleBounds.unbounded(dimension),
        new CMAESOptimizer.Sigma(sigmas), new CMAESOptimizer.PopulationSize(lambda));
    return tracker.generations >= settings.iterations() ? StopReason.ITERATIONS : StopReason.CONVERGED;
  }

  /**
   * The original's loop around {@link SeparableCma} (docs/original.md section 8): sample, evaluate, update, until the
   * generation cap, the stop cost or one of 0.99.40's own tests; then the final mean is evaluated once and
   * competes for best-ever. The initial guess is not evaluated, so generation g covers evaluations
   * (g-1)·λ + 1 .. g·λ, and the last one also the mean.
   */
  private StopReason runOriginal(Tracker tracker) {
    SeparableCma cma = new SeparableCma(SeparableCmaParameters.of(dimension, lambda, settings.iterations()),
        settings.initialGuess(dimension), settings.sigma(), new MersenneTwister(seed));
    while (true) {
      double[][] population = cma.sample();
      double sampledWith = cma.sigma();
      double[] costs = new double[lambda];
      for (int k = 0; k < lambda; k++) {
        costs[k] = tracker.evaluate(population[k]);
      }
      cma.update(costs);
      tracker.generations++;
      StopReason stop = tracker.generations >= settings.iterations() ? StopReason.ITERATIONS
          : settings.reachesStopCost(tracker.best) ? StopReason.STOP_COST
          : cma.converged().isPresent() ? StopReason.CONVERGED : null;
      if (stop != null) {
        tracker.evaluate(cma.mean());
      }
      tracker.endGeneration(median(costs), sampledWith);
      if (stop != null) {
        return stop;
      }
    }
  }

  /**
   * What both loops share: one evaluation (cancel check, penalty for a non-finite cost, counting, best-ever
   * vector) and the per-generation report. Used from this restart's thread only.
   */
  private final class Tracker {
    private long evaluations;
    private int generations;
    private long penalised;
    private double best = Double.POSITIVE_INFINITY;
    private double[] bestX;

    double evaluate(double[] x) {
      if (stopRequested.getAsBoolean()) {
        throw new Cancelled();
      }
      double raw = objective.cost(x.clone());
      double cost = raw;
      if (!Double.isFinite(raw)) {
        cost = CmaesSearch.NON_FINITE_PENALTY;
        penalised++;
      }
      evaluations++;
      if (cost < best) {
        best = cost;
        bestX = x.clone();
        listener.onImprovement(restart, cost, x.clone());
      }
      return cost;
    }

    void endGeneration(double median, double sigma) {
      double elapsed = (System.nanoTime() - startNanos) / 1e9;
      listener.onGeneration(new GenerationStats(restart, generations, evaluations, best, median, sigma, elapsed));
    }
  }

  /**
   * The objective Commons Math calls: the initial guess is generation 0, then every λ evaluations close a
   * generation; the stop cost ends the run (by throwing) at the next evaluation after the generation that
   * reached it.
   */
  private final class CommonsObjective implements MultivariateFunction {
    private final CMAESOptimizer optimizer;
    private final Tracker tracker;
    private final double[] generationCosts = new double[lambda];
    private double sigma = settings.sigma();
    private boolean stopCostReached;

    CommonsObjective(CMAESOptimizer optimizer, Tracker tracker) {
      this.optimizer = optimizer;
      this.tracker = tracker;
    }

    @Override
    public double value(double[] x) {
      if (stopCostReached) {
        throw new StopCostReached();
      }
      if (stopRequested.getAsBoolean()) {
        throw new Cancelled();
      }
      long done = tracker.evaluations;
      boolean firstOfGeneration = done >= 1 && (done - 1) % lambda == 0;
      if (firstOfGeneration && done > 1) {
        sigma = lastSigma();
      }
      double cost = tracker.evaluate(x);
      if (tracker.evaluations == 1) {
        endGeneration(cost);
      } else {
        int slot = (int) ((tracker.evaluations - 2) % lambda);
        generationCosts[slot] = cost;
        if (slot == lambda - 1) {
          tracker.generations++;
          endGeneration(median(generationCosts));
        }
      }
      return cost;
    }

    private void endGeneration(double median) {
      tracker.endGeneration(median, sigma);
      stopCostReached = settings.reachesStopCost(tracker.best);
    }

    /**
     * The step size the coming generation is sampled with. With generateStatistics, Commons appends sigma to
     * its history at the end of every generation that does not break the loop, so when the next generation's
     * first candidate arrives the last entry is that generation's sigma. The lists are drained afterwards (the
     * getters return the live lists) so a long run does not keep every mean and D matrix.
     */
    private double lastSigma() {
      List<Double> history = optimizer.getStatisticsSigmaHistory();
      if (history.isEmpty()) {
        throw new IllegalStateException("CMAESOptimizer recorded no sigma for generation " + tracker.generations);
      }
      double s = history.get(history.size() - 1);
      history.clear();
      optimizer.getStatisticsFitnessHistory().clear();
      optimizer.getStatisticsMeanHistory().clear();
      optimizer.getStatisticsDHistory().clear();
      return s;
    }
  }

  private static double median(double[] values) {
    double[] sorted = values.clone();
    Arrays.sort(sorted);
    int n = sorted.length;
    return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
  }

  /** Thrown through Commons Math to end a restart; carries no stack trace. */
  private static class Signal extends RuntimeException {
    Signal() {
      super(null, null, false, false);
    }
  }

  private static final class StopCostReached extends Signal {}

  private static final class Cancelled extends Signal {}
}
