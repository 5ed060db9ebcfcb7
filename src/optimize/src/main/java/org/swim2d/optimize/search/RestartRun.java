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
 * One restart: a fresh {@code CMAESOptimizer} whose objective is wrapped to keep the best-ever vector, turn
 * non-finite costs into the penalty, cut generations for the listener, and stop the run (by throwing) on a
 * cancel or once the stop cost is reached.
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
    boolean full = settings.covariance() == SearchSettings.Covariance.FULL;
    // diagonalOnly: 0 = full C from the start; 1 = diagonal for the whole run (the switch to full happens only
    // for diagonalOnly > 1, after that many generations: CMAESOptimizer.updateCovarianceDiagonalOnly).
    CMAESOptimizer optimizer = new CMAESOptimizer(settings.iterations(), 0, full, full ? 0 : 1, 0,
        new MersenneTwister(seed), true, null);
    Tracker tracker = new Tracker(optimizer);
    double[] sigmas = new double[dimension];
    Arrays.fill(sigmas, settings.sigma());
    // Enough evaluations for every generation, so MaxEval never cuts one short; no MaxIter (default
    // Integer.MAX_VALUE), since a MaxIter below the constructor's cap throws instead of stopping.
    long maxEval = Math.min(Integer.MAX_VALUE, 1 + (long) lambda * settings.iterations());
    StopReason stop;
    try {
      optimizer.optimize(new MaxEval((int) maxEval), new ObjectiveFunction(tracker), GoalType.MINIMIZE,
          new InitialGuess(settings.initialGuess(dimension)), SimpleBounds.unbounded(dimension),
          new CMAESOptimizer.Sigma(sigmas), new CMAESOptimizer.PopulationSize(lambda));
      stop = tracker.generations >= settings.iterations() ? StopReason.ITERATIONS : StopReason.CONVERGED;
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

  /** The wrapped objective. Commons calls it from this restart's thread only. */
  private final class Tracker implements MultivariateFunction {
    private final CMAESOptimizer optimizer;
    private final double[] generationCosts = new double[lambda];
    private long evaluations;
    private int generations;
    private long penalised;
    private double best = Double.POSITIVE_INFINITY;
    private double[] bestX;
    private double sigma = settings.sigma();
    private boolean stopCostReached;

    Tracker(CMAESOptimizer optimizer) {
      this.optimizer = optimizer;
    }

    @Override
    public double value(double[] x) {
      if (stopCostReached) {
        throw new StopCostReached();
      }
      if (stopRequested.getAsBoolean()) {
        throw new Cancelled();
      }
      boolean firstOfGeneration = evaluations >= 1 && (evaluations - 1) % lambda == 0;
      if (firstOfGeneration && evaluations > 1) {
        sigma = lastSigma();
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
      if (evaluations == 1) {
        endGeneration(cost);
      } else {
        int slot = (int) ((evaluations - 2) % lambda);
        generationCosts[slot] = cost;
        if (slot == lambda - 1) {
          generations++;
          endGeneration(median(generationCosts));
        }
      }
      return cost;
    }

    private void endGeneration(double median) {
      double elapsed = (System.nanoTime() - startNanos) / 1e9;
      listener.onGeneration(new GenerationStats(restart, generations, evaluations, best, median, sigma, elapsed));
      stopCostReached = settings.reachesStopCost(best);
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
        throw new IllegalStateException("CMAESOptimizer recorded no sigma for generation " + generations);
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
