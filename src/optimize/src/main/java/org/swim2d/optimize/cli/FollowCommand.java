package org.swim2d.optimize.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.load.PathReader;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.Disturbance;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.control.spec.SteeringGains;
import org.swim2d.control.spec.Waypoint;
import org.swim2d.control.steer.ManoeuvreFollower;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.course.CourseResult;
import org.swim2d.optimize.course.CourseRun;
import org.swim2d.optimize.course.RecordedGains;
import org.swim2d.optimize.course.WaypointResult;
import org.swim2d.optimize.io.InputPaths;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.io.ParameterSet;
import org.swim2d.optimize.replay.Replay;
import org.swim2d.optimize.replay.Statistics;
import org.swim2d.optimize.run.FluidLine;
import org.swim2d.optimize.run.RunOptions;
import org.swim2d.optimize.run.StartChecks;
import org.swim2d.optimize.run.StrokeJson;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code follow <character> [<experiment>] <params.csv> --path FILE}: replays a stroke with the path follower
 * steering it and prints, per waypoint, when it was reached and the cross-track error on the way
 * (docs/steering.md; docs/formats.md, "follow --json").
 */
@Command(
    name = "follow",
    mixinStandardHelpOptions = true,
    versionProvider = VersionInfo.class,
    sortOptions = false,
    usageHelpAutoWidth = true,
    description = {
      "Steer a swimmer along a path; print the waypoints it reached.",
      "",
      "Replays a parameter file with the path follower steering the swimmer's balance set-point along a path "
          + "file (line-of-sight guidance, docs/steering.md), and prints per waypoint the time it was reached "
          + "(within its radius), the closest approach and the cross-track error on the leg to it (max and RMS), "
          + "then the energy and work.",
      "",
      "The episode ends when the last waypoint is reached or after --seconds. The character needs a balance "
          + "layer (a gait); the experiment (the named one, the file's, or the default) gives the cost's "
          + "weights reported alongside."
    },
    footer = {"", "Examples:",
      "  swim-optimize follow eel params/eel.csv --path paths/course.json",
      "  swim-optimize follow eel params/eel.csv --path paths/course.json --lookahead 1.5 --json",
      "  swim-optimize follow eelManoeuvres --path paths/zig.json \\",
      "      --strokes cruise=params/eelManoeuvres_cruise.csv,climb=params/eelManoeuvres_climb.csv \\",
      "      --strokes dive=params/eelManoeuvres_dive.csv,turn=params/eelManoeuvres_turn.csv"})
final class FollowCommand implements Callable<Integer> {
  /** Episode length when neither --seconds nor the path's last time limit gives one, s. */
  static final double DEFAULT_SECONDS = 120;

  @Spec CommandSpec spec;

  @Mixin ReplayOptions what;

  @Option(names = "--path", paramLabel = "FILE",
      description = "The path file to follow (docs/authoring.md, \"Path files\"; default: a course experiment's "
          + "own path, with its time limits).")
  Path pathFile;

  @Option(names = "--lookahead", paramLabel = "M",
      description = "Lookahead distance Delta of the line-of-sight law, m, > 0 (default: the parameter file's "
          + "'# lookahead:' line, else the character's steering section, else 1).")
  Double lookahead;

  @Option(names = "--lead", paramLabel = "RAD",
      description = "Largest pitch error the follower asks of the balance layer, rad, in (0, pi] (default: the "
          + "parameter file's '# lead:' line, else the character's steering section, else 0.5).")
  Double lead;

  @Option(names = "--strokes", split = ",", paramLabel = "NAME=FILE",
      description = "Switch named strokes instead of steering one stroke's set-point: cruise=FILE,climb=FILE,"
          + "dive=FILE,turn=FILE, one parameter file of the character each (docs/steering.md, \"Manoeuvre "
          + "strokes\"); the words are then <character> [<experiment>]. The lookahead comes from the cruise "
          + "file's '# lookahead:' line, else the character's, else 1; --lookahead overrides it.")
  List<String> strokes;

