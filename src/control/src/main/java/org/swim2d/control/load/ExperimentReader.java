package org.swim2d.control.load;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.swim2d.control.base.SetPoint;
import org.swim2d.control.cost.Terms;
import org.swim2d.control.measure.Measures;
import org.swim2d.control.measure.Quantity;
import org.swim2d.control.measure.Side;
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
      "integration");
  /** The most constraint-solver iterations per physics step a file may ask for (JBox2D's defaults are 8 and 3). */
  static final int MAX_SOLVER_ITERATIONS = 1000;
  private static final Set<String> OBJECTIVE = Set.of("minimize", "maximize");
  private static final Set<String> RANDOM_PATHS = Set.of("seed", "count", "waypoints", "ahead", "depth", "slope",
      "back", "radius");
  private static final Set<String> LIMITS = Set.of("speed", "slack");
  private static final Set<String> DISTURBANCE = Set.of("push", "current");
  private static final Set<String> PUSH = Set.of("at", "impulse");
  /** The keys that make an experiment a course: one of them. */
  private static final List<String> COURSE = List.of("path", "paths", "randomPaths");
  private static final String WITHIN = "within";
  /** The original fitness function's weights (docs/original.md section 6), for an experiment that gives none. */
  private static final ExperimentSpec.Weights ORIGINAL_WEIGHTS =
      ExperimentSpec.Weights.of(Terms.weightNames(), Map.of("speed", 10.0, "energy", 1.0, "orientation", 1.0));
  /** No weight: what an experiment of requirements has. */
  private static final ExperimentSpec.Weights NO_WEIGHTS = ExperimentSpec.Weights.of(Terms.weightNames(), Map.of());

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
    Integration integration = null;
    if (w.has("integration")) {
      String key = w.text("integration");
      try {
        integration = Integration.of(key);
      } catch (IllegalArgumentException e) {
        throw w.get("integration").error("must be \"explicit\" or \"implicit\", was " + Messages.value(key));
      }
    }
    WorldSpec spec = new WorldSpec(hz, substeps, w.integer("velocityIterations", 0, 1, MAX_SOLVER_ITERATIONS),
        w.integer("positionIterations", -1, 0, MAX_SOLVER_ITERATIONS), integration);
    double control = Double.isNaN(hz) ? WorldSettings.defaults().hz() : hz;
    int n = substeps == 0 ? 1 : substeps;
    if (control * n > WorldSettings.MAX_PHYSICS_HZ) {
      throw w.error("gives a physics rate of " + control + " x " + n + " Hz, above "
          + (int) WorldSettings.MAX_PHYSICS_HZ + " Hz");
    }
    return spec;
  }

  /** The name of the steering experiment every steerable creature gets from its defaults. */
  static final String STEER = "steer";
  /**
   * The gains of a steering experiment made from the defaults of a creature whose layout has no steering slots:
   * a lookahead of 1 m and a lead of 2 rad (the shipped course strokes optimized theirs to 0.96 to 1.68 m and
   * 2.07 to 2.72 rad; docs/steering.md).
   */
  static final org.swim2d.control.spec.SteeringGains STEER_GAINS =
      new org.swim2d.control.spec.SteeringGains(1, 2);
  /** Its time limits' speed when the default experiment asks none, m/s (the gallery's slowest straight goal). */
  static final double STEER_SPEED = 0.3;
  /** Its budget of evaluations: each is one episode per course. */
  static final long STEER_EVALUATIONS = 2000;
  /** Its courses, each an episode of every evaluation. */
  static final int STEER_COURSES = 4;

  /**
   * The steering experiment of a steerable creature that names none {@code steer} (docs/steering.md, "Every gait
   * creature steers"): every waypoint of {@link RandomPaths#defaults} (seed 1, 4 courses) by limits of 1.5 times
   * the legs at the speed the default experiment {@code d} asks ({@code speed}'s atLeast, else its goalSpeed when
   * it weighs speed, else 0.3 m/s), in {@code d}'s fluid, the earliest mean finish winning; the steering gains the
   * character's steering section's (fixed or slots; {@code own} true), else fixed at {@link #STEER_GAINS}. The
   * search starts from {@code start} (the creature's curated stroke, {@code ../params/<id>.csv} beside its file,
   * when there is one: a straight stroke gets the search going where the default gait from x = 0 barely swims),
   * else from x = 0.
   */
  static ExperimentSpec steer(ExperimentSpec d, boolean own, Path start) {
    double speed = d.requirements().stream().filter(r -> r.quantity().equals("speed") && r.hasAtLeast())
        .mapToDouble(RequirementSpec::atLeast).filter(v -> v > 0).findFirst()
        .orElse(d.weight("speed") > 0 && d.goalSpeed() > 0 ? d.goalSpeed() : STEER_SPEED);
    RandomPaths random = RandomPaths.defaults(1, STEER_COURSES);
    CourseLimits limits = new CourseLimits(speed, CourseLimits.DEFAULT_SLACK);
    List<PathSpec> paths = random.draw().stream().map(limits::apply).toList();
    double seconds = paths.stream().mapToDouble(PathSpec::lastLimit).max().orElseThrow();
    return new ExperimentSpec(STEER, "made from the defaults: every waypoint of " + random.count() + " courses "
        + "drawn at random (seed " + random.seed() + ") within 1.5 x the legs at " + speed + " m/s, in the "
        + "default experiment's fluid; the earliest mean finish wins" + (start == null ? ""
        : "; from " + start.getFileName()), seconds, d.goalSpeed(),
        d.goalDisplacement(), NO_WEIGHTS, d.orientationThreshold(), ExperimentSpec.GOALS_ITERATIONS,
        0, d.printEvery(), 0, ExperimentSpec.GOALS_SIGMA, 0, 0, 0, List.of(), List.of(), ObjectiveSpec.FINISH,
        d.fluid(), SetPoint.SURFACE, paths, STEER_EVALUATIONS, start, 0, WorldSpec.NONE, random, limits, own ? null : STEER_GAINS,
        null);
  }

  /** {@code ["../paths/a.json", "../paths/b.json"]}: a course over these paths, each relative to {@code file}. */
  private static List<PathSpec> paths(JsonNodes list, Path file) {
    List<JsonNodes> items = list.elements();
    if (items.isEmpty()) {
      throw list.error("needs at least one path file");
    }
    List<PathSpec> out = new ArrayList<>();
    Set<String> names = new HashSet<>();
    for (JsonNodes item : items) {
      PathSpec p = path(item, file);
      if (!names.add(p.name())) {
        throw item.error("a second path named " + p.name() + " (each path's requirements are named after it)");
      }
      out.add(p);
    }
    return out;
  }

  /**
   * {@code {"seed": 7, "count": 6, "waypoints": [3, 4], "ahead": [2, 6], "depth": [0.5, 3.5], "slope": 1,
   * "back": 0.35, "radius": 0.5}}: courses drawn at random ({@link RandomPaths}; absent keys take
   * {@link RandomPaths#defaults}' values, the seed 1).
   */
  static RandomPaths randomPaths(JsonNodes r) {
    r.requireObject(RANDOM_PATHS);
    RandomPaths d = RandomPaths.defaults(1, 6);
    long seed = 1;
    if (r.has("seed")) {
      JsonNodes n = r.get("seed");
      if (!n.node().isIntegralNumber() || !n.node().canConvertToLong()) {
        throw n.error("must be a whole number, was " + n.node());
      }
      seed = n.node().longValue();
    }
    int count = r.integer("count", d.count(), 1, RandomPaths.MAX_COUNT);
    double[] waypoints = pair(r, "waypoints", d.minWaypoints(), d.maxWaypoints());
    for (int i = 0; i < 2; i++) {
      if (waypoints[i] != Math.rint(waypoints[i])) {
        throw r.get("waypoints").error("must be whole numbers [lo, hi], was " + r.get("waypoints").node());
      }
    }
    double[] ahead = pair(r, "ahead", d.minAhead(), d.maxAhead());
    double[] depth = pair(r, "depth", d.minDepth(), d.maxDepth());
    try {
      return new RandomPaths(seed, count, (int) waypoints[0], (int) waypoints[1], ahead[0], ahead[1], depth[0],
          depth[1], r.number("slope", d.slope()), r.number("back", d.back()), r.number("radius", d.radius()));
    } catch (IllegalArgumentException bad) {
      throw r.error(bad.getMessage());
    }
  }

  /** {@code key: [lo, hi]}, or the fallbacks. */
  private static double[] pair(JsonNodes r, String key, double lo, double hi) {
    if (!r.has(key)) {
      return new double[] {lo, hi};
    }
    List<JsonNodes> ends = r.get(key).elements();
    if (ends.size() != 2) {
      throw r.get(key).error("must be [lo, hi], was " + r.get(key).node());
    }
    return new double[] {ends.get(0).asDouble(), ends.get(1).asDouble()};
  }

  /** {@code "within": {"speed": 0.4, "slack": 1.5}}: time limits from a speed ({@link CourseLimits}). */
  private static CourseLimits limits(JsonNodes w) {
    w.requireObject(LIMITS);
    try {
      return new CourseLimits(w.positive("speed"), w.number("slack", CourseLimits.DEFAULT_SLACK));
    } catch (IllegalArgumentException bad) {
      throw w.error(bad.getMessage());
    }
  }

  /**
   * {@code {"push": {"at": 5, "impulse": [0, 20]}, "current": [0.2, -0.1]}}: a push on the root (N s, x ahead and
   * up) at a time within the episode and a current (m/s, x ahead and up) over the whole episode.
   */
  static Disturbance disturbance(JsonNodes d, double seconds) {
    d.requireObject(DISTURBANCE);
    Disturbance out = Disturbance.NONE;
    if (d.has("push")) {
      JsonNodes p = d.get("push");
      p.requireObject(PUSH);
      double at = p.nonNegative("at", 0);
      if (!p.has("at")) {
        throw p.error("needs \"at\": when the push acts, s");
      }
      if (at >= seconds) {
        throw p.get("at").error("must be within the episode's " + seconds + " s, was " + at);
      }
      double[] j = pair(p, "impulse", Double.NaN, Double.NaN);
      if (Double.isNaN(j[0])) {
        throw p.error("needs \"impulse\": [x, y], N s");
      }
      out = out.and(Disturbance.push(at, j[0], j[1]));
    }
    if (d.has("current")) {
      double[] c = pair(d, "current", 0, 0);
      out = out.and(Disturbance.current(c[0], c[1]));
    }
    return out;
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

  /** The path file {@code p} names, relative to {@code file}. */
  private static PathSpec path(JsonNodes p, Path file) {
    if (!p.node().isTextual()) {
      throw p.error("must be a path file's name relative to this file (\"../paths/course.json\")");
    }
    Path f = file.resolveSibling(p.node().asText());
    if (!Files.exists(f)) {
      throw p.error("path file " + f + " does not exist");
    }
    return PathReader.read(f); // its own faults name it; a folder or a device is refused as what it is
  }

  /**
   * A course's default episode length: its last time limit (the experiment's {@code within} or the paths'; over
   * many paths the latest).
   */
  private static double lastLimit(JsonNodes e, List<PathSpec> paths, CourseLimits limits) {
    if (e.has("within") && limits == null) {
      List<JsonNodes> w = e.get("within").elements();
      if (!w.isEmpty()) {
        return w.get(w.size() - 1).asDouble();
      }
    }
    double last = 0;
    for (PathSpec p : paths) {
      if (p.lastLimit() == Double.POSITIVE_INFINITY) {
        throw e.error("a course needs \"seconds\" or a time limit for its last waypoint (\"within\")");
      }
      last = Math.max(last, p.lastLimit());
    }
    return last;
  }

  /**
   * The path with every waypoint's time limit: the experiment's {@code within} (one per waypoint, s, increasing),
   * else the path file's, else the episode's end.
   */
  private static PathSpec limited(JsonNodes e, PathSpec path, double seconds, boolean fromSpeed) {
    double[] limits = new double[path.size()];
    if (e.has("within") && !fromSpeed) {
      JsonNodes wn = e.get("within");
      List<JsonNodes> w = wn.elements();
      if (w.size() != path.size()) {
        throw wn.error("must give one time limit per waypoint (" + path.size() + "), gave " + w.size());
      }
      for (int k = 0; k < limits.length; k++) {
        double t = w.get(k).asDouble();
        if (!(t > 0)) {
          throw w.get(k).error("must be > 0 (s), was " + t);
        }
        if (k > 0 && t < limits[k - 1]) {
          throw w.get(k).error("must not be earlier than the waypoint before's " + limits[k - 1] + " s, was " + t);
        }
        limits[k] = t;
      }
    } else {
      for (int k = 0; k < limits.length; k++) {
        limits[k] = path.get(k).hasLimit() ? path.get(k).within() : seconds;
      }
    }
    List<Waypoint> out = new ArrayList<>();
    for (int k = 0; k < limits.length; k++) {
      if (limits[k] > seconds) {
        JsonNodes at = e.has("within") && !fromSpeed ? e.get("within").elements().get(k)
            : e.get(COURSE.stream().filter(e::has).findFirst().orElseThrow());
        throw at.error((path.name().startsWith("random") || e.has("paths") ? path.name() + ": " : "") + "waypoint "
            + (k + 1) + "'s time limit " + limits[k] + " s is after the episode's end (seconds " + seconds + ")");
      }
      Waypoint w = path.get(k);
      out.add(new Waypoint(w.x(), w.depth(), w.speed(), w.radius(), limits[k]));
    }
    return path.withWaypoints(out);
  }

  /**
   * {@code {"speed": {"atLeast": 0.4}, "pitch": {"atMost": 0.35}, "depth": {"within": [0.1, 1]},
   * "reach": {"x": 5, "by": 10}}}: quantity -> its bounds (and parameters), in the file's order.
   */
  private static List<RequirementSpec> requirements(JsonNodes r, double seconds) {
    if (!r.node().isObject()) {
      throw r.error("must be an object of quantity -> bounds, e.g. {\"speed\": {\"atLeast\": 0.4}}");
    }
    if (r.node().isEmpty()) { // "0 of 0 hold" would be a success that says nothing
      throw r.error("is empty: give at least one requirement (e.g. {\"speed\": {\"atLeast\": 0.4}}), or leave "
          + "\"requirements\" out for an objective alone");
    }
    List<RequirementSpec> out = new ArrayList<>();
    for (Iterator<String> it = r.node().fieldNames(); it.hasNext(); ) {
      String name = it.next();
      JsonNodes n = r.get(name);
      Quantity q = Measures.find(name).orElseThrow(() -> n.error("unknown quantity (known: "
          + String.join(", ", Measures.requirementNames()) + ")"));
      if (q.course()) {
        throw n.error(name + " is not a requirement to write: a course's waypoints are its requirements (give "
            + "\"path\" and, for the time limits, \"within\")");
      }
      out.add(requirement(n, q, seconds));
    }
    return out;
  }

  private static RequirementSpec requirement(JsonNodes n, Quantity q, double seconds) {
    Set<String> bounds = new LinkedHashSet<>();
    if (q.sides().contains(Side.AT_LEAST)) {
      bounds.add(Side.AT_LEAST.key());
      if (q.atLeastKey() != null) {
        bounds.add(q.atLeastKey());
      }
    }
    if (q.sides().contains(Side.AT_MOST)) {
      bounds.add(Side.AT_MOST.key());
    }
    if (q.banded()) {
      bounds.add(WITHIN);
    }
    if (!n.node().isObject()) {
      throw n.error("must be an object of bounds (" + String.join(", ", bounds) + ")");
    }
    for (String any : List.of(Side.AT_LEAST.key(), Side.AT_MOST.key(), WITHIN)) {
      if (n.has(any) && !bounds.contains(any)) {
        throw n.get(any).error(q.name() + " takes " + String.join(" or ", bounds) + " only");
      }
    }
    Set<String> allowed = new HashSet<>(bounds);
    allowed.addAll(q.parameters());
    n.requireObject(allowed);
    double lo = Double.NaN;
    double hi = Double.NaN;
    String loKey = null;
    for (String key : new String[] {Side.AT_LEAST.key(), q.atLeastKey()}) {
      if (key != null && n.has(key)) {
        if (loKey != null) {
          throw n.error(loKey + " and " + key + " are the same bound; give one");
        }
        loKey = key;
        lo = bound(n.get(key), q);
      }
    }
    if (n.has(Side.AT_MOST.key())) {
      hi = bound(n.get(Side.AT_MOST.key()), q);
    }
    if (n.has(WITHIN)) {
      if (loKey != null || n.has(Side.AT_MOST.key())) {
        throw n.error("within is atLeast and atMost together; give one or the other");
      }
      JsonNodes w = n.get(WITHIN);
      List<JsonNodes> ends = w.elements();
      if (ends.size() != 2) {
        throw w.error("must be [lo, hi], was " + w.node());
      }
      lo = bound(ends.get(0), q);
      hi = bound(ends.get(1), q);
      if (lo > hi) {
        throw w.error("must be [lo, hi] with lo <= hi, was [" + lo + ", " + hi + "]");
      }
    } else if (lo > hi) {
      throw n.error("atLeast " + lo + " is above atMost " + hi);
    }
    if (Double.isNaN(lo) && Double.isNaN(hi)) {
      throw n.error("needs a bound: " + String.join(", ", bounds));
    }
    Map<String, Double> parameters = new LinkedHashMap<>();
    for (String p : q.parameters()) {
      if (n.has(p)) {
        double v = n.positive(p);
        if (v > seconds) {
          throw n.get(p).error("must be at most the episode's " + seconds + " s, was " + v);
        }
        parameters.put(p, v);
      }
    }
    return new RequirementSpec(q.name(), lo, hi, parameters);
  }

  /** A finite bound, >= 0 for a quantity that is never negative (a budget). */
  private static double bound(JsonNodes b, Quantity q) {
    double v = b.asDouble();
    if (q.nonNegative() && v < 0) {
      throw b.error("must be >= 0 (" + q.name() + " is never negative), was " + v);
    }
    return v;
  }

  /** {@code {"minimize": "work"}} or {@code {"maximize": "speed"}}. */
  private static ObjectiveSpec objective(JsonNodes o) {
    o.requireObject(OBJECTIVE);
    if (o.node().size() != 1) {
      throw o.error("must be {\"minimize\": \"<quantity>\"} or {\"maximize\": \"<quantity>\"}");
    }
    boolean maximize = o.has("maximize");
    String key = maximize ? "maximize" : "minimize";
    String name = o.text(key);
    if (!Measures.objectiveNames().contains(name)) {
      throw o.get(key).error("unknown quantity '" + name + "' (known: "
          + String.join(", ", Measures.objectiveNames()) + ")");
    }
    return new ObjectiveSpec(name, maximize);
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
}
