package org.swim2d.optimize.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.swim2d.control.base.InputException;
import org.swim2d.control.spec.CourseLimits;
import org.swim2d.control.spec.Disturbance;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.control.spec.RandomPaths;
import org.swim2d.control.spec.RequirementSpec;
import org.swim2d.control.spec.SteeringGains;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.course.CourseResult;
import org.swim2d.optimize.course.CourseRun;
import org.swim2d.optimize.course.RecordedGains;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.replay.Replay;
import org.swim2d.optimize.run.FluidLine;
import org.swim2d.optimize.run.RunOptions;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code courses <character> [<experiment>] <params.csv> --seed S --count N}: replays a stroke with the path
 * follower along N courses drawn at random from seed S and prints one row per course and the totals
 * (docs/steering.md, "Measured on courses never optimized on").
 */
@Command(
    name = "courses",
    mixinStandardHelpOptions = true,
    versionProvider = VersionInfo.class,
    sortOptions = false,
    usageHelpAutoWidth = true,
    description = {
      "Replay a stroke along courses drawn at random from a seed.",
      "",
      "Replays a parameter file with the path follower along courses drawn at random from a seed (the "
          + "experiment's random bounds, else the defaults: docs/authoring.md, \"Random courses\") and prints per "
          + "course the waypoints reached, the finish against the last time limit, the work and the mean joint "
          + "power per kg, then how many courses were swum with every waypoint in time (and how many of them "
          + "within the experiment's power bounds, when it has some).",
      "",
      "Each course ends at its last waypoint or its last time limit; the gains are follow's (the parameter "
          + "file's, the experiment's, the character's)."
    },
    footer = {"", "Examples:",
      "  swim-optimize courses eelCourse random params/eelCourse_random.csv --seed 1000 --count 20",
      "  swim-optimize courses manta steer params/manta_steer.csv --seed 1000 --markdown"})
final class CoursesCommand implements Callable<Integer> {
  /** The most courses one call draws. */
  static final int MAX_COUNT = RandomPaths.MAX_COUNT;

  @Spec CommandSpec spec;

  @Mixin ReplayOptions what;

  @Option(names = "--seed", paramLabel = "S", required = true,
      description = "The seed the courses are drawn from (another than the one a stroke was optimized on, to "
          + "measure it on courses it never saw).")
  long seed;

  @Option(names = "--count", paramLabel = "N", defaultValue = "20",
      description = "How many courses, 1 to 1000 (default: 20).")
  int count;

  @Option(names = "--speed", paramLabel = "V",
      description = "Time limits of SLACK x the legs at V m/s (default: the experiment's \"within\" speed).")
  Double speed;

  @Option(names = "--slack", paramLabel = "F",
      description = "The factor of the time limits, >= 1 (default: the experiment's, else 1.5).")
  Double slack;

  @Option(names = "--lookahead", paramLabel = "M",
      description = "Lookahead distance Delta of the line-of-sight law, m, > 0 (default: follow's: the parameter "
          + "file's '# lookahead:' line, else the character's steering section, else 1).")
  Double lookahead;

  @Option(names = "--lead", paramLabel = "RAD",
      description = "Largest pitch error the follower asks of the balance layer, rad, in (0, pi] (default: "
          + "follow's).")
  Double lead;

  @Option(names = "--push", paramLabel = "T,JX,JY",
      description = "Push the swimmer on every course: (JX, JY) N s on its root at T s (before every course's "
          + "last limit).")
  String push;

  @Option(names = "--current", paramLabel = "VX,VY", description = "A current of (VX, VY) m/s on every course.")
  String current;

  @Option(names = "--markdown", description = "Print the totals as one row of docs/steering.md's table.")
  boolean markdown;

  @Option(names = "--json", description = "Print one JSON object instead of the table.")
  boolean json;

  @Mixin FluidOptions fluid;

  @Mixin DebugOption debug;

  /** One course as swum. */
  record Row(PathSpec path, CourseResult result) {
    boolean allInTime() {
      return result.allInTime();
    }

    /** Mean positive joint power per kg over the course, W/kg. */
    double power() {
      return result.episode().stroke().meanPower();
    }

    /** Largest positive joint power per kg over 0.5 s, W/kg. */
    double peakPower() {
      return result.episode().stroke().peakPower();
    }