  @Option(names = "--thresholds", split = ",", paramLabel = "E",
      description = "With --strokes: the selector's heading errors, rad, 0 <= E1 < E2 <= pi: up to E1 cruise, "
          + "up to E2 climb or dive, beyond it turn (default: 0.2,1.2).")
  List<String> thresholds;

  @Option(names = "--steer-cruise",
      description = "With --strokes: steer the cruise stroke by set-points every step, as the set-point "
          + "follower does (with --lead, else the cruise file's '# lead:', else 0.5), instead of holding the "
          + "set-point it was selected with.")
  boolean steerCruise;

  @Option(names = "--push", paramLabel = "T,JX,JY",
      description = "Push the swimmer: an impulse of (JX, JY) N s (x ahead, y up) on its root at T s, within the "
          + "episode (docs/steering.md, \"Disturbances\"); over the experiment's own push.")
  String push;

  @Option(names = "--current", paramLabel = "VX,VY",
      description = "A current: the fluid flows at (VX, VY) m/s (x ahead, y up) all episode; over --flow and the "
          + "experiment's own current.")
  String current;

  @Option(names = "--json", description = "Print one JSON object instead of the table.")
  boolean json;

  @Mixin FluidOptions fluid;

  @Mixin DebugOption debug;

  @Override
  public Integer call() {
    if (strokes != null) {
      return switched();
    }
    if (thresholds != null || steerCruise) {
      throw new InputException((steerCruise ? "--steer-cruise" : "--thresholds") + ": only with --strokes");
    }
    Replay replay = what.replay(spec, fluid);
    EpisodeSettings settings = replay.settings();
    CharacterSpec character = replay.character();
    ExperimentSpec experiment = replay.experiment();
    Path file = replay.file();
    ParameterSet params = replay.params();
    if (lookahead == null && lead == null) {
      requireGains(character, params, file);
    }
    SteeringGains gains = gains(RecordedGains.of(params, file, new Evaluator(character, experiment, settings)
        .gains(params.toArray())));
    PathSpec path = path(character, experiment);
    double length = length(path, settings, character, experiment);
    experiment = disturbed(experiment, length);
    EvaluateCommand.bodyPlan(character, params, file);
    CourseResult r = CourseRun.run(new Evaluator(character, experiment, settings), params.toArray(), path, gains,
        length);
    PrintWriter out = spec.commandLine().getOut();
    if (json) {
      out.println(toJson(jsonMap(character, experiment, file, path, settings, r)));
    } else {
      print(out, character, experiment, file, path, settings, r);
    }
    out.flush();
    return 0;
  }

  /**
   * Refuses a stroke that records no steering gains (no {@code # lookahead:} / {@code # lead:} lines) of a
   * steerable character without a steering section: a stroke optimized to swim straight, which would swim off
   * without a word.
   */
  static void requireGains(CharacterSpec character, ParameterSet params, Path file) {
    if (character.steering() == null && params.get(RecordedGains.LOOKAHEAD).isEmpty()
        && params.get(RecordedGains.LEAD).isEmpty() && CourseRun.steerable(character)) {
      throw new InputException(file + ": records no steering gains (no '# lookahead:' / '# lead:' lines, no "
          + "steering section in " + character.id() + "): a stroke optimized to swim straight does not steer; "
          + "optimize one that does (swim-optimize " + character.id() + " steer) or give --lookahead and --lead");
    }
  }

  /** {@code experiment} with --push and --current over its own disturbance, checked against the episode's length. */
  private ExperimentSpec disturbed(ExperimentSpec experiment, double length) {
    Disturbance d = DisturbanceWords.of(push, current, at -> {
      if (at < 0 || at >= length) {
        throw new InputException("--push: at " + Numbers.format(at) + " s is not within the episode's "
            + Numbers.format(length) + " s");
      }
    });
    Disturbance own = experiment.disturbanceOrNone();
    if (own.hasPush() && !d.hasPush() && own.pushAt() >= length) {
      throw new InputException("the experiment's push at " + Numbers.format(own.pushAt()) + " s is not within the "
          + "episode's " + Numbers.format(length) + " s (--seconds)");
    }
    return d.isNone() ? experiment : experiment.withDisturbance(d);
  }

