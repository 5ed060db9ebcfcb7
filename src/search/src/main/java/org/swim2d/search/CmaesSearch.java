package org.swim2d.search;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.LongSupplier;
import org.apache.commons.math3.random.MersenneTwister;

/**
 * CMA-ES with restarts: a {@link RestartStrategy} (K independent seeded restarts, IPOP, or BIPOP) of an
 * {@link Engine} (Hansen's CMA-ES 0.99.40, {@link HansenCma}, the default, whose generations are evaluated in
 * parallel on an {@link EvaluationPool}; or Commons Math 3.6.1's {@code CMAESOptimizer}, {@link CommonsCma}, one
 * evaluation at a time per restart), under the search's own stops: a budget of evaluations and of wall time, an
 * {@link Enough} predicate and a {@link Stagnation} test, checked at generation boundaries. Between evaluations
 * and the engine sits one {@link ValueTransform} (the identity unless a constraint handler is given).
 *
 * <p>Independent restarts run at once on the same pool; BIPOP, a budget of evaluations or an "enough" predicate
 * make them run one after another (in index order, so what each sees does not depend on threads), each
 * generation still in parallel. Each restart keeps the best evaluation it ever made ({@link Evaluation#ORDER}:
 * feasible first); the search's winner is the best of them, ties going to the lower restart index. Restarts share
 * nothing but the problem, and values are put back by candidate index, so the result is bit-identical for any
 * thread count.
 *
 * {@snippet :
 * SearchSettings settings = SearchSettings.builder().iterations(300).stopCost(1e-10).seed(7).build();
 * CmaesSearch search = new CmaesSearch(settings, layout.size());
 * SearchResult result = search.run(x -> episodeCost(x), listener, cancellation, ResumePoint.NONE);
 * double[] best = result.bestVector();
 * }
 *
 * @implNote This class is immutable and thread-safe; each {@code run} without a pool owns its threads.
 */
public final class CmaesSearch {
  /** Cost that replaces a NaN or infinite one: finite, so CMA-ES can rank it, and worse than any real cost. */
  public static final double NON_FINITE_PENALTY = 1e12;

  private final SearchSettings settings;
  private final int dimension;
  private final RestartStrategy strategy;
  private final ValueTransform.Factory transforms;
  private final Enough enough;
  private final LongSupplier clock;

  public CmaesSearch(SearchSettings settings, int dimension) {
    this(settings, dimension, ValueTransform.Factory.IDENTITY, Enough.NEVER, System::nanoTime);
  }

  private CmaesSearch(SearchSettings settings, int dimension, ValueTransform.Factory transforms, Enough enough,
      LongSupplier clock) {
    this.settings = Objects.requireNonNull(settings, "settings");
    if (dimension < 1) {
      throw new IllegalArgumentException("dimension must be >= 1, was " + dimension);
    }
    this.dimension = dimension;
    this.strategy = RestartStrategy.of(settings, dimension);
    this.transforms = Objects.requireNonNull(transforms, "transforms");
    this.enough = Objects.requireNonNull(enough, "enough");
    this.clock = Objects.requireNonNull(clock, "clock");
    settings.initialGuess(dimension);
    if (!strategy.sequential()) {
      strategy.plan(settings.restarts() - 1, List.of()); // an IPOP population beyond the limit fails now
    }
  }

  /** This search with a transform of the values told to the engine (a constraint handler); default identity. */
  public CmaesSearch withTransform(ValueTransform.Factory value) {
    return new CmaesSearch(settings, dimension, value, enough, clock);
  }

  /** This search ending once {@code value} holds at a generation boundary; default never. */
  public CmaesSearch until(Enough value) {
    return new CmaesSearch(settings, dimension, transforms, value, clock);
  }

  /** This search measuring its wall-time budget and progress times by {@code nanos} (tests); default nanoTime. */
  public CmaesSearch withClock(LongSupplier nanos) {
    return new CmaesSearch(settings, dimension, transforms, enough, nanos);
  }

  public SearchSettings settings() {
    return settings;
  }

  public int dimension() {
    return dimension;
  }

  /** The restart strategy the settings name. */
  public RestartStrategy strategy() {
    return strategy;
  }

