package org.swim2d.optimize.cost;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ForkJoinTask;
import java.util.function.IntFunction;
import java.util.function.Supplier;
import org.swim2d.control.BlowUp;
import org.swim2d.control.Episode;
import org.swim2d.control.Push;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.StepObserver;
import org.swim2d.control.StrokeMetrics;
import org.swim2d.control.SwimStatistics;
import org.swim2d.control.Swimmer;
import org.swim2d.control.measure.Goals;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.Disturbance;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.ImpossibleBodyException;
import org.swim2d.control.spec.SteeringGains;
import org.swim2d.control.steer.PathFollower;
import org.swim2d.physics.FluidParams;
import org.swim2d.search.Evaluation;

/**
 * Runs one episode of a character and experiment for a parameter vector and scores it. Thread-safe: each call
 * builds its own world, so evaluations may run in parallel and stay bit-identical.
 *
 * <p>A robust experiment (one with {@link ExperimentSpec#fluidVariants()}) also runs one episode per fluid variant;
 * its cost and terms are the means over the variants (the nominal variant reuses the main episode; a variant may
 * weigh the terms its own way), while the
 * statistics are those of the main episode in the settings' own fluid.
 *
 * <p>A course's episode ({@link ExperimentSpec#isCourse}) is steered along its path by a {@link PathFollower}
 * and ends when the last waypoint is reached (or after the experiment's seconds).
 *
 * <p>Each episode builds the body its vector gives (a character's morphology slots); a vector whose body cannot be
 * built is not a crash but a penalised result ({@link #impossibleBody}).
 *
 * @param character the creature
 * @param experiment cost weights, goals and episode length
 * @param settings fluid, world stepping and legacy switches
 */
public record Evaluator(CharacterSpec character, ExperimentSpec experiment, EpisodeSettings settings) {
  /** Cost of a simulation that blew up (NaN or runaway state): large, finite, never a crash. */
  public static final double BLOW_UP_PENALTY = 1e12;

  /**
   * The episode this evaluator runs, not yet stepped (the GUI steps it frame by frame): its swimmer at the
   * experiment's start depth, steered to the experiment's set-point.
   */
  public Episode newEpisode(double[] params) {
    Disturbance d = experiment.disturbanceOrNone();
    Episode e = Episode.of(character, params, d.hasCurrent() ? settings.withFluid(current(settings.fluid(), d))
        : settings).endOn(blowUpCauses(experiment));
    if (experiment.startDepth() > 0) {
      e.swimmer().lower(experiment.startDepth());
    }
    e.swimmer().steer(experiment.setPoint());
    if (d.hasPush()) {
      e.observe(new Push(e.swimmer(), d.pushAt(), d.pushX(), d.pushY()));
    }
    return e;
  }

  /**
   * The blow-up causes that end an episode of {@code x} (docs/physics.md, "Blow-ups"): for an experiment of
   * requirements every cause the detector knows; for one of eq.-9 weights the original's, non-finite and runaway,
   * so that the paper's strokes replay bit for bit (the paddle's fastest rides JBox2D's rotation cap), the others
   * noted as {@link EpisodeResult#tolerated}.
   */
  public static int blowUpCauses(ExperimentSpec x) {
    return x.hasGoals() ? BlowUp.ALL : BlowUp.ORIGINAL;
  }

  /** {@code fluid} flowing as the disturbance's current: its velocity along x and up, over the whole episode. */
  public static FluidParams current(FluidParams fluid, Disturbance d) {
    return fluid.withFlowVelocity(d.currentX()).withFlowVelocityUp(d.currentY());
  }

  /**
   * The gains a course's follower steers {@code params} with: the experiment's own when it fixes them (a steering
   * experiment made from a creature's defaults), else the character's ({@link CharacterSpec#steeringGains}).
   */
  public SteeringGains gains(double[] params) {
    return experiment.gains() != null ? experiment.gains() : character.steeringGains(params);
  }

  /** The experiment's requirements and objective: the constraints' names and number before anything runs. */
  public Goals goals() {
    return Goals.of(experiment);
  }