  /** {@code n} finite numbers separated by commas, else one line naming the option. */
  static double[] numbers(String option, String text, int n, String what) {
    String[] parts = text.split(",", -1);
    double[] v = new double[n];
    boolean ok = parts.length == n;
    for (int i = 0; ok && i < n; i++) {
      try {
        v[i] = Double.parseDouble(parts[i].strip());
        ok = Double.isFinite(v[i]);
      } catch (NumberFormatException e) {
        ok = false;
      }
    }
    if (!ok) {
      throw new InputException(option + " must be " + n + " finite numbers " + what + ", was " + text);
    }
    return v;
  }

  /** --path's file, else the course experiment's own path. */
  private PathSpec path(CharacterSpec character, ExperimentSpec experiment) {
    if (pathFile != null) {
      return PathReader.read(InputPaths.existingFile("a path file", pathFile.toString()));
    } else if (experiment.isCourse()) {
      return experiment.path();
    }
    throw new InputException("--path: needed: experiment " + experiment.name() + " of " + character.id()
        + " is not a course (no \"path\")");
  }

  /** --seconds, else the path's last time limit, else the default; at least one step. */
  private double length(PathSpec path, EpisodeSettings settings, CharacterSpec character, ExperimentSpec experiment) {
    double length = what.seconds(
        path.lastLimit() == Double.POSITIVE_INFINITY ? DEFAULT_SECONDS : path.lastLimit());
    StartChecks.atLeastOneStep(length, settings, what.seconds() != null, character.id() + " " + experiment.name());
    return length;
  }

  /** {@code --strokes}: the switched strokes along the path. */
  private Integer switched() {
    List<String> words = what.words();
    if (words.isEmpty() || words.size() > 2) {
      throw new ParameterException(spec.commandLine(), "with --strokes, expected <character> [<experiment>], got "
          + words.size() + " word" + (words.size() == 1 ? "" : "s")
          + (words.isEmpty() ? "" : ": " + String.join(" ", words)));
    }
    Map<ManoeuvreFollower.Manoeuvre, Path> files = strokeFiles(strokes);
    ManoeuvreFollower.Thresholds rule = thresholds(thresholds);
    EpisodeSettings given = fluid.settings();
    CharacterSpec character = CharacterLibrary.locate().load(words.get(0), given.legacy());
    ExperimentSpec experiment = character.experiment(words.size() == 2 ? words.get(1) : null);
    EpisodeSettings settings = fluid.settings(experiment);
    ManoeuvreFollower.Manoeuvre[] all = ManoeuvreFollower.Manoeuvre.values();
    double[][] vectors = new double[all.length][];
    ParameterSet cruise = null;
    for (ManoeuvreFollower.Manoeuvre m : all) {
      Path file = InputPaths.existingFile("a parameter file", files.get(m).toString());
      ParameterSet p = ParameterFile.read(file, character.layout());
      EvaluateCommand.bodyPlan(character, p, file);
      vectors[m.ordinal()] = p.toArray();
      if (m == ManoeuvreFollower.Manoeuvre.CRUISE) {
        cruise = p;
      }
    }
    Path cruiseFile = files.get(ManoeuvreFollower.Manoeuvre.CRUISE);
    SteeringGains gains = gains(RecordedGains.of(cruise, cruiseFile, character.steeringGains(cruise.toArray())));
    PathSpec path = path(character, experiment);
    double length = length(path, settings, character, experiment);
    experiment = disturbed(experiment, length);
    CourseRun.Switched r;
    try {
      r = CourseRun.switched(new Evaluator(character, experiment, settings), vectors, path, gains, rule, steerCruise,
          length);
    } catch (IllegalArgumentException e) {
      throw new InputException("--strokes: " + e.getMessage());
    }
    PrintWriter out = spec.commandLine().getOut();
    if (json) {
      Map<String, Object> m = jsonMap(character, experiment, cruiseFile, path, settings, r.course());
      m.remove("params");
      if (!steerCruise) {
        m.remove("lead");
      }
      Map<String, Object> named = new LinkedHashMap<>();
      Map<String, Object> in = new LinkedHashMap<>();
      double[] secondsIn = r.switching().seconds();
      for (ManoeuvreFollower.Manoeuvre s : all) {
        named.put(s.id(), files.get(s).toString());
        in.put(s.id(), secondsIn[s.ordinal()]);
      }
      Map<String, Object> j = new LinkedHashMap<>();
      j.put("character", m.remove("character"));
      j.put("experiment", m.remove("experiment"));
      j.put("strokes", named);
      j.put("thresholds", List.of(rule.cruise(), rule.turn()));
      j.put("steer_cruise", steerCruise);
      j.put("switches", r.switching().switches());
      j.put("seconds_in", in);
      j.putAll(m);
      out.println(toJson(j));
    } else {
      StringBuilder what = new StringBuilder("strokes");
      for (ManoeuvreFollower.Manoeuvre s : all) {
        what.append(s == all[0] ? " " : ", ").append(s.id()).append(' ').append(files.get(s));
      }
      print(out, character, experiment, what.toString(), path, settings, r.course(),
          "lookahead " + Numbers.brief(gains.lookahead()) + " m, thresholds " + Numbers.brief(rule.cruise()) + ", "
              + Numbers.brief(rule.turn()) + " rad"
              + (steerCruise ? ", cruise steered with lead " + Numbers.brief(gains.lead()) + " rad" : ""));
      double[] secondsIn = r.switching().seconds();
      StringBuilder times = new StringBuilder();
      for (ManoeuvreFollower.Manoeuvre s : all) {
        times.append(s == all[0] ? "" : ", ").append(s.id()).append(' ')
            .append(Numbers.brief(secondsIn[s.ordinal()])).append(" s");
      }
      out.printf("  %d switches; time per stroke: %s%n", r.switching().switches(), times);
    }
    out.flush();
    return 0;
  }

