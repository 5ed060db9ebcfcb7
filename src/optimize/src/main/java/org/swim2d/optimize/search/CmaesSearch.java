package org.swim2d.optimize.search;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.apache.commons.math3.random.MersenneTwister;

/**
 * CMA-ES on Commons Math 3.6.1's {@code CMAESOptimizer}, run as K independent seeded restarts on a pool of
 * worker threads (Commons evaluates one candidate at a time, so restarts are the unit of parallelism).
 *
 * <p>Each restart returns the best vector it ever sampled (the initial guess counts, since Commons evaluates
 * it); the search's winner is the lowest cost, ties going to the lower restart index. Restarts share nothing
 * but the objective, so the result is bit-identical for any thread count.
 *
 * {@snippet :
 * CmaesSearch search = new CmaesSearch(SearchSettings.original(300, 1e-10).withSeed(7), layout.size());
 * SearchResult result = search.run(x -> episodeCost(x), listener, cancellation, List.of());
 * double[] best = result.bestVector();
 * }
 *
 * @implNote This class is immutable and thread-safe; each {@code run} owns its threads and optimizers.
 */
public final class CmaesSearch {
  /** Cost that replaces a NaN or infinite one: finite, so CMA-ES can rank it, and worse than any real cost. */
  public static final double NON_FINITE_PENALTY = 1e12;

  private final SearchSettings settings;
  private final int dimension;

  public CmaesSearch(SearchSettings settings, int dimension) {
    this.settings = Objects.requireNonNull(settings, "settings");
    if (dimension < 1) {
      throw new IllegalArgumentException("dimension must be >= 1, was " + dimension);
    }
    this.dimension = dimension;
    settings.initialGuess(dimension);
    settings.populationOf(settings.restarts() - 1, dimension);
  }

  public SearchSettings settings() {
    return settings;
  }

  public int dimension() {
    return dimension;
  }

  /** Population λ of restart k. */
  public int population(int restart) {
    return settings.populationOf(restart, dimension);
  }

  /**
   * Seed of restart k: the run seed itself for k = 0, else the first long of a MersenneTwister seeded with
   * (seed, k), so restarts are decorrelated and each can be rerun alone.
   */
  public static long restartSeed(long seed, int restart) {
    if (restart == 0) {
      return seed;
    }
    return new MersenneTwister(new int[] {(int) (seed >>> 32), (int) seed, restart}).nextLong();
  }

  /** Runs every restart to its end, silently. */
  public SearchResult run(Objective objective) {
    return run(objective, SearchListener.NONE, new Cancellation(), List.of());
  }

  /**
   * Runs the restarts not in {@code completed} and returns them together with {@code completed}.
   *
   * @param listener sees each restart's progress live (calls serialized)
   * @param cancellation when cancelled, running restarts stop before their next evaluation, restarts not yet
   *     started are skipped, and the result keeps the best so far with {@code interrupted() == true}
   * @param completed restarts finished by an earlier run with the same settings (resume); they must match
   *     these settings' seeds and populations
   * @throws RuntimeException the first (by restart index) exception thrown by the objective or the listener;
   *     the other restarts are stopped first
   */
  public SearchResult run(
      Objective objective, SearchListener listener, Cancellation cancellation, List<RestartResult> completed) {
    Objects.requireNonNull(objective, "objective");
    Objects.requireNonNull(cancellation, "cancellation");
    SearchListener serial = serialized(Objects.requireNonNull(listener, "listener"));
    List<Integer> todo = remaining(completed);
    AtomicBoolean abort = new AtomicBoolean();
    long startNanos = System.nanoTime();

    List<RestartResult> results = new ArrayList<>(completed);
    RuntimeException failure = null;
    boolean callerInterrupted = false;
    if (!todo.isEmpty()) {
      ExecutorService pool = Executors.newFixedThreadPool(Math.min(settings.threads(), todo.size()), workers());
      try {
        List<Future<Optional<RestartResult>>> futures = new ArrayList<>();
        for (int k : todo) {
          RestartRun restart = new RestartRun(k, restartSeed(settings.seed(), k), population(k), settings,
              dimension, objective, serial, () -> cancellation.isCancelled() || abort.get(), startNanos);
          futures.add(pool.submit(restart::run));
        }
        for (Future<Optional<RestartResult>> future : futures) {
          while (true) {
            try {
              future.get().ifPresent(results::add);
              break;
            } catch (InterruptedException e) {
              callerInterrupted = true; // treat like a cancel, but still wait so threads never outlive run()
              abort.set(true);
            } catch (ExecutionException e) {
              abort.set(true);
              if (failure == null) {
                failure = asRuntime(e.getCause());
              }
              break;
            }
          }
        }
      } finally {
        pool.shutdownNow();
        if (callerInterrupted) {
          Thread.currentThread().interrupt();
        }
      }
    }
    if (failure != null) {
      throw failure;
    }
    boolean interrupted = results.stream().filter(RestartResult::completed).count() < settings.restarts();
    return SearchResult.of(results, interrupted);
  }

  /** Indices still to run, after checking that the completed ones belong to this search. */
  private List<Integer> remaining(List<RestartResult> completed) {
    Set<Integer> done = new HashSet<>();
    for (RestartResult r : completed) {
      int k = r.restart();
      String what = "resumed restart " + k;
      require(k < settings.restarts(), what + " is beyond the " + settings.restarts() + " restarts asked");
      require(r.completed(), what + " did not complete");
      require(done.add(k), what + " appears twice");
      require(r.seed() == restartSeed(settings.seed(), k), what + " was run with another seed");
      require(r.population() == population(k), what + " was run with population " + r.population()
          + ", these settings give " + population(k));
      require(r.bestX().size() == dimension, what + " has " + r.bestX().size() + " values, expected " + dimension);
    }
    List<Integer> todo = new ArrayList<>();
    for (int k = 0; k < settings.restarts(); k++) {
      if (!done.contains(k)) {
        todo.add(k);
      }
    }
    return todo;
  }

  private static void require(boolean ok, String message) {
    if (!ok) {
      throw new IllegalArgumentException(message);
    }
  }

  private static RuntimeException asRuntime(Throwable t) {
    if (t instanceof RuntimeException r) {
      return r;
    }
    if (t instanceof Error e) {
      throw e;
    }
    return new IllegalStateException(t);
  }

  private static ThreadFactory workers() {
    AtomicInteger count = new AtomicInteger();
    return r -> {
      Thread t = new Thread(r, "cmaes-restart-" + count.getAndIncrement());
      t.setDaemon(true); // a stuck objective must not keep the JVM alive after main returns
      return t;
    };
  }

  /** Restarts run in parallel; listeners are simpler if they never see two calls at once. */
  private static SearchListener serialized(SearchListener target) {
    return new SearchListener() {
      @Override
      public synchronized void onGeneration(GenerationStats stats) {
        target.onGeneration(stats);
      }

      @Override
      public synchronized void onImprovement(int restart, double cost, double[] x) {
        target.onImprovement(restart, cost, x);
      }

      @Override
      public synchronized void onRestartDone(RestartResult result) {
        target.onRestartDone(result);
      }
    };
  }
}