  /** Whether the restarts run one after another: BIPOP, a budget of evaluations, or an "enough" predicate. */
  public boolean sequential() {
    return strategy.sequential() || settings.maxEvaluations() > 0 || enough != Enough.NEVER;
  }

  /** Population λ of restart k of independent restarts (IPOP: λ 2^k). */
  public int population(int restart) {
    return settings.populationOf(restart, dimension);
  }

  /**
   * Seed of restart k: the run seed itself for k = 0 (so {@code --seed 1} samples what the original sampled with
   * randomSeed 1), else the first long of a MersenneTwister seeded with (seed, k), so restarts are
   * decorrelated and each can be rerun alone.
   */
  public static long restartSeed(long seed, int restart) {
    if (restart == 0) {
      return seed;
    }
    return new MersenneTwister(new int[] {(int) (seed >>> 32), (int) seed, restart}).nextLong();
  }

  /** Runs every restart to its end, silently, on its own pool. */
  public SearchResult run(Problem problem) {
    return run(problem, SearchListener.NONE, new Cancellation(), ResumePoint.NONE);
  }

  /**
   * {@link #run(Problem)} of a cost, so a lambda or method reference returning a double needs no cast (a lambda
   * returning an {@link Evaluation} is then typed as a {@link Problem} first, e.g. {@code Problem p = x -> ...}).
   */
  public SearchResult run(Objective objective) {
    return run((Problem) objective);
  }

  /** {@link #run(Problem, SearchListener, Cancellation, ResumePoint)} of a cost. */
  public SearchResult run(Objective objective, SearchListener listener, Cancellation cancellation,
      ResumePoint resume) {
    return run((Problem) objective, listener, cancellation, resume);
  }

  /** {@link #run(Problem, SearchListener, Cancellation, ResumePoint, EvaluationPool)} of a cost. */
  public SearchResult run(Objective objective, SearchListener listener, Cancellation cancellation,
      ResumePoint resume, EvaluationPool pool) {
    return run((Problem) objective, listener, cancellation, resume, pool);
  }

  /** {@link #run(Problem, SearchListener, Cancellation, List)} of a cost. */
  public SearchResult run(
      Objective objective, SearchListener listener, Cancellation cancellation, List<RestartResult> completed) {
    return run((Problem) objective, listener, cancellation, completed);
  }

  /** {@link #run(Problem, SearchListener, Cancellation, ResumePoint, EvaluationPool)} on its own pool. */
  public SearchResult run(Problem problem, SearchListener listener, Cancellation cancellation, ResumePoint resume) {
    try (EvaluationPool pool = new EvaluationPool(settings.threads())) {
      return run(problem, listener, cancellation, resume, pool);
    }
  }

  /** {@code run} with completed restarts only (a Commons run, or a run folder without checkpoints). */
  public SearchResult run(
      Problem problem, SearchListener listener, Cancellation cancellation, List<RestartResult> completed) {
    return run(problem, listener, cancellation, new ResumePoint(completed, List.of()));
  }

  /**
   * Runs the restarts not completed in {@code resume} and returns them together with the completed ones.
   *
   * @param listener sees each restart's progress live (calls serialized)
   * @param cancellation when cancelled, running restarts stop before their next ask (a generation; COMMONS: one
   *     evaluation), restarts not yet started are skipped, and the result keeps the best so far with
   *     {@code interrupted() == true}
   * @param resume restarts finished by an earlier run with the same settings, and checkpoints of those that
   *     were not; they must match these settings' plans
   * @param pool the threads every evaluation runs on (shared with other searches of the same optimization)
   * @throws RuntimeException the first (by restart index) exception thrown by the problem or the listener;
   *     the other restarts are stopped first
   */
  public SearchResult run(Problem problem, SearchListener listener, Cancellation cancellation,
      ResumePoint resume, EvaluationPool pool) {
    Objects.requireNonNull(problem, "problem");
    Objects.requireNonNull(cancellation, "cancellation");
    Objects.requireNonNull(pool, "pool");
    SearchListener serial = serialized(Objects.requireNonNull(listener, "listener"));
    List<Integer> todo = remaining(resume.completed());
    Map<Integer, RestartState> states = checkpoints(resume, todo);
    AtomicBoolean abort = new AtomicBoolean();
    SearchRun run = new SearchRun(settings, dimension, problem, transforms, enough, serial, pool,
        () -> cancellation.isCancelled() || abort.get(), clock, clock.getAsLong());
    return sequential() ? runInTurn(run, resume, states, abort) : runAtOnce(run, resume, todo, states, abort);
  }

