package org.swim2d.control.load;

import static org.swim2d.control.load.CourseReader.COURSE;
import static org.swim2d.control.load.CourseReader.disturbance;
import static org.swim2d.control.load.CourseReader.lastLimit;
import static org.swim2d.control.load.CourseReader.limited;
import static org.swim2d.control.load.CourseReader.limits;
import static org.swim2d.control.load.CourseReader.path;
import static org.swim2d.control.load.CourseReader.paths;
import static org.swim2d.control.load.CourseReader.randomPaths;
import static org.swim2d.control.load.RequirementReader.objective;
import static org.swim2d.control.load.RequirementReader.requirements;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.swim2d.control.base.SetPoint;
import org.swim2d.control.cost.Terms;
import org.swim2d.control.measure.Measures;
import org.swim2d.control.spec.CourseLimits;
import org.swim2d.control.spec.Disturbance;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.FluidSpec;
import org.swim2d.control.spec.ObjectiveSpec;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.control.spec.RandomPaths;
import org.swim2d.control.spec.RequirementSpec;
import org.swim2d.control.spec.Waypoint;
import org.swim2d.control.spec.WorldSpec;
import org.swim2d.physics.FluidModel;
import org.swim2d.physics.FluidSetting;
import org.swim2d.control.base.Messages;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;

/**
 * Reads {@code "experiments"}: the named optimization settings (the cost's goals and weights, or requirements and
 * an objective; the CMA-ES budget, settling, fluid variants, the experiment's own fluid and set-point;
 * docs/authoring.md), one of them named {@code default}.
 */
final class ExperimentReader {
  static final Section SECTION = new Section("experiments", Section.Scope.NEAREST);
  private static final Set<String> EXPERIMENT =
      Set.of("name", "description", "seconds", "goalSpeed", "goalDisplacement", "weights",
          "orientationThreshold", "iterations", "stopCost", "printEvery", "population", "sigma",
          "initialValue", "depthThreshold", "settle", "fluidVariants", "requirements", "objective", "fluid",
          "setPoint", "legacy", "path", "paths", "randomPaths", "within", "search", "startDepth", "world",
          "disturbance");
  private static final Set<String> SEARCH = Set.of("maxEvaluations", "start");
  private static final Set<String> WEIGHTS = Set.copyOf(Terms.weightNames());
  private static final Set<String> FLUID_VARIANT = Set.of("density", "drag", "weights");
  private static final Set<String> FLUID = FluidSetting.options().stream().map(FluidSetting::key)
      .collect(java.util.stream.Collectors.toUnmodifiableSet());
  private static final Set<String> SET_POINT = Set.of("pitch", "depth");
  private static final Set<String> WORLD = Set.of("hz", "substeps", "velocityIterations", "positionIterations",
      "integration", "drive");
  /** The most constraint-solver iterations per physics step a file may ask for (JBox2D's defaults are 8 and 3). */
  static final int MAX_SOLVER_ITERATIONS = 1000;
  /** The original fitness function's weights (docs/original.md section 6), for an experiment that gives none. */
  private static final ExperimentSpec.Weights ORIGINAL_WEIGHTS =
      ExperimentSpec.Weights.of(Terms.weightNames(), Map.of("speed", 10.0, "energy", 1.0, "orientation", 1.0));
  /** No weight: what an experiment of requirements has. */
  static final ExperimentSpec.Weights NO_WEIGHTS = ExperimentSpec.Weights.of(Terms.weightNames(), Map.of());

  private ExperimentReader() {}

  /**
   * Every experiment of the list, names unique, one of them {@code default}; a course's {@code path} is read
   * relative to {@code file} (the file that gives the list), and only a {@code steerable} character (a gait with
   * balance gains) may have one.
   */
  static List<ExperimentSpec> read(JsonNodes list, LegacyOverrides legacy, Path file, boolean steerable) {
    List<ExperimentSpec> experiments = new ArrayList<>();
    Set<String> names = new HashSet<>();
    for (JsonNodes e : list.elements()) {
      ExperimentSpec x = experiment(legacy.apply(e, EXPERIMENT), file, steerable);
      if (!names.add(x.name())) {
        throw e.error("duplicate experiment name '" + x.name() + "'");
      }
      experiments.add(x);
    }
    if (!names.contains(ExperimentSpec.DEFAULT)) {
      throw list.error("needs one experiment named 'default'");
    }
    return experiments;
  }