    double lastLimit() {
      return path.lastLimit();
    }
  }

  @Override
  public Integer call() {
    if (count < 1 || count > MAX_COUNT) {
      throw new InputException("--count must be in [1, " + MAX_COUNT + "], was " + count);
    }
    if (markdown && json) {
      throw new InputException("--markdown and --json: give one");
    }
    if (what.seconds() != null) {
      throw new InputException("--seconds: each course ends at its last waypoint or its last time limit");
    }
    Replay replay = what.replay(spec, fluid);
    ExperimentSpec experiment = replay.experiment();
    RandomPaths bounds = experiment.randomPaths() == null ? RandomPaths.defaults(seed, count)
        : experiment.randomPaths();
    RandomPaths draw = new RandomPaths(seed, count, bounds.minWaypoints(), bounds.maxWaypoints(),
        bounds.minAhead(), bounds.maxAhead(), bounds.minDepth(), bounds.maxDepth(), bounds.slope(), bounds.back(),
        bounds.radius());
    CourseLimits limits = limits(experiment);
    Disturbance d = disturbance();
    List<PathSpec> paths = draw.draw().stream().map(limits::apply).toList();
    for (PathSpec p : paths) {
      if (d.hasPush() && d.pushAt() >= p.lastLimit()) {
        throw new InputException("--push: at " + Numbers.format(d.pushAt()) + " s is not within course "
            + p.name() + "'s " + Numbers.format(p.lastLimit()) + " s");
      }
    }
    ExperimentSpec disturbed = d.isNone() ? experiment : experiment.withDisturbance(d);
    Evaluator evaluator = new Evaluator(replay.character(), disturbed, replay.settings());
    double[] x = replay.params().toArray();
    EvaluateCommand.bodyPlan(replay.character(), replay.params(), replay.file());
    if (lookahead == null && lead == null) {
      FollowCommand.requireGains(replay.character(), replay.params(), replay.file());
    }
    SteeringGains gains = FollowCommand.gains(RecordedGains.of(replay.params(), replay.file(), evaluator.gains(x)),
        lookahead, lead);
    List<Row> rows = new ArrayList<>();
    for (PathSpec p : paths) {
      rows.add(new Row(p, CourseRun.run(evaluator, x, p, gains, p.lastLimit())));
    }
    double mass = mass(evaluator, x);
    PrintWriter out = spec.commandLine().getOut();
    if (json) {
      out.println(json(replay, draw, limits, gains, d, rows, mass));
    } else if (markdown) {
      out.println(markdownRow(replay.character().id(), replay.file().getFileName().toString(), limits, rows));
    } else {
      table(out, replay, draw, limits, gains, rows, mass);
    }
    out.flush();
    return 0;
  }

  /** --speed and --slack over the experiment's limits; one of them gives a speed. */
  private CourseLimits limits(ExperimentSpec experiment) {
    CourseLimits own = experiment.limits();
    double v = speed != null ? FluidOptions.finite("--speed", speed) : own != null ? own.speed() : Double.NaN;
    if (Double.isNaN(v)) {
      throw new InputException("--speed: needed: experiment " + experiment.name() + " gives no speed for the time "
          + "limits (\"within\": {\"speed\": ..})");
    }
    double f = slack != null ? FluidOptions.finite("--slack", slack) : own != null ? own.slack()
        : CourseLimits.DEFAULT_SLACK;
    if (!(v > 0)) {
      throw new InputException("--speed must be > 0, was " + Numbers.format(v));
    }
    if (!(f >= 1)) {
      throw new InputException("--slack must be >= 1, was " + Numbers.format(f));
    }
    return new CourseLimits(v, f);
  }

  private Disturbance disturbance() {
    return DisturbanceWords.of(push, current, at -> {
      if (at < 0) {
        throw new InputException("--push: at must be >= 0 s, was " + Numbers.format(at));
      }
    });
  }

  /** The swimmer's mass, kg (per m of the 2-D world's depth): what a push's impulse is measured against. */
  private static double mass(Evaluator evaluator, double[] x) {
    org.swim2d.control.Episode e = evaluator.newEpisode(x);
    try {
      double m = 0;
      for (int i = 0; i < e.swimmer().bodyCount(); i++) {
        m += e.swimmer().body(i).getMass();
      }
      return m;
    } finally {
      e.release();
    }
  }