  /**
   * For a course ({@link ExperimentSpec#isCourse}), the path follower that steers {@code e}'s swimmer along the
   * experiment's path with the gains {@code params} gives ({@link CharacterSpec#steeringGains}), already observing
   * {@code e}; null for any other experiment.
   */
  public PathFollower follower(Episode e, double[] params) {
    return follower(e, gains(params));
  }

  /** As {@link #follower(Episode, double[])} with the gains given. */
  public PathFollower follower(Episode e, SteeringGains gains) {
    if (!experiment.isCourse()) {
      return null;
    }
    PathFollower f = new PathFollower(e.swimmer(), experiment.path(), gains);
    e.observe(f);
    return f;
  }

  /**
   * Steps {@code e} for {@code steps} steps, or for a course ({@code follower} not null) until its last waypoint
   * is reached; false if the simulation blew up.
   */
  public static boolean run(Episode e, long steps, PathFollower follower) {
    if (follower == null) {
      return e.run(steps);
    }
    for (long k = 0; k < steps && !follower.done(); k++) {
      if (!e.step()) {
        return false;
      }
    }
    return true;
  }

  /** As {@link #run}, ending also once the waypoint steered to is past its time limit. */
  private static boolean runUntilMiss(Episode e, long steps, PathFollower follower) {
    org.swim2d.control.spec.PathSpec path = follower.path();
    for (long k = 0; k < steps && !follower.done(); k++) {
      if (!e.step()) {
        return false;
      }
      if (!follower.done() && e.time() > path.get(follower.reached()).within() + 1e-9) {
        return true;
      }
    }
    return true;
  }

  /** Evaluates {@code params} over the experiment's episode length. */
  public EpisodeResult evaluate(double[] params) {
    return evaluate(params, experiment.seconds(), List.of());
  }

  /**
   * Only the cost, for the optimizer: +infinity for a simulation that blew up, NaN for a body that cannot be built
   * (not simulated), which the search both turns into its finite penalty and counts as penalised, apart.
   */
  public double cost(double[] params) {
    EpisodeResult r = evaluate(params);
    return r.notSimulated() ? Double.NaN : r.blownUp() ? Double.POSITIVE_INFINITY : r.cost();
  }

  /**
   * What the search evaluates: for an experiment of requirements the objective and the constraints, f
   * ({@link EpisodeResult#objective()}) and g ({@link EpisodeResult#constraints()}), for one of eq.-9 weights the
   * cost; NaN for a body that cannot be built, +infinity for a simulation that blew up, with its cause's word
   * ({@link BlowUp#id}), which the search turns into its penalty and counts by cause.
   */
  public Evaluation evaluation(double[] params) {
    return evaluationOf(evaluate(params));
  }

  /** {@link #evaluation(double[])} of an episode already run. */
  public static Evaluation evaluationOf(EpisodeResult r) {
    Evaluation e = Evaluation.of(r.notSimulated() ? Double.NaN : r.objective(), r.constraints());
    return r.blowUp() == null ? e : e.because(r.blowUp().id());
  }

  /**
   * Evaluates {@code params} for {@code seconds} (any length; the experiment's own is the cost's usual window),
   * with extra observers such as a trace writer.
   */
  public EpisodeResult evaluate(double[] params, double seconds, List<StepObserver> extra) {
    if (experiment.isManyPaths()) {
      return manyPaths(params, extra);
    }
    return evaluate(params, seconds, extra, false);
  }

  /**
   * As above; with {@code stopAtMiss} a course's episode also ends once a waypoint's time limit passes without it
   * (every requirement's value is then fixed: the closest approaches count up to the limits, a waypoint never
   * steered to counts its predecessor's miss; the finish is then the time it ended).
   */
  private EpisodeResult evaluate(double[] params, double seconds, List<StepObserver> extra, boolean stopAtMiss) {
    Episode e;
    try {
      e = newEpisode(params);
    } catch (ImpossibleBodyException impossible) {
      return impossibleBody(experiment);
    }
    if (extra.isEmpty()) {
      e.world().fluid().setRecording(false); // only observers could read the fluid's record of the last step
    }
    CostFunction cost = new CostFunction(experiment);
    SwimStatistics stats = new SwimStatistics(0, experiment.settleSeconds());
    EpisodeResult main;
    try {
      PathFollower follower = follower(e, params); // a course's: steers before the cost reads the step
      e.observe(cost).observe(stats);
      extra.forEach(e::observe);
      if (stopAtMiss && follower != null) {
        runUntilMiss(e, Episode.stepsFor(seconds, e.dt()), follower);
      } else {
        run(e, Episode.stepsFor(seconds, e.dt()), follower);
      }
      main = result(e, cost, stats);
    } finally {
      e.release(); // the next evaluation on this thread reuses the world (a new JBox2D World costs ~0.8 MB)
    }
    return withFluidVariants(main, params, seconds);
  }