  /** {@code cruise=FILE,climb=FILE,dive=FILE,turn=FILE}, every stroke once, checked before any file is read. */
  static Map<ManoeuvreFollower.Manoeuvre, Path> strokeFiles(List<String> items) {
    Map<ManoeuvreFollower.Manoeuvre, Path> files = new java.util.EnumMap<>(ManoeuvreFollower.Manoeuvre.class);
    List<String> known = java.util.Arrays.stream(ManoeuvreFollower.Manoeuvre.values())
        .map(ManoeuvreFollower.Manoeuvre::id).toList();
    for (String item : items) {
      int eq = item.indexOf('=');
      if (eq <= 0 || eq == item.length() - 1) {
        throw new InputException("--strokes: expected NAME=FILE, was '" + item + "'");
      }
      String name = item.substring(0, eq).strip();
      int k = known.indexOf(name);
      if (k < 0) {
        throw new InputException("--strokes: unknown stroke '" + name + "' (known: " + String.join(", ", known)
            + ")");
      }
      ManoeuvreFollower.Manoeuvre m = ManoeuvreFollower.Manoeuvre.values()[k];
      if (files.put(m, Path.of(item.substring(eq + 1).strip())) != null) {
        throw new InputException("--strokes: " + name + " is given twice");
      }
    }
    for (ManoeuvreFollower.Manoeuvre m : ManoeuvreFollower.Manoeuvre.values()) {
      if (!files.containsKey(m)) {
        throw new InputException("--strokes: no " + m.id() + " stroke (needs " + String.join(", ", known) + ")");
      }
    }
    return files;
  }

  /** {@code E1,E2} (picocli splits them), or the default. */
  static ManoeuvreFollower.Thresholds thresholds(List<String> given) {
    if (given == null) {
      return ManoeuvreFollower.Thresholds.DEFAULT;
    }
    String text = String.join(",", given);
    String[] parts = given.toArray(new String[0]);
    try {
      if (parts.length == 2) {
        double e1 = Double.parseDouble(parts[0].strip());
        double e2 = Double.parseDouble(parts[1].strip());
        if (e1 >= 0 && e1 < e2 && e2 <= Math.PI) {
          return new ManoeuvreFollower.Thresholds(e1, e2);
        }
      }
    } catch (NumberFormatException e) {
      // reported below
    }
    throw new InputException("--thresholds must be E1,E2 with 0 <= E1 < E2 <= pi (rad), was " + text);
  }

