package org.swim2d.control.spec;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.swim2d.control.base.SetPoint;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;

/**
 * A named optimization setting of a character (docs/original.md section 7): the cost of paper eq. 9 and the
 * CMA-ES budget, plus the optional depth term, settling time and fluid variants that go beyond the paper; or,
 * instead of eq. 9's weights, requirements that must hold and an objective (docs/authoring.md, "Requirements and
 * objective"); and the experiment's own fluid and set-point.
 *
 * @param name e.g. {@code speed1}; {@code default} is the one run when none is named
 * @param seconds episode length, s
 * @param goalSpeed v_goal of E_speed, m/s
 * @param goalDisplacement x_goal of E_disp, m
 * @param weights w_k of each weighted cost term by name (w1..w4 of eq. 9: speed, displacement, energy,
 *     orientation; w5: depth; {@link org.swim2d.control.cost.Terms})
 * @param orientationThreshold deviation below which E_orientation adds nothing, rad (0.1 pi)
 * @param iterations CMA-ES generation cap
 * @param stopCost stop once the best cost is at most this
 * @param printEvery progress line every this many generations
 * @param population lambda, or 0 for the default 4 + floor(3 ln n)
 * @param sigma initial step size
 * @param initialValue every coordinate of the start vector
 * @param depthThreshold depth below the surface that costs nothing, m (the depth term, beyond eq. 9: per counted
 *     step, {@code w5 max(0, depth - threshold)} with depth = surface height - root y)
 * @param settleSeconds the per-step terms count only steps that end after this time, s (0 = from the first step)
 * @param fluidVariants if not empty, the cost is the mean over these fluids (each a scaling of the episode's
 *     fluid), for controllers that must be robust; the statistics stay those of the episode's own fluid
 * @param requirements what must hold, in the file's order (empty for an experiment of eq.-9 weights)
 * @param objective what is minimised or maximised among the strokes that satisfy the requirements; null for an
 *     experiment of eq.-9 weights (which then has no requirements)
 * @param fluid the experiment's own fluid over the default water ({@link FluidSpec#NONE}: water)
 * @param setPoint the pitch and depth to hold (the balance layer's input, the pitch measure's reference)
 * @param paths for a course (docs/steering.md, "The course experiment"): the path its episode follows, every
 *     waypoint with its time limit; each waypoint is a requirement ({@code waypoint1}, ...) besides
 *     {@code requirements}; several paths (a course over many paths: {@code "paths"}, {@code "randomPaths"}) are one
 *     episode each, every path's requirements named {@code <path>.<requirement>} and the objective their mean;
 *     empty for any other experiment
 * @param maxEvaluations the search's budget of evaluations for an experiment of requirements
 *     ({@code "search": {"maxEvaluations": N}}), 0 for the default ({@link #DEFAULT_MAX_EVALUATIONS}); 0 for an
 *     experiment of eq.-9 weights (no budget)
 * @param start a parameter file whose values start the search, slot by slot by name ({@code "search": {"start":
 *     "../params/x.csv"}}; slots it lacks start at {@code initialValue}), e.g. a course from the creature's
 *     straight stroke; null: every slot at {@code initialValue}
 * @param startDepth how far below the surface the root centre starts, m ({@code "startDepth"}; 0: on the water
 *     line, as the original placed every swimmer)
 * @param stepping the experiment's own stepping over its default world ({@code "world"}; {@link WorldSpec#NONE}:
 *     the default, {@link #world()})
 * @param randomPaths how a course's paths were drawn ({@code "randomPaths"}), or null
 * @param limits the speed and slack a course's time limits were made from ({@code "within": {"speed": ..}}), or
 *     null (given per waypoint)
 * @param gains the path follower's gains fixed by the experiment (a steering experiment made from a creature's
 *     defaults, whose layout has no steering slots), or null for the character's ({@link CharacterSpec#steeringGains})
 * @param disturbance a push and a current during the episode ({@code "disturbance"}), or null for none
 */