  /**
   * For a robust experiment, {@code main} (the episode in the settings' own fluid) combined with one episode per
   * other fluid variant: cost and terms are the means over the variants, statistics stay {@code main}'s. For any
   * other experiment, {@code main} itself. The GUI calls this with the episode it stepped, so its end-of-episode
   * cost is the optimizer's.
   */
  public EpisodeResult withFluidVariants(EpisodeResult main, double[] params, double seconds) {
    List<ExperimentSpec.FluidVariant> variants = experiment.fluidVariants();
    if (variants.isEmpty()) {
      return main;
    }
    EpisodeResult[] results = new EpisodeResult[variants.size()];
    runForked(results, i -> {
      ExperimentSpec.FluidVariant v = variants.get(i);
      if (v.isNominal()) {
        results[i] = main;
        return null;
      }
      return () -> variant(v).evaluate(params, seconds, List.of());
    });
    List<CostTerms> terms = new ArrayList<>(variants.size());
    boolean blown = main.blownUp();
    BlowUp cause = main.blowUp();
    for (EpisodeResult r : results) {
      blown |= r.blownUp();
      cause = cause != null ? cause : r.blowUp();
      terms.add(r.terms());
    }
    CostTerms mean = CostTerms.mean(terms);
    double total = mean.total();
    if (blown || !Double.isFinite(total)) {
      cause = cause != null || main.notSimulated() ? cause : BlowUp.NON_FINITE;
      blown = true;
      total = BLOW_UP_PENALTY;
    }
    return new EpisodeResult(total, mean, main.seconds(), main.steps(), main.meanSpeed(), main.finalX(),
        main.finalY(), main.finalAngle(), main.maxAbsAngleDeviation(), main.minWindowSpeed2s(), main.maxDepth(),
        main.energy(), blown, cause, main.tolerated(), main.goals(), main.stroke());
  }

  /**
   * Runs the episodes {@code episode.apply(i)} gives (null: slot i is already filled) into {@code results} by index,
   * so the same bits for any thread count. On the optimizer's pool they are forked, so idle workers take them: a
   * robust experiment's generation then splits into (variants x lambda) episodes instead of lambda evaluations. The
   * first failure, by index, is rethrown once all have run.
   */
  private static void runForked(EpisodeResult[] results, IntFunction<Supplier<EpisodeResult>> episode) {
    RuntimeException[] failures = new RuntimeException[results.length];
    List<ForkJoinTask<?>> episodes = new ArrayList<>();
    for (int i = 0; i < results.length; i++) {
      Supplier<EpisodeResult> run = episode.apply(i);
      if (run == null) {
        continue;
      }
      int slot = i;
      episodes.add(ForkJoinTask.adapt(() -> {
        try {
          results[slot] = run.get();
        } catch (RuntimeException e) {
          failures[slot] = e;
        }
      }));
    }
    if (ForkJoinTask.inForkJoinPool() && episodes.size() > 1) {
      ForkJoinTask.invokeAll(episodes);
    } else {
      episodes.forEach(ForkJoinTask::invoke);
    }
    for (RuntimeException e : failures) {
      if (e != null) {
        throw e;
      }
    }
  }