  /** The options' gains over the ones the parameter file records. */
  private SteeringGains gains(SteeringGains recorded) {
    return gains(recorded, lookahead, lead);
  }

  /** {@code --lookahead} and {@code --lead} (each null when not given) over {@code recorded}, checked. */
  static SteeringGains gains(SteeringGains recorded, Double lookahead, Double lead) {
    double d = recorded.lookahead();
    double l = recorded.lead();
    if (lookahead != null) {
      d = FluidOptions.finite("--lookahead", lookahead);
      if (d <= 0) {
        throw new InputException("--lookahead must be > 0, was " + Numbers.format(d));
      }
    }
    if (lead != null) {
      l = FluidOptions.finite("--lead", lead);
      if (l <= 0 || l > Math.PI) {
        throw new InputException("--lead must be in (0, pi], was " + Numbers.format(l));
      }
    }
    return new SteeringGains(d, l);
  }

  /** The object {@code --json} prints: the keys of docs/formats.md, "follow --json", in that order. */
  static Map<String, Object> jsonMap(CharacterSpec character, ExperimentSpec experiment, Path file, PathSpec path,
      EpisodeSettings settings, CourseResult r) {
    Map<String, Object> m = new LinkedHashMap<>();
    m.put("character", character.id());
    m.put("experiment", experiment.name());
    m.put("params", file.toString());
    m.put("path", path.name());
    m.put("lookahead", r.gains().lookahead());
    m.put("lead", r.gains().lead());
    m.put("reached", r.reached());
    m.put("waypoint_count", r.waypoints().size());
    m.put("all_in_time", r.allInTime());
    m.put("finished_at", finiteOrNull(r.finishedAt()));
    List<Map<String, Object>> ws = new ArrayList<>();
    for (WaypointResult w : r.waypoints()) {
      Waypoint p = w.waypoint();
      Map<String, Object> o = new LinkedHashMap<>();
      o.put("x", p.x());
      o.put("depth", p.depth());
      o.put("radius", p.radius());
      o.put("within", p.hasLimit() ? p.within() : null);
      o.put("speed", p.hasSpeed() ? p.speed() : null);
      o.put("reached_at", finiteOrNull(w.reachedAt()));
      o.put("in_time", w.inTime());
      o.put("status", w.status().words());
      o.put("closest", finiteOrNull(w.closest()));
      o.put("cross_track_max", finiteOrNull(w.crossTrackMax()));
      o.put("cross_track_rms", finiteOrNull(w.crossTrackRms()));
      o.put("leg_speed", finiteOrNull(w.legSpeed()));
      ws.add(o);
    }
    m.put("waypoints", ws);
    m.put("seconds", EvaluateCommand.simulatedSeconds(r.episode(), settings));
    m.put("steps", r.episode().steps());
    m.put("blown_up", r.episode().blownUp());
    m.put("blow_up", r.episode().blowUp() == null ? null : r.episode().blowUp().id());
    m.put("blow_up_tolerated", r.episode().tolerated() == null ? null : r.episode().tolerated().id());
    m.put("final_x", finiteOrNull(r.episode().finalX()));
    m.put("final_depth", finiteOrNull(r.finalDepth()));
    m.put("energy", finiteOrNull(r.episode().energy()));
    m.put("work", finiteOrNull(r.work()));
    m.put("stroke", StrokeJson.map(r.episode().stroke()));
    m.put("legacy", settings.legacy().stream().sorted().map(Legacy::id).toList());
    Disturbance d = experiment.disturbanceOrNone();
    m.put("fluid", RunOptions.fluidMap(d.hasCurrent() ? Evaluator.current(settings.fluid(), d) : settings.fluid()));
    m.put("hz", settings.world().hz());
    m.put("substeps", settings.world().substeps());
    m.put("integration", settings.world().integration().key());
    m.put("drive", settings.world().drive().key());
    m.put("disturbance", d.isNone() ? null : RunOptions.disturbanceMap(d));
    return m;
  }