  private static ExperimentSpec experiment(JsonNodes e, Path file, boolean steerable) {
    List<String> courseKeys = COURSE.stream().filter(e::has).toList();
    if (courseKeys.size() > 1) {
      throw e.get(courseKeys.get(1)).error("a course gives one of " + String.join(", ", COURSE) + ", not "
          + String.join(" and ", courseKeys));
    }
    boolean course = courseKeys.size() == 1;
    if (e.has("within") && !course) {
      throw e.get("within").error("gives a course's time limits; an experiment without a path has none");
    }
    if (course && !steerable) {
      throw e.get(courseKeys.get(0)).error("a course is swum by the path follower, which steers a balance layer: "
          + "this character has none (a gait with balance gains, docs/steering.md)");
    }
    boolean goals = e.has("requirements") || e.has("objective") || course;
    if (goals && e.has("weights")) {
      throw e.get("weights").error("an experiment with requirements or an objective has no eq.-9 weights; give "
          + "one or the other");
    }
    if (goals && e.has("fluidVariants")) {
      throw e.get("fluidVariants").error("requirements are measured in the experiment's own fluid; an experiment "
          + "with requirements or an objective has no fluid variants");
    }
    ExperimentSpec.Weights w = goals ? NO_WEIGHTS
        : e.has("weights") ? weights(e.get("weights")) : ORIGINAL_WEIGHTS;
    List<ExperimentSpec.FluidVariant> variants = new ArrayList<>();
    if (e.has("fluidVariants")) {
      for (JsonNodes v : e.get("fluidVariants").elements()) {
        v.requireObject(FLUID_VARIANT);
        double density = v.has("density") ? v.positive("density") : 1;
        ExperimentSpec.Weights vw = v.has("weights") ? weights(v.get("weights")) : null;
        variants.add(new ExperimentSpec.FluidVariant(density, v.nonNegative("drag", 1), vw));
      }
    }
    if (!goals && e.has("search")) {
      throw e.get("search").error("the default search (BIPOP under a budget) is for an experiment of requirements; "
          + "an experiment of eq.-9 weights runs as the original did");
    }
    if (goals && e.has("stopCost")) {
      throw e.get("stopCost").error("an experiment of requirements ends when they hold and its objective settles, "
          + "or at its budget; it has no stop cost");
    }
    if (goals && e.has("iterations")) {
      throw e.get("iterations").error("an experiment of requirements runs restarts until they hold and its "
          + "objective settles, or until its budget (search.maxEvaluations); a generation cap would end each "
          + "restart early without a word: remove it (--iterations N caps restarts from the command line)");
    }
    long maxEvaluations = 0;
    Path start = null;
    if (e.has("search")) {
      JsonNodes search = e.get("search");
      search.requireObject(SEARCH);
      maxEvaluations = search.integer("maxEvaluations", 0, 1, ExperimentSpec.MAX_EVALUATIONS);
      start = search.has("start") ? start(search.get("start"), file) : null;
    }
    // An experiment of requirements starts at the slots' centres with sigma 0.3 and runs until its budget.
    int iterations = e.integer("iterations", goals ? ExperimentSpec.GOALS_ITERATIONS : 100, 1,
        ExperimentSpec.MAX_ITERATIONS);
    int population = e.integer("population", 0, 0, ExperimentSpec.MAX_POPULATION);
    if (population == 1) {
      throw e.get("population").error("must be 0 (default) or >= 2, was 1");
    }
    RandomPaths random = e.has("randomPaths") ? randomPaths(e.get("randomPaths")) : null;
    List<PathSpec> given = !course ? List.of() : e.has("path") ? List.of(path(e.get("path"), file))
        : random != null ? random.draw() : paths(e.get("paths"), file);
    CourseLimits limits = e.has("within") && e.get("within").node().isObject() ? limits(e.get("within")) : null;
    if (limits != null) {
      given = given.stream().map(limits::apply).toList();
    } else if (e.has("within") && !e.has("path")) {
      throw e.get("within").error("gives one time limit per waypoint of one path; for many paths give "
          + "{\"speed\": m/s, \"slack\": factor} (each limit the factor times the legs up to it at that speed)");
    }
    double seconds = e.has("seconds") ? e.positive("seconds") : course ? lastLimit(e, given, limits) : 5;
    List<PathSpec> paths = new ArrayList<>();
    for (PathSpec p : given) {
      paths.add(limited(e, p, seconds, limits != null));
    }
    Disturbance disturbance = e.has("disturbance") ? disturbance(e.get("disturbance"), seconds) : null;
    for (PathSpec p : paths) {
      // The root centre starts at (0, startDepth) of the path's frame: a first waypoint within its radius of it is
      // reached before the first stroke, and a course of it would score a perfect 0.
      Waypoint first = p.waypoints().get(0);
      double startDepth = e.nonNegative("startDepth", 0);
      if (Math.hypot(first.x(), first.depth() - startDepth) <= first.radius()) {
        throw e.get(courseKeys.get(0)).error((paths.size() > 1 ? p.name() + ": " : "") + "the first waypoint, ("
            + first.x() + ", " + first.depth() + ") within " + first.radius() + " m, holds the start (0, "
            + startDepth + "): it is reached before the first stroke; move it away from the start");
      }
    }
    if (e.has("settle") && e.nonNegative("settle", 0) >= seconds) {
      throw e.get("settle").error("must be shorter than the episode (" + seconds + " s), was "
          + e.nonNegative("settle", 0));
    }
    List<RequirementSpec> requirements = e.has("requirements") ? requirements(e.get("requirements"), seconds)
        : List.of();
    ObjectiveSpec objective = e.has("objective") ? objective(e.get("objective"))
        : course ? ObjectiveSpec.FINISH : goals ? ObjectiveSpec.DEFAULT : null;
    if (!course && objective != null && Measures.get(objective.quantity()).course()) {
      throw e.get("objective").error(objective.quantity() + " is measured along a course: the experiment needs a "
          + "\"path\"");
    }
    return new ExperimentSpec(e.text("name"), e.text("description", ""), seconds,
        e.number("goalSpeed", 0.2), e.number("goalDisplacement", 0), w,
        e.nonNegative("orientationThreshold", 0.1 * Math.PI), iterations, e.number("stopCost", 0),
        e.integer("printEvery", 10, 1, ExperimentSpec.MAX_ITERATIONS), population,
        e.has("sigma") ? e.positive("sigma") : goals ? ExperimentSpec.GOALS_SIGMA : 0.2,
        e.number("initialValue", goals ? 0 : 0.05), e.nonNegative("depthThreshold", 0), e.nonNegative("settle", 0),
        variants, requirements, objective, e.has("fluid") ? fluid(e.get("fluid")) : FluidSpec.NONE,
        e.has("setPoint") ? setPoint(e.get("setPoint")) : SetPoint.SURFACE, paths, maxEvaluations, start,
        e.nonNegative("startDepth", 0), e.has("world") ? world(e.get("world")) : WorldSpec.NONE, random, limits,
        null, disturbance);
  }

