package org.swim2d.optimize.run;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.base.SetPoint;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.RequirementSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;
import org.swim2d.search.GenerationStats;
import org.swim2d.search.SearchResult;
import org.swim2d.search.SearchSettings;
import org.swim2d.physics.FluidModel;
import org.swim2d.physics.FluidSetting;

/**
 * What a run folder records about one optimization and how it is written, shared by the command line and the
 * GUI's Optimize panel so both write the same folder: run.json's subject (character, its file and hash, the
 * experiment, the fluid, step rate and legacy switches), params.csv's comment lines, and the replay of the best
 * vector whose cost terms go into run.json.
 *
 * @param characterFile how the character was named: its ID when it is the character library's file of that ID,
 *     else a path
 */
public record RunRecord(CharacterSpec character, ExperimentSpec experiment, String characterFile,
    EpisodeSettings episode, SearchSettings search) {

  private static final Pattern FLUID = Pattern.compile(
      "density ([^,]+), drag ([^,]+), p ([^,]+), C_b ([^,]+), flow ([^,]+), lift ([^,]+), ([^ ]+) Hz"
          + "(?: x (\\d+) substeps)?(?:, (implicit) drag)?(?:, (\\w+): (.*))?");

  /** The ID when {@code character} is the library's file of that ID, else the file's path. */
  public static String characterFile(CharacterSpec character, CharacterLibrary library) {
    return library.isLibraryFile(character) ? character.id()
        : character.source().toAbsolutePath().normalize().toString();
  }

  /** run.json's subject. */
  public RunSubject subject() {
    return new RunSubject(character.id(), characterFile, character.contentHash(),
        experiment.isDefault() ? null : experiment.name(), character.layout().size(), options(episode, experiment),
        source(character));
  }

  /**
   * The sum of what makes this run the run it is: run.json's subject (character ID and file, the content hash of
   * the file and its parts, experiment, dimension, fluid, step rate, legacy switches, experiment settings; not
   * where the file was found) and its search settings but the thread count (seed, engine, budget, start...).
   * Each checkpoint carries it, so {@code --resume} refuses a state file of another run copied into the folder.
   */
  public String identity() {
    com.fasterxml.jackson.databind.node.ObjectNode subjectTree =
        (com.fasterxml.jackson.databind.node.ObjectNode) RunJson.tree(subject());
    subjectTree.remove("characterSource");
    com.fasterxml.jackson.databind.node.ObjectNode settingsTree =
        (com.fasterxml.jackson.databind.node.ObjectNode) RunJson.tree(search);
    settingsTree.remove("threads");
    String text = "subject " + subjectTree + "\nsettings " + settingsTree + "\n";
    return Digests.of(text.getBytes(java.nio.charset.StandardCharsets.UTF_8));
  }

  /**
   * The file a character was read from: its absolute path, or {@code built in:<path in the jar>} for a character
   * built into the jar.
   */
  public static String source(CharacterSpec character) {
    java.nio.file.Path file = character.source();
    return file.getFileSystem().equals(java.nio.file.FileSystems.getDefault())
        ? file.toAbsolutePath().normalize().toString() : CharacterLibrary.BUILT_IN + ":" + file;
  }

  /**
   * params.csv's comment lines for the winner {@code best}: its cost (the objective value for an experiment of
   * requirements) and, for those, whether it meets them all ({@code feasible}) and its total violation.
   */
  public Map<String, String> metadata(org.swim2d.search.RestartResult best) {
    Map<String, String> m = metadata(best.bestCost());
    if (experiment.gains() != null) { // gains the experiment fixed, no slot of the vector: the stroke's, recorded
      m.put(org.swim2d.optimize.course.RecordedGains.LOOKAHEAD, Double.toString(experiment.gains().lookahead()));
      m.put(org.swim2d.optimize.course.RecordedGains.LEAD, Double.toString(experiment.gains().lead()));
    }
    if (experiment.hasGoals()) {
      m.put("feasible", Boolean.toString(best.best().feasible()));
      m.put("violation", Double.toString(best.best().violation()));
    }
    return m;
  }

  /** params.csv's comment lines: only what is the same for identical runs. */
  public Map<String, String> metadata(double cost) {
    Map<String, String> m = ParameterFile.metadata(character.id(), experiment.name(), cost);
    m.put("seed", Long.toString(search.seed()));
    if (search.strategy() != SearchSettings.Strategy.HANSEN) { // absent for the default
      m.put("strategy", search.strategy().name().toLowerCase(Locale.ROOT));
    }
    m.put("legacy", Legacy.format(episode.legacy()));
    m.put("fluid", describe(episode));
    return m;
  }

  /** The weighted cost terms of eq. 9 by name, as run.json records them. */
  public static Map<String, Double> termsOf(EpisodeResult r) {
    return r.terms().named();
  }

  /** run.json's {@code subject.options}: fluid, step rate, legacy switches and the experiment's cost settings. */
  public static Map<String, Object> options(EpisodeSettings episode, ExperimentSpec e) {
    Map<String, Object> m = new LinkedHashMap<>();
    m.put("fluid", fluidMap(episode.fluid()));
    m.put("hz", episode.world().hz());
    m.put("substeps", episode.world().substeps());
    m.put("integration", episode.world().integration().key());
    m.put("legacy", episode.legacy().stream().sorted().map(Legacy::id).toList());
    Map<String, Object> x = new LinkedHashMap<>();
    x.put("seconds", e.seconds());
    x.put("goalSpeed", e.goalSpeed());
    x.put("goalDisplacement", e.goalDisplacement());
    x.put("weights", e.weights().values());
    x.put("orientationThreshold", e.orientationThreshold());
    x.put("depthThreshold", e.depthThreshold());
    x.put("settle", e.settleSeconds());
    x.put("fluidVariants", e.fluidVariants().stream().map(v -> { // in this order (Map.of's order varies by JVM)
      Map<String, Object> f = new LinkedHashMap<>();
      f.put("density", v.densityScale());
      f.put("drag", v.dragScale());
      return f;
    }).toList());
    if (e.hasGoals()) { // beyond the paper: only an experiment of requirements has these keys
      Map<String, Object> rs = new LinkedHashMap<>();
      for (RequirementSpec r : e.requirements()) {
        Map<String, Object> b = new LinkedHashMap<>();
        if (r.hasAtLeast()) {
          b.put("atLeast", r.atLeast());
        }
        if (r.hasAtMost()) {
          b.put("atMost", r.atMost());
        }
        b.putAll(r.parameters());
        rs.put(r.quantity(), b);
      }
      x.put("requirements", rs);
      x.put("objective", Map.of(e.objective().sense(), e.objective().quantity()));
    }
    if (e.isManyPaths()) { // every path swum: its file (or how it was drawn), hash and limits
      x.put("paths", e.paths().stream().map(RunRecord::pathMap).toList());
    } else if (e.isCourse()) { // the path file swum, its content hash and every waypoint with its time limit
      x.put("path", pathMap(e.path()));
    }
    if (e.randomPaths() != null) {
      org.swim2d.control.spec.RandomPaths r = e.randomPaths();
      Map<String, Object> rp = new LinkedHashMap<>();
      rp.put("seed", r.seed());
      rp.put("count", r.count());
      rp.put("waypoints", List.of(r.minWaypoints(), r.maxWaypoints()));
      rp.put("ahead", List.of(r.minAhead(), r.maxAhead()));
      rp.put("depth", List.of(r.minDepth(), r.maxDepth()));
      rp.put("slope", r.slope());
      rp.put("back", r.back());
      rp.put("radius", r.radius());
      x.put("randomPaths", rp);
    }
    if (e.limits() != null) {
      Map<String, Object> w = new LinkedHashMap<>();
      w.put("speed", e.limits().speed());
      w.put("slack", e.limits().slack());
      x.put("within", w);
    }
    if (e.gains() != null) {
      Map<String, Object> g = new LinkedHashMap<>();
      g.put("lookahead", e.gains().lookahead());
      g.put("lead", e.gains().lead());
      x.put("steering", g);
    }
    if (e.disturbance() != null) {
      x.put("disturbance", disturbanceMap(e.disturbance()));
    }
    if (!e.fluid().isEmpty()) { // the keys the experiment's own fluid gives (subject.options.fluid is the effect)
      x.put("fluid", e.fluid().given());
    }
    if (!e.setPoint().equals(SetPoint.SURFACE)) {
      Map<String, Object> sp = new LinkedHashMap<>();
      sp.put("pitch", e.setPoint().pitch());
      sp.put("depth", e.setPoint().depth());
      x.put("setPoint", sp);
    }
    m.put("experiment", x);
    return m;
  }

  /**
   * A course's path as run.json records it: {@code name}, {@code file} (the path file, or how a random course was
   * drawn), {@code sha256} (the file's bytes; null for a path from no file) and {@code waypoints} with each one's
   * {@code x}, {@code depth}, {@code radius} and {@code within} (the time limit the course uses).
   */
  public static Map<String, Object> pathMap(org.swim2d.control.spec.PathSpec p) {
    Map<String, Object> m = new LinkedHashMap<>();
    m.put("name", p.name());
    m.put("file", p.source());
    m.put("sha256", p.contentHash());
    List<Map<String, Object>> ws = new java.util.ArrayList<>();
    for (org.swim2d.control.spec.Waypoint w : p.waypoints()) {
      Map<String, Object> o = new LinkedHashMap<>();
      o.put("x", w.x());
      o.put("depth", w.depth());
      o.put("radius", w.radius());
      o.put("within", w.hasLimit() ? w.within() : null);
      ws.add(o);
    }
    m.put("waypoints", ws);
    return m;
  }

  /** A disturbance as run.json and {@code follow --json} record it: {@code push} and {@code current}, or null. */
  public static Map<String, Object> disturbanceMap(org.swim2d.control.spec.Disturbance d) {
    Map<String, Object> m = new LinkedHashMap<>();
    if (d.hasPush()) {
      Map<String, Object> p = new LinkedHashMap<>();
      p.put("at", d.pushAt());
      p.put("impulse", List.of(d.pushX(), d.pushY()));
      m.put("push", p);
    } else {
      m.put("push", null);
    }
    m.put("current", d.hasCurrent() ? List.of(d.currentX(), d.currentY()) : null);
    return m;
  }

  /** The fluid as run.json and {@code evaluate --json} name its fields: {@link FluidSetting#record}. */
  public static Map<String, Object> fluidMap(FluidParams f) {
    return FluidSetting.record(f);
  }

  /**
   * The episode settings that {@link #options} recorded; IllegalArgumentException (or ClassCastException) if the
   * map does not describe them.
   */
  public static EpisodeSettings episodeFromOptions(Map<String, Object> options) {
    @SuppressWarnings("unchecked")
    Map<String, Object> f = (Map<String, Object>) options.get("fluid");
    if (f == null || !(options.get("hz") instanceof Number hz)) {
      throw new IllegalArgumentException("no fluid and hz");
    }
    FluidParams fluid = FluidSetting.fromRecord(f::get);
    // A run recorded before sub-steps existed ran one physics step per control step.
    int substeps = options.get("substeps") instanceof Number n ? n.intValue() : 1;
    WorldSettings world = WorldSettings.defaults().withHz(hz.doubleValue()).withSubsteps(substeps);
    // ... and, before the integration was a setting, the original's explicit drag.
    if (options.get("integration") instanceof String i) {
      world = world.withIntegration(Integration.of(i));
    }
    @SuppressWarnings("unchecked")
    List<String> legacy = (List<String>) options.get("legacy");
    return new EpisodeSettings(fluid, world, Legacy.parse(legacy == null ? "" : String.join(",", legacy)));
  }

  /**
   * params.csv's {@code # fluid:} line: {@code density 1.1, drag 0.7, p 1, C_b 1, flow 0, lift 0, 60 Hz}, with
   * {@code x 8 substeps} after the rate when the world takes more than one physics step per control step and
   * {@code , implicit drag} when it integrates the drag implicitly.
   */
  public static String describe(EpisodeSettings s) {
    FluidParams f = s.fluid();
    return "density " + Numbers.format(f.density()) + ", drag " + Numbers.format(f.dragCoefficient()) + ", p "
        + Numbers.format(f.dragExponent()) + ", C_b " + Numbers.format(f.buoyancyScale()) + ", flow "
        + Numbers.format(f.flowVelocity()) + ", lift " + Numbers.format(f.liftCoefficient()) + ", "
        + Numbers.format(s.world().hz()) + " Hz"
        + (s.world().substeps() == 1 ? "" : " x " + s.world().substeps() + " substeps")
        + (s.world().integration() == Integration.EXPLICIT ? "" : ", " + s.world().integration().key() + " drag")
        + (f.model() == FluidModel.PAPER ? "" : modelDescription(f));
  }

  /** {@code , hydrodynamic: viscosity 1.0E-6, pressureDrag 1.98, ...}: the model's rows of the fluid table. */
  private static String modelDescription(FluidParams f) {
    StringBuilder b = new StringBuilder(", ").append(f.model().id()).append(":");
    String sep = " ";
    for (FluidSetting row : FluidSetting.values()) {
      if (row.hydrodynamicOnly() && row != FluidSetting.MODEL) {
        b.append(sep).append(row.key()).append(' ').append(Numbers.format(row.value(f)));
        sep = ", ";
      }
    }
    return b.toString();
  }

  /**
   * The settings of params.csv's {@code # fluid:} and {@code # legacy:} lines (either may be null); empty if
   * both are null or the fluid line is not one {@link #describe} wrote.
   */
  public static Optional<EpisodeSettings> fromDescription(String fluidLine, String legacyLine) {
    if (fluidLine == null && legacyLine == null) {
      return Optional.empty();
    }
    FluidParams fluid = FluidParams.water();
    WorldSettings world = WorldSettings.defaults();
    if (fluidLine != null) {
      Matcher m = FLUID.matcher(fluidLine);
      if (!m.matches()) {
        return Optional.empty();
      }
      fluid = new FluidParams(group(m, 1), group(m, 2), group(m, 3), group(m, 4), group(m, 5),
          fluid.surfaceHeight(), group(m, 6));
      world = world.withHz(group(m, 7));
      if (m.group(8) != null) {
        world = world.withSubsteps(Integer.parseInt(m.group(8)));
      }
      if (m.group(9) != null) {
        world = world.withIntegration(Integration.of(m.group(9)));
      }
      if (m.group(10) != null) {
        try {
          fluid = fluid.withModel(FluidModel.parse(m.group(10)));
          for (String pair : m.group(11).split(", ")) {
            String[] kv = pair.strip().split(" ");
            FluidSetting row = FluidSetting.ofKey(kv[0]);
            if (row == null || kv.length != 2) {
              return Optional.empty();
            }
            fluid = row.with(fluid, Double.parseDouble(kv[1]));
          }
        } catch (IllegalArgumentException e) {
          return Optional.empty();
        }
      }
    }
    return Optional.of(new EpisodeSettings(fluid, world, Legacy.parse(legacyLine)));
  }

  private static double group(Matcher m, int g) {
    return Double.parseDouble(m.group(g).strip());
  }
}