  /** Independent restarts, all submitted at once. */
  private SearchResult runAtOnce(SearchRun run, ResumePoint resume, List<Integer> todo,
      Map<Integer, RestartState> states, AtomicBoolean abort) {
    List<RestartResult> results = new ArrayList<>(resume.completed());
    AtomicInteger skipped = new AtomicInteger(); // not started: the wall time was up
    List<Future<Optional<RestartResult>>> futures = new ArrayList<>();
    for (int k : todo) {
      RestartRun restart = new RestartRun(plan(k, List.of()), run, states.get(k), 0, null);
      futures.add(run.pool().submit(() -> {
        if (run.timeUp() && !run.stopRequested()) {
          skipped.incrementAndGet();
          return Optional.empty();
        }
        return restart.run();
      }));
    }
    collect(futures, results, abort);
    long completed = results.stream().filter(RestartResult::completed).count();
    return SearchResult.of(results, completed + skipped.get() < settings.restarts());
  }

  /** Restarts one after another, each planned from the ones before it; each generation still in parallel. */
  private SearchResult runInTurn(SearchRun run, ResumePoint resume, Map<Integer, RestartState> states,
      AtomicBoolean abort) {
    List<RestartResult> results = new ArrayList<>(resume.completed());
    boolean[] finished = {false};
    Future<Optional<RestartResult>> task = run.pool().submit(() -> {
      long total = results.stream().mapToLong(RestartResult::evaluations).sum();
      Evaluation best = new SearchResult(results, true).best().map(RestartResult::best).orElse(null);
      finished[0] = !results.isEmpty() && endsSearch(results, total, best);
      while (!finished[0] && !run.stopRequested()) {
        Optional<RestartPlan> plan = strategy.plan(results.size(), results);
        if (plan.isEmpty() || (settings.maxEvaluations() > 0 && total >= settings.maxEvaluations())
            || run.timeUp()) {
          finished[0] = true;
          break;
        }
        int k = plan.get().restart();
        Optional<RestartResult> r = new RestartRun(plan.get(), run, states.get(k), total, best).run();
        if (r.isEmpty()) {
          break;
        }
        synchronized (results) {
          results.add(r.get());
        }
        if (!r.get().completed()) {
          break;
        }
        total += r.get().evaluations();
        best = best == null || r.get().best().beats(best) ? r.get().best() : best;
        finished[0] = endsSearch(results, total, best);
      }
      return Optional.empty();
    });
    collect(List.of(task), new ArrayList<>(), abort);
    synchronized (results) {
      return SearchResult.of(results, !finished[0]);
    }
  }

  /**
   * Whether no restart starts after the last of {@code results} (completed): it used the search's budget or its
   * "enough" predicate held, or the predicate holds now that it ended ({@link SearchProgress#ended}).
   */
  private boolean endsSearch(List<RestartResult> results, long total, Evaluation best) {
    RestartResult last = results.get(results.size() - 1);
    return last.stop().endsSearch() || (enough != Enough.NEVER
        && enough.test(new SearchProgress(last.restart(), last.generations(), total, last.best(), best, false, true,
            last.diverged())));
  }