  /**
   * The experiment's own stepping: the keys it gives, checked as the command-line options are (a rate above 0, at
   * least one physics step per control step, the physics rate within {@link WorldSettings#MAX_PHYSICS_HZ}).
   */
  private static WorldSpec world(JsonNodes w) {
    w.requireObject(WORLD);
    double hz = Double.NaN;
    if (w.has("hz")) {
      hz = w.positive("hz");
      if (hz > WorldSettings.MAX_PHYSICS_HZ) {
        throw w.get("hz").error("must be in (0, " + (int) WorldSettings.MAX_PHYSICS_HZ + "], was " + hz);
      }
    }
    int substeps = 0;
    if (w.has("substeps")) {
      JsonNodes n = w.get("substeps");
      substeps = w.integer("substeps", 0, Integer.MIN_VALUE, Integer.MAX_VALUE); // bounded here, in its own words
      if (substeps < 1) {
        throw n.error("must be >= 1, was " + substeps);
      }
      if (substeps > WorldSettings.MAX_SUBSTEPS) {
        throw n.error("must be in [1, " + WorldSettings.MAX_SUBSTEPS + "] (physics steps per control step), was "
            + substeps);
      }
    }
    Integration integration = word(w, "integration", Integration::of, "\"explicit\" or \"implicit\"");
    DriveUpdate drive = word(w, "drive", DriveUpdate::of, "\"held\" or \"substep\"");
    WorldSpec spec = new WorldSpec(hz, substeps, w.integer("velocityIterations", 0, 1, MAX_SOLVER_ITERATIONS),
        w.integer("positionIterations", -1, 0, MAX_SOLVER_ITERATIONS), integration, drive);
    double control = Double.isNaN(hz) ? WorldSettings.defaults().hz() : hz;
    int n = substeps == 0 ? 1 : substeps;
    if (control * n > WorldSettings.MAX_PHYSICS_HZ) {
      throw w.error("gives a physics rate of " + control + " x " + n + " Hz, above "
          + (int) WorldSettings.MAX_PHYSICS_HZ + " Hz");
    }
    return spec;
  }

