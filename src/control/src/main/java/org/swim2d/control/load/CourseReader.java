package org.swim2d.control.load;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.swim2d.control.base.SetPoint;
import org.swim2d.control.spec.CourseLimits;
import org.swim2d.control.spec.Disturbance;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.ObjectiveSpec;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.control.spec.RandomPaths;
import org.swim2d.control.spec.RequirementSpec;
import org.swim2d.control.spec.SteeringGains;
import org.swim2d.control.spec.Waypoint;
import org.swim2d.control.spec.WorldSpec;

/**
 * Reads an experiment's course (docs/authoring.md, "Path files" and "Random courses"): its path, paths or courses
 * drawn at random, the waypoints' time limits ({@code within}), its disturbances; and makes the steering
 * experiment every steerable creature gets from its defaults (docs/steering.md).
 */
final class CourseReader {
  /** The keys that make an experiment a course: one of them. */
  static final List<String> COURSE = List.of("path", "paths", "randomPaths");
  private static final Set<String> RANDOM_PATHS = Set.of("seed", "count", "waypoints", "ahead", "depth", "slope",
      "back", "radius");
  private static final Set<String> LIMITS = Set.of("speed", "slack");
  private static final Set<String> DISTURBANCE = Set.of("push", "current");
  private static final Set<String> PUSH = Set.of("at", "impulse");

  private CourseReader() {}

  /** The name of the steering experiment every steerable creature gets from its defaults. */
  static final String STEER = "steer";
  /**
   * The gains of a steering experiment made from the defaults of a creature whose layout has no steering slots:
   * a lookahead of 1 m and a lead of 2 rad (the shipped course strokes optimized theirs to 0.96 to 1.68 m and
   * 2.07 to 2.72 rad; docs/steering.md).
   */
  static final SteeringGains STEER_GAINS = new SteeringGains(1, 2);
  /** Its time limits' speed when the default experiment asks none, m/s (the gallery's slowest straight goal). */
  static final double STEER_SPEED = 0.3;
  /** Its budget of evaluations: each is one episode per course. */
  static final long STEER_EVALUATIONS = 2000;
  /** Its courses, each an episode of every evaluation. */
  static final int STEER_COURSES = 4;
  /**
   * The default experiment's requirements a steering experiment keeps: its bounds on joint power per kg, so that
   * a course is not won by a sprint no muscle could drive (docs/authoring.md, "Plausible power").
   */
  static final Set<String> POWER = Set.of("power", "peakPower");

  /**
   * The steering experiment of a steerable creature that names none {@code steer} (docs/steering.md, "Every gait
   * creature steers"): every waypoint of {@link RandomPaths#defaults} (seed 1, 4 courses) by limits of 1.5 times
   * the legs at the speed the default experiment {@code d} asks ({@code speed}'s atLeast, else its goalSpeed when
   * it weighs speed, else 0.3 m/s), in {@code d}'s fluid and under its {@link #POWER} bounds, the earliest mean
   * finish winning; the steering gains the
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
    List<RequirementSpec> power = d.requirements().stream().filter(r -> POWER.contains(r.quantity())).toList();
    return new ExperimentSpec(STEER, "made from the defaults: every waypoint of " + random.count() + " courses "
        + "drawn at random (seed " + random.seed() + ") within 1.5 x the legs at " + speed + " m/s, in the "
        + "default experiment's fluid" + (power.isEmpty() ? "" : " and power bounds")
        + "; the earliest mean finish wins" + (start == null ? "" : "; from " + start.getFileName()), seconds,
        d.goalSpeed(), d.goalDisplacement(), ExperimentReader.NO_WEIGHTS, d.orientationThreshold(),
        ExperimentSpec.GOALS_ITERATIONS, 0, d.printEvery(), 0, ExperimentSpec.GOALS_SIGMA, 0, 0, 0, List.of(), power,
        ObjectiveSpec.FINISH,
        d.fluid(), SetPoint.SURFACE, paths, STEER_EVALUATIONS, start, 0, WorldSpec.NONE, random, limits, own ? null : STEER_GAINS,
        null);
  }

  /** {@code ["../paths/a.json", "../paths/b.json"]}: a course over these paths, each relative to {@code file}. */
  static List<PathSpec> paths(JsonNodes list, Path file) {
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
  static CourseLimits limits(JsonNodes w) {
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

  /** The path file {@code p} names, relative to {@code file}. */
  static PathSpec path(JsonNodes p, Path file) {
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
  static double lastLimit(JsonNodes e, List<PathSpec> paths, CourseLimits limits) {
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
  static PathSpec limited(JsonNodes e, PathSpec path, double seconds, boolean fromSpeed) {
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
}