  /** Waits for every task, even after a failure (so restarts never outlive run()); rethrows the first failure. */
  private static void collect(List<Future<Optional<RestartResult>>> futures, List<RestartResult> results,
      AtomicBoolean abort) {
    RuntimeException failure = null;
    boolean callerInterrupted = false;
    for (Future<Optional<RestartResult>> future : futures) {
      while (true) {
        try {
          future.get().ifPresent(results::add);
          break;
        } catch (InterruptedException e) {
          callerInterrupted = true; // treat like a cancel, but still wait so restarts never outlive run()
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
    if (callerInterrupted) {
      Thread.currentThread().interrupt();
    }
    if (failure != null) {
      throw failure;
    }
  }

  /**
   * Checks that {@code resume} belongs to this search (plans: seeds, populations; dimension, covariance mode,
   * restart indices), so a resumed run can be refused before anything is written.
   *
   * @throws IllegalArgumentException naming the first restart or checkpoint that does not fit
   */
  public void check(ResumePoint resume) {
    checkpoints(resume, remaining(resume.completed()));
  }

  private RestartPlan plan(int k, List<RestartResult> earlier) {
    return strategy.plan(k, earlier).orElseThrow(() -> new IllegalArgumentException("restart " + k
        + " is beyond the " + settings.restarts() + " restarts asked"));
  }

  /** The checkpoints by restart, after checking that they belong to this search and are not completed. */
  private Map<Integer, RestartState> checkpoints(ResumePoint resume, List<Integer> todo) {
    Map<Integer, RestartState> byRestart = new HashMap<>();
    List<RestartResult> done = sorted(resume.completed());
    for (RestartState s : resume.interrupted()) {
      int k = s.restart();
      String what = "checkpoint of restart " + k;
      require(settings.strategy().checkpointed(), what + ": only the default engine has them");
      require(todo.contains(k), what + ": that restart completed or is beyond the " + settings.restarts() + " asked");
      require(!sequential() || k == done.size(), what + ": the restarts run in turn, and " + done.size()
          + " completed");
      require(byRestart.put(k, s) == null, what + " appears twice");
      RestartPlan plan = plan(k, sequential() ? done : List.of());
      require(s.seed() == plan.seed(), what + " was written with another seed");
      require(s.population() == plan.population(), what + " has population " + s.population()
          + ", these settings give " + plan.population());
      require(s.plan() == null || s.plan().equals(plan), what + " was planned otherwise (another restart schedule)");
      require(s.engine().dimension() == dimension, what + " has " + s.engine().dimension() + " values, expected "
          + dimension);
      require(s.engine().diagonal() == (settings.covariance() == SearchSettings.Covariance.DIAGONAL),
          what + " has another covariance mode");
      require(s.engine().startSigma() == plan.sigma(), what + " started with another sigma");
      try {
        transforms.restore(plan, dimension, s.transform());
      } catch (IllegalArgumentException e) {
        throw new IllegalArgumentException(what + ": " + e.getMessage(), e);
      }
    }
    return byRestart;
  }

  /** Indices still to run, after checking that the completed ones belong to this search. */
  private List<Integer> remaining(List<RestartResult> completed) {
    Set<Integer> done = new HashSet<>();
    List<RestartResult> ordered = sorted(completed);
    for (int i = 0; i < ordered.size(); i++) {
      RestartResult r = ordered.get(i);
      int k = r.restart();
      String what = "resumed restart " + k;
      require(sequential() || k < settings.restarts(), what + " is beyond the " + settings.restarts()
          + " restarts asked");
      require(r.completed(), what + " did not complete");
      require(done.add(k), what + " appears twice");
      require(!sequential() || k == i, what + ": the restarts run in turn, and restart " + i + " is missing");
      Optional<RestartPlan> plan = strategy.plan(k, sequential() ? ordered.subList(0, i) : List.of());
      require(plan.isPresent(), what + " is beyond the " + settings.restarts() + " restarts asked");
      require(r.seed() == plan.get().seed(), what + " was run with another seed");
      require(r.population() == plan.get().population(), what + " was run with population " + r.population()
          + ", these settings give " + plan.get().population());
      require(r.bestX().size() == dimension, what + " has " + r.bestX().size() + " values, expected " + dimension);
    }
    List<Integer> todo = new ArrayList<>();
    if (sequential()) {
      todo.add(ordered.size());
    } else {
      for (int k = 0; k < settings.restarts(); k++) {
        if (!done.contains(k)) {
          todo.add(k);
        }
      }
    }
    return todo;
  }

  private static List<RestartResult> sorted(List<RestartResult> results) {
    return results.stream().sorted(java.util.Comparator.comparingInt(RestartResult::restart)).toList();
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
      public synchronized void onCheckpoint(RestartState state) {
        target.onCheckpoint(state);
      }

      @Override
      public synchronized void onRestartDone(RestartResult result) {
        target.onRestartDone(result);
      }
    };
  }
}