  /**
   * The parameter file {@code p} names, relative to {@code file}; read against the layout when a search starts
   * (it may be the result of another experiment of the same file, so it need not exist yet).
   */
  private static Path start(JsonNodes p, Path file) {
    if (!p.node().isTextual() || p.node().asText().isBlank()) {
      throw p.error("must be a parameter file's name relative to this file (\"../params/eel.csv\")");
    }
    return file.resolveSibling(p.node().asText()).normalize();
  }

  /** The experiment's own fluid: the keys it gives ({@link FluidSetting}'s rows), checked by their bounds. */
  private static FluidSpec fluid(JsonNodes f) {
    f.requireObject(FLUID);
    Map<FluidSetting, String> values = new LinkedHashMap<>();
    for (FluidSetting s : FluidSetting.options()) {
      if (!f.has(s.key())) {
        continue;
      }
      JsonNodes n = f.get(s.key());
      if (s.kind() == FluidSetting.Kind.WORD) {
        String word = f.text(s.key());
        try {
          values.put(s, FluidModel.parse(word).id());
        } catch (IllegalArgumentException e) {
          throw n.error("must be one of " + FluidModel.names() + ", was \"" + word + "\"");
        }
      } else {
        double v = n.asDouble();
        String problem = s.problem(v);
        if (problem != null) {
          throw n.error(problem + ", was " + v);
        }
        values.put(s, Double.toString(v));
      }
    }
    return new FluidSpec(values);
  }

  /** {@code {"pitch": theta_set, "depth": d}}: level and at the surface where absent. */
  private static SetPoint setPoint(JsonNodes s) {
    s.requireObject(SET_POINT);
    double pitch = s.number("pitch", 0);
    if (Math.abs(pitch) > Math.PI) {
      throw s.get("pitch").error("must be in [-pi, pi] (rad), was " + pitch);
    }
    double depth = s.number("depth", 0);
    if (depth < 0) {
      throw s.get("depth").error("must be >= 0 (m below the surface; 0 is the surface), was " + depth);
    }
    return new SetPoint(pitch, depth);
  }

  /**
   * {@code {"speed": w1, "displacement": w2, "energy": w3, "orientation": w4, "depth": w5}} (a key per weighted
   * cost term, {@link Terms}): each >= 0, 0 if absent.
   */
  private static ExperimentSpec.Weights weights(JsonNodes w) {
    w.requireObject(WEIGHTS);
    Map<String, Double> values = new LinkedHashMap<>();
    for (String term : Terms.weightNames()) {
      values.put(term, w.nonNegative(term, 0));
    }
    return ExperimentSpec.Weights.of(Terms.weightNames(), values);
  }

  /**
   * {@code w}'s word {@code key} as {@code of} reads it, or null when absent; a word {@code of} refuses is one line
   * naming the {@code choices}.
   */
  private static <T> T word(JsonNodes w, String key, java.util.function.Function<String, T> of, String choices) {
    if (!w.has(key)) {
      return null;
    }
    String text = w.text(key);
    try {
      return of.apply(text);
    } catch (IllegalArgumentException e) {
      throw w.get(key).error("must be " + choices + ", was " + Messages.value(text));
    }
  }
}