  /**
   * A course over many paths: one episode along each path (each until its last waypoint, or until a waypoint's
   * time limit passes without it: each of many episodes runs only as long as it tells the search something;
   * {@code extra} observes the first), run as the fluid variants are (forked on the optimizer's pool, each result
   * put back by index, so the same bits for any thread count); the constraints are every path's
   * ({@link Goals#combine}), the objective and the cost terms the means over the paths, the statistics the first
   * path's.
   */
  private EpisodeResult manyPaths(double[] params, List<StepObserver> extra) {
    List<org.swim2d.control.spec.PathSpec> paths = experiment.paths();
    EpisodeResult[] results = new EpisodeResult[paths.size()];
    runForked(results, i -> {
      Evaluator one = new Evaluator(character, experiment.withPath(paths.get(i)), settings);
      List<StepObserver> observers = i == 0 ? extra : List.of();
      return () -> one.evaluate(params, one.experiment().seconds(), observers, true);
    });
    EpisodeResult main = results[0];
    if (main.notSimulated()) {
      return impossibleBody(experiment);
    }
    List<CostTerms> terms = new ArrayList<>(results.length);
    List<org.swim2d.control.measure.GoalResult> goals = new ArrayList<>(results.length);
    boolean blown = false;
    BlowUp cause = null;
    for (EpisodeResult r : results) {
      blown |= r.blownUp();
      cause = cause != null ? cause : r.blowUp(); // the first path's that blew up
      terms.add(r.terms());
      goals.add(r.goals());
    }
    CostTerms mean = CostTerms.mean(terms);
    double total = mean.total();
    if (blown || !Double.isFinite(total)) {
      cause = cause != null ? cause : BlowUp.NON_FINITE;
      blown = true;
      total = BLOW_UP_PENALTY;
    }
    return new EpisodeResult(total, mean, main.seconds(), main.steps(), main.meanSpeed(), main.finalX(),
        main.finalY(), main.finalAngle(), main.maxAbsAngleDeviation(), main.minWindowSpeed2s(), main.maxDepth(),
        main.energy(), blown, cause, main.tolerated(), goals().combine(goals), main.stroke());
  }

  /** The evaluator of one fluid variant: its fluid, its weights if it has its own, no further variants. */
  private Evaluator variant(ExperimentSpec.FluidVariant v) {
    ExperimentSpec single = experiment.withoutFluidVariants();
    if (v.weights() != null) {
      single = single.withWeights(v.weights());
    }
    return new Evaluator(character, single, settings.withFluid(fluid(v)));
  }

  /**
   * The result of a vector whose body cannot be built: the penalty cost, all of it in the {@code body} term, no
   * step simulated, counted as blown up (so the search gives it its penalty and counts it as penalised).
   * {@code evaluate} refuses such a file with the reason instead ({@link CharacterSpec#bodyPlan}). The
   * experiment's requirements are unmeasured (NaN) and do not hold.
   */
  public static EpisodeResult impossibleBody(ExperimentSpec experiment) {
    return new EpisodeResult(BLOW_UP_PENALTY, CostTerms.of(Map.of("body", BLOW_UP_PENALTY)), 0, 0, Double.NaN,
        Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, true, null,
        null, Goals.of(experiment).unmeasured(), StrokeMetrics.NONE);
  }

  /** The settings' fluid with a variant's density and drag factors applied. */
  public FluidParams fluid(ExperimentSpec.FluidVariant v) {
    FluidParams f = settings.fluid();
    return f.withDensity(f.density() * v.densityScale()).withDragCoefficient(f.dragCoefficient() * v.dragScale());
  }

  /** The result of an episode observed by {@code cost} and {@code stats} so far (the GUI's HUD uses this). */
  public static EpisodeResult result(Episode e, CostFunction cost, SwimStatistics stats) {
    Swimmer s = e.swimmer();
    CostTerms terms = cost.terms(e);
    BlowUp cause = e.blowUp();
    double total = terms.total();
    if (!e.blownUp() && !Double.isFinite(total)) {
      cause = BlowUp.NON_FINITE; // the state stayed finite, a cost term did not
    }
    boolean blown = e.blownUp() || cause != null;
    if (blown) {
      total = BLOW_UP_PENALTY;
    }
    return new EpisodeResult(total, terms, stats.seconds(), stats.steps(), stats.meanSpeed(),
        s.root().getPosition().x - s.startX(), s.root().getPosition().y, s.root().getAngle(),
        stats.maxAngleDeviation(), stats.minWindowSpeed(), stats.maxDepth(), stats.energy(), blown, cause,
        e.tolerated(), cost.goals(), stats.stroke());
  }
}