  static void print(PrintWriter out, CharacterSpec character, ExperimentSpec experiment, Path file, PathSpec path,
      EpisodeSettings settings, CourseResult r) {
    print(out, character, experiment, file.toString(), path, settings, r, "lookahead "
        + Numbers.brief(r.gains().lookahead()) + " m, lead " + Numbers.brief(r.gains().lead()) + " rad");
  }

  private static void print(PrintWriter out, CharacterSpec character, ExperimentSpec experiment, String what,
      PathSpec path, EpisodeSettings settings, CourseResult r, String steering) {
    out.printf("%s %s: %s along %s (%s)%n", character.id(), experiment.name(), what, path.name(), steering);
    Disturbance d = experiment.disturbanceOrNone();
    if (!d.isNone()) {
      out.printf("  disturbed:%s%s%n", d.hasPush() ? " push (" + Numbers.brief(d.pushX()) + ", "
          + Numbers.brief(d.pushY()) + ") N s at " + Numbers.brief(d.pushAt()) + " s" : "",
          d.hasCurrent() ? (d.hasPush() ? "," : "") + " current (" + Numbers.brief(d.currentX()) + ", "
          + Numbers.brief(d.currentY()) + ") m/s" : "");
    }
    out.printf("  legacy %s, %s%n", Legacy.format(settings.legacy()), FluidLine.describe(settings));
    out.printf("  %-3s %8s %7s %6s %16s %7s %8s %14s %8s %9s%n", "#", "x", "depth", "radius", "reached", "limit",
        "closest", "cross-track max", "rms", "speed");
    int k = 1;
    for (WaypointResult w : r.waypoints()) {
      Waypoint p = w.waypoint();
      String reached = w.reached() ? Numbers.brief(w.reachedAt()) + " s" : w.status().words();
      String limit = p.hasLimit() ? Numbers.brief(p.within()) + (w.inTime() ? "" : "!") : "-";
      out.printf("  %-3d %8s %7s %6s %16s %7s %8s %14s %8s %9s%n", k++, Numbers.brief(p.x()),
          Numbers.brief(p.depth()), Numbers.brief(p.radius()), reached, limit, measured(w.closest(), ""),
          measured(w.crossTrackMax(), ""), measured(w.crossTrackRms(), ""), measured(w.legSpeed(), " m/s"));
    }
    double simulated = EvaluateCommand.simulatedSeconds(r.episode(), settings);
    out.printf("  %d of %d waypoints reached%s; %s s simulated (%d steps)%s%n", r.reached(), r.waypoints().size(),
        r.reached() == r.waypoints().size() ? " by " + Numbers.brief(r.finishedAt()) + " s" : "",
        Numbers.brief(simulated), r.episode().steps(), Statistics.blewUp(r.episode(), ", "));
    out.printf("  energy %s N·m (sum over steps and joints of |tau|), work %s J%n",
        Numbers.brief(r.episode().energy()), Numbers.brief(r.work()));
    Statistics.stroke(out, r.episode().stroke());
    out.printf("  final x %s m, depth %s m%n", Numbers.brief(r.episode().finalX()), Numbers.brief(r.finalDepth()));
  }

  /** A measured value with its unit, or "-" for one not measured (NaN): never a number that reads as one. */
  private static String measured(double v, String unit) {
    return Double.isNaN(v) ? "-" : Numbers.brief(v) + unit;
  }

  private static Object finiteOrNull(double v) {
    return Double.isFinite(v) ? v : null;
  }

  private static String toJson(Map<String, Object> m) {
    try {
      return new ObjectMapper().writeValueAsString(m);
    } catch (JsonProcessingException e) {
      throw new IllegalStateException(e);
    }
  }
}