  /** Courses with every waypoint in time. */
  static long done(List<Row> rows) {
    return rows.stream().filter(Row::allInTime).count();
  }

  /**
   * The experiment's bounds on joint power per kg ({@code power} and {@code peakPower} at most), W/kg; infinite
   * where it states none. A course swum above them is swum by a sprint no muscle could drive (docs/authoring.md,
   * "Plausible power").
   */
  record PowerBounds(double mean, double peak) {
    static PowerBounds of(ExperimentSpec experiment) {
      double mean = Double.POSITIVE_INFINITY;
      double peak = Double.POSITIVE_INFINITY;
      for (RequirementSpec r : experiment.requirements()) {
        if (r.hasAtMost() && r.quantity().equals("power")) {
          mean = Math.min(mean, r.atMost());
        } else if (r.hasAtMost() && r.quantity().equals("peakPower")) {
          peak = Math.min(peak, r.atMost());
        }
      }
      return new PowerBounds(mean, peak);
    }

    boolean any() {
      return mean < Double.POSITIVE_INFINITY || peak < Double.POSITIVE_INFINITY;
    }

    boolean hold(Row r) {
      return r.power() <= mean && r.peakPower() <= peak;
    }

    String describe() {
      return (mean < Double.POSITIVE_INFINITY ? "power <= " + Numbers.brief(mean) : "")
          + (mean < Double.POSITIVE_INFINITY && peak < Double.POSITIVE_INFINITY ? ", " : "")
          + (peak < Double.POSITIVE_INFINITY ? "peakPower <= " + Numbers.brief(peak) : "") + " W/kg";
    }
  }

  /** The totals as docs/steering.md's row: creature, courses done, waypoints, finish / limit, work. */
  static String markdownRow(String id, String file, CourseLimits limits, List<Row> rows) {
    int waypoints = rows.stream().mapToInt(r -> r.path().size()).sum();
    long inTime = rows.stream().flatMap(r -> r.result().waypoints().stream()).filter(w -> w.inTime()).count();
    long reached = rows.stream().mapToLong(r -> r.result().reached()).sum();
    List<Double> ratios = rows.stream().filter(Row::allInTime)
        .map(r -> r.result().finishedAt() / r.lastLimit()).sorted().toList();
    double work = rows.stream().mapToDouble(r -> r.result().work()).average().orElse(Double.NaN);
    List<Double> power = rows.stream().map(Row::power).sorted().toList();
    return "| " + id + " | " + file + " | " + Numbers.brief(limits.slack()) + " x at " + Numbers.brief(limits.speed())
        + " m/s | " + done(rows) + " of " + rows.size() + " | " + inTime + " of " + waypoints
        + " (" + reached + " at all) | " + (ratios.isEmpty() ? "-" : Numbers.brief(median(ratios)) + " ("
        + Numbers.brief(ratios.get(ratios.size() - 1)) + ")") + " | " + Numbers.brief(work) + " | "
        + Numbers.brief(median(power)) + " (" + Numbers.brief(power.get(power.size() - 1)) + ") |";
  }

  private static double median(List<Double> sorted) {
    int n = sorted.size();
    return n % 2 == 1 ? sorted.get(n / 2) : (sorted.get(n / 2 - 1) + sorted.get(n / 2)) / 2;
  }