public record ExperimentSpec(
    String name,
    String description,
    double seconds,
    double goalSpeed,
    double goalDisplacement,
    Weights weights,
    double orientationThreshold,
    int iterations,
    double stopCost,
    int printEvery,
    int population,
    double sigma,
    double initialValue,
    double depthThreshold,
    double settleSeconds,
    List<FluidVariant> fluidVariants,
    List<RequirementSpec> requirements,
    ObjectiveSpec objective,
    FluidSpec fluid,
    SetPoint setPoint,
    List<PathSpec> paths,
    long maxEvaluations,
    java.nio.file.Path start,
    double startDepth,
    WorldSpec stepping,
    RandomPaths randomPaths,
    CourseLimits limits,
    SteeringGains gains,
    Disturbance disturbance) {
  public static final String DEFAULT = "default";
  /**
   * The default budget of evaluations of an experiment of requirements: about four times the longest restart the
   * gallery's creatures needed to meet theirs (docs/optimizer.md, "The default search for requirements").
   */
  public static final long DEFAULT_MAX_EVALUATIONS = 20_000;
  /** The default initial step size of an experiment of requirements (the slots' ranges are about [-1, 1]). */
  public static final double GOALS_SIGMA = 0.3;
  /** The default generation cap of a restart of an experiment of requirements: the budget ends a search first. */
  public static final int GOALS_ITERATIONS = 10_000;
  /**
   * Physics steps per 60-Hz control step of an experiment of requirements (docs/physics.md, "Convergence"): the
   * fewest at which halving the physics step changes the gallery's speeds and work by at most 3 %.
   */
  public static final int GOALS_SUBSTEPS = 16;
  /**
   * How a physics step of an experiment of requirements integrates the paper's drag (docs/physics.md, "Convergence"):
   * implicitly, stable on the light parts whose explicit drag overshoots.
   */
  public static final Integration GOALS_INTEGRATION = Integration.IMPLICIT;
  /**
   * Where an experiment of requirements evaluates its drives (docs/physics.md, "Convergence"): at every physics
   * sub-step. Held over the control step, as the original does, the gallery eel's work still moved 4.9 % from 60 x 16
   * to 60 x 32; evaluated at every sub-step, strokes optimized at 60 x 16 move by at most 3 % (the cost is the same).
   */
  public static final DriveUpdate GOALS_DRIVE = DriveUpdate.SUBSTEP;
  /** The most generations of a restart (the command line's --iterations bound). */
  public static final int MAX_ITERATIONS = 10_000_000;
  /** The largest population (the search's own bound). */
  public static final int MAX_POPULATION = 1 << 20;
  /** The largest budget of evaluations a file may give (years of evaluations on any machine). */
  public static final int MAX_EVALUATIONS = 1_000_000_000;

  public ExperimentSpec {
    fluidVariants = List.copyOf(fluidVariants);
    requirements = List.copyOf(requirements);
    if (!requirements.isEmpty() && objective == null) {
      throw new IllegalArgumentException(name + ": requirements need an objective");
    }
    Objects.requireNonNull(weights, "weights");
    if (objective != null && (!fluidVariants.isEmpty() || !weights.isZero())) {
      throw new IllegalArgumentException(name + ": an experiment of requirements has no weights or fluid variants");
    }
    Objects.requireNonNull(fluid, "fluid");
    Objects.requireNonNull(setPoint, "setPoint");
    Objects.requireNonNull(stepping, "stepping");
    if (!(startDepth >= 0 && Double.isFinite(startDepth))) {
      throw new IllegalArgumentException(name + ": the start depth must be finite and >= 0, was " + startDepth);
    }
    paths = List.copyOf(paths);
    if (!paths.isEmpty()) {
      if (objective == null) {
        throw new IllegalArgumentException(name + ": a course needs an objective");
      }
      java.util.Set<String> names = new java.util.HashSet<>();
      for (PathSpec path : paths) {
        if (!names.add(path.name())) {
          throw new IllegalArgumentException(name + ": two of a course's paths are named " + path.name());
        }
        for (Waypoint w : path.waypoints()) {
          if (!(w.within() <= seconds)) {
            throw new IllegalArgumentException(name + ": every waypoint of a course needs a time limit within the "
                + "episode's " + seconds + " s, was " + w.within());
          }
        }
      }
    }
    if ((randomPaths != null || limits != null || gains != null) && paths.isEmpty()) {
      throw new IllegalArgumentException(name + ": random paths, time limits from a speed and fixed steering gains "
          + "are a course's");
    }

    if (start != null && objective == null) {
      throw new IllegalArgumentException(name + ": a start file is for an experiment of requirements");
    }
    if (maxEvaluations < 0 || (maxEvaluations > 0 && objective == null)) {
      throw new IllegalArgumentException(name + ": a budget of evaluations is >= 1 and only for requirements, was "
          + maxEvaluations);
    }
  }

  /** The search's budget of evaluations: the experiment's, else the default; 0 (none) for eq.-9 weights. */
  public long searchBudget() {
    return objective == null ? 0 : maxEvaluations > 0 ? maxEvaluations : DEFAULT_MAX_EVALUATIONS;
  }

  /** True for a course: the episode follows {@link #path()} and its waypoints are requirements. */
  public boolean isCourse() {
    return !paths.isEmpty();
  }

  /** A course's (first) path, or null for any other experiment. */
  public PathSpec path() {
    return paths.isEmpty() ? null : paths.get(0);
  }

  /** True for a course over several paths, one episode each. */
  public boolean isManyPaths() {
    return paths.size() > 1;
  }

  /**
   * The same experiment along {@code p} alone (its time limits as {@code p} gives them, every waypoint with one):
   * one episode of a course over many paths, or a course swum along another path.
   */
  public ExperimentSpec withPath(PathSpec p) {
    // One of many paths ends at its own last limit, as a course of that path alone would; another path of a
    // course may need longer than the experiment's episode.
    double last = p.lastLimit();
    double length = last == Double.POSITIVE_INFINITY ? seconds : isManyPaths() ? last : Math.max(seconds, last);
    return new ExperimentSpec(name, description, length, goalSpeed, goalDisplacement, weights, orientationThreshold, iterations, stopCost,
        printEvery, population, sigma, initialValue, depthThreshold, settleSeconds, fluidVariants, requirements,
        objective, fluid, setPoint, List.of(p), maxEvaluations, start, startDepth, stepping, null, limits, gains,
        disturbance);
  }

  /** The same experiment with {@code d} over its own disturbance (a command line's push or current). */
  public ExperimentSpec withDisturbance(Disturbance d) {
    return new ExperimentSpec(name, description, seconds, goalSpeed, goalDisplacement, weights,
        orientationThreshold, iterations, stopCost, printEvery, population, sigma, initialValue, depthThreshold,
        settleSeconds, fluidVariants, requirements, objective, fluid, setPoint, paths, maxEvaluations, start,
        startDepth, stepping, randomPaths, limits, gains, disturbance == null ? d : disturbance.and(d));
  }

  /** The experiment's disturbance, {@link Disturbance#NONE} if it has none. */
  public Disturbance disturbanceOrNone() {
    return disturbance == null ? Disturbance.NONE : disturbance;
  }

  /** True if the experiment states requirements and an objective instead of eq.-9 weights. */
  public boolean hasGoals() {
    return objective != null;
  }

  /** The weight w_k of the cost term {@code term} (0 for a term without a weight). */
  public double weight(String term) {
    return weights.get(term);
  }

  /**
   * How the world of this experiment steps when no option says otherwise: for an experiment of eq.-9 weights the
   * original's ({@link WorldSettings#defaults()}: 60 Hz, one physics step, 8/3 iterations), bit for bit; for one of
   * requirements {@link #GOALS_SUBSTEPS} physics steps per control step, the {@link #GOALS_INTEGRATION} drag and the
   * {@link #GOALS_DRIVE} drives; then the keys of its {@code "world"}.
   */
  public WorldSettings world() {
    WorldSettings base = WorldSettings.defaults();
    if (hasGoals()) {
      base = base.withSubsteps(GOALS_SUBSTEPS).withIntegration(GOALS_INTEGRATION).withDrive(GOALS_DRIVE);
    }
    return stepping.over(base);
  }

  /** The experiment's fluid: {@code base} (the default water) with the keys the experiment gives replaced. */
  public FluidParams fluidOver(FluidParams base) {
    return fluid.over(base);
  }

  /**
   * One fluid of a robust experiment: the episode's fluid with its density and drag coefficient multiplied.
   *
   * @param densityScale factor on the fluid density rho, > 0
   * @param dragScale factor on the drag coefficient C_d, >= 0
   * @param weights the cost weights in this fluid, or null for the experiment's own (e.g. a light fluid where
   *     only forward speed counts)
   */
  public record FluidVariant(double densityScale, double dragScale, Weights weights) {
    public static final FluidVariant NOMINAL = new FluidVariant(1, 1);

    public FluidVariant(double densityScale, double dragScale) {
      this(densityScale, dragScale, null);
    }

    public FluidVariant {
      if (!(Double.isFinite(densityScale) && densityScale > 0)) {
        throw new IllegalArgumentException("density scale must be finite and > 0, was " + densityScale);
      }
      if (!(Double.isFinite(dragScale) && dragScale >= 0)) {
        throw new IllegalArgumentException("drag scale must be finite and >= 0, was " + dragScale);
      }
    }

    /** The episode's own fluid and weights: a robust cost reuses the main episode for it. */
    public boolean isNominal() {
      return densityScale == 1 && dragScale == 1 && weights == null;
    }
  }

  /**
   * The cost weights by term name (the weighted terms of {@code cost.Terms}: w1..w4 of eq. 9, speed, displacement,
   * energy, orientation, then w5, depth, ...), each finite and >= 0, every weighted term named ({@link #of}).
   */
  public record Weights(Map<String, Double> values) {
    public Weights {
      for (double w : values.values()) {
        if (!(Double.isFinite(w) && w >= 0)) {
          throw new IllegalArgumentException("weights must be finite and >= 0, were " + values);
        }
      }
      values = Collections.unmodifiableMap(new LinkedHashMap<>(values));
    }

    /**
     * The weights of {@code names} (the weighted terms, in their order: {@code Terms.weightNames()}), each the one
     * {@code given} has or 0; a name {@code given} has that is not among them is refused.
     */
    public static Weights of(List<String> names, Map<String, Double> given) {
      Map<String, Double> all = new LinkedHashMap<>();
      for (String name : names) {
        all.put(name, 0.0);
      }
      for (Map.Entry<String, Double> e : given.entrySet()) {
        if (!all.containsKey(e.getKey())) {
          throw new IllegalArgumentException("no weighted cost term '" + e.getKey() + "' (known: "
              + String.join(", ", names) + ")");
        }
        all.put(e.getKey(), e.getValue());
      }
      return new Weights(all);
    }

    /** The weight of {@code term} (0 if the term is not weighted). */
    public double get(String term) {
      Double w = values.get(term);
      return w == null ? 0 : w;
    }

    /** True if every weight is 0. */
    public boolean isZero() {
      return values.values().stream().allMatch(w -> w == 0);
    }
  }

  /** The same experiment with other cost weights (a fluid variant's). */
  public ExperimentSpec withWeights(Weights w) {
    return new ExperimentSpec(name, description, seconds, goalSpeed, goalDisplacement, w, orientationThreshold,
        iterations, stopCost, printEvery, population, sigma, initialValue, depthThreshold, settleSeconds,
        fluidVariants, requirements, objective, fluid, setPoint, paths, maxEvaluations, start, startDepth,
        stepping, randomPaths, limits, gains, disturbance);
  }

  /** The same experiment scored in one fluid only (what each variant of a robust experiment runs). */
  public ExperimentSpec withoutFluidVariants() {
    return new ExperimentSpec(name, description, seconds, goalSpeed, goalDisplacement, weights,
        orientationThreshold, iterations, stopCost, printEvery, population, sigma, initialValue, depthThreshold,
        settleSeconds, List.of(), requirements, objective, fluid, setPoint, paths, maxEvaluations, start, startDepth,
        stepping, randomPaths, limits, gains, disturbance);
  }

  public boolean isDefault() {
    return DEFAULT.equals(name);
  }
}