  private void table(PrintWriter out, Replay replay, RandomPaths draw, CourseLimits limits, SteeringGains gains,
      List<Row> rows, double mass) {
    out.printf("%s %s: %s along %d courses drawn from seed %d (%s; within %s x the legs at %s m/s; lookahead %s m, "
        + "lead %s rad; mass %s kg)%n", replay.character().id(), replay.experiment().name(), replay.file(),
        rows.size(), draw.seed(), bounds(draw), Numbers.brief(limits.slack()), Numbers.brief(limits.speed()),
        Numbers.brief(gains.lookahead()), Numbers.brief(gains.lead()), Numbers.brief(mass));
    out.printf("  legacy %s, %s%n", org.swim2d.control.base.Legacy.format(replay.settings().legacy()),
        FluidLine.describe(replay.settings()));
    out.printf("  %-14s %9s %10s %8s %8s %11s  %s%n", "course", "reached", "finish", "limit", "work", "power W/kg",
        "waypoints (x, depth)");
    for (Row r : rows) {
      CourseResult c = r.result();
      StringBuilder ws = new StringBuilder();
      for (int k = 0; k < r.path().size(); k++) {
        ws.append(k == 0 ? "" : " ").append('(').append(Numbers.brief(r.path().get(k).x())).append(", ")
            .append(Numbers.brief(r.path().get(k).depth())).append(')');
      }
      long inTime = c.waypoints().stream().filter(w -> w.inTime()).count();
      out.printf("  %-14s %9s %10s %8s %8s %11s  %s%n", r.path().name(), inTime + " of " + r.path().size(),
          r.allInTime() ? Numbers.brief(c.finishedAt()) + " s" : "-", Numbers.brief(r.lastLimit()) + " s",
          Numbers.brief(c.work()) + " J", Numbers.brief(r.power()), ws);
    }
    PowerBounds bounds = PowerBounds.of(replay.experiment());
    out.printf("  %d of %d courses with every waypoint in time%s%n", done(rows), rows.size(), !bounds.any() ? ""
        : ", " + rows.stream().filter(r -> r.allInTime() && bounds.hold(r)).count() + " of them within the "
            + "experiment's power bounds (" + bounds.describe() + "; mean and 0.5-s peak per kg)");
  }

  private static String bounds(RandomPaths r) {
    return r.minWaypoints() + "-" + r.maxWaypoints() + " waypoints, legs " + Numbers.brief(r.minAhead()) + "-"
        + Numbers.brief(r.maxAhead()) + " m ahead, " + Numbers.brief(r.minDepth()) + "-" + Numbers.brief(r.maxDepth())
        + " m deep, slope <= " + Numbers.brief(r.slope()) + ", turning back " + Numbers.brief(r.back());
  }

  private static String json(Replay replay, RandomPaths draw, CourseLimits limits, SteeringGains gains,
      Disturbance d, List<Row> rows, double mass) {
    Map<String, Object> m = new LinkedHashMap<>();
    m.put("character", replay.character().id());
    m.put("mass", mass);
    m.put("experiment", replay.experiment().name());
    m.put("params", replay.file().toString());
    m.put("seed", draw.seed());
    m.put("count", rows.size());
    m.put("speed", limits.speed());
    m.put("slack", limits.slack());
    m.put("lookahead", gains.lookahead());
    m.put("lead", gains.lead());
    m.put("disturbance", d.isNone() ? null : RunOptions.disturbanceMap(d));
    m.put("done", done(rows));
    PowerBounds bounds = PowerBounds.of(replay.experiment());
    Map<String, Object> b = new LinkedHashMap<>();
    b.put("power", bounds.mean() < Double.POSITIVE_INFINITY ? bounds.mean() : null);
    b.put("peakPower", bounds.peak() < Double.POSITIVE_INFINITY ? bounds.peak() : null);
    m.put("power_bounds", bounds.any() ? b : null);
    m.put("done_within_power_bounds", !bounds.any() ? null
        : rows.stream().filter(r -> r.allInTime() && bounds.hold(r)).count());
    List<Map<String, Object>> cs = new ArrayList<>();
    for (Row r : rows) {
      Map<String, Object> c = new LinkedHashMap<>();
      c.put("name", r.path().name());
      c.put("waypoints", r.path().waypoints().stream().map(w -> List.of(w.x(), w.depth(), w.within())).toList());
      c.put("reached", r.result().reached());
      c.put("in_time", r.result().waypoints().stream().filter(w -> w.inTime()).count());
      c.put("all_in_time", r.allInTime());
      c.put("finished_at", Double.isNaN(r.result().finishedAt()) ? null : r.result().finishedAt());
      c.put("limit", r.lastLimit());
      c.put("work", r.result().work());
      c.put("power", r.power());
      c.put("peak_power", r.peakPower());
      c.put("within_power_bounds", bounds.any() ? bounds.hold(r) : null);
      c.put("blown_up", r.result().episode().blownUp());
      cs.add(c);
    }
    m.put("courses", cs);
    try {
      return new ObjectMapper().writeValueAsString(m);
    } catch (JsonProcessingException e) {
      throw new IllegalStateException(e);
    }
  }
}
