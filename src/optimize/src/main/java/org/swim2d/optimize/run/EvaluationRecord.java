package org.swim2d.optimize.run;

import static org.swim2d.optimize.run.JsonValues.field;
import static org.swim2d.optimize.run.JsonValues.nullIfNaN;
import static org.swim2d.optimize.run.JsonValues.num;
import static org.swim2d.optimize.run.JsonValues.number;
import static org.swim2d.optimize.run.JsonValues.text;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.InputFiles;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.measure.GoalResult;
import org.swim2d.control.spec.BodyPlan;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.StrokeMetrics;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.FluidSetting;

/**
 * One evaluation of a parameter file as {@code evaluate --json} prints it and a sweep task's {@code eval.json}
 * keeps it (docs/formats.md, "evaluate --json"): written by {@link #toJson()} and read back by {@link #read}, so
 * collect, the report and the sweep read one type instead of string keys. A statistic that is undefined or not
 * finite is NaN here and {@code null} in the file; a key an older swim2d did not write reads as NaN, empty or null.
 *
 * @param character the character's ID
 * @param experiment the experiment's name ({@code default} for the default one)
 * @param params the parameter file as given, or null
 * @param cost the experiment's cost (paper eq. 9, or an experiment of requirements' objective and penalty)
 * @param terms the weighted cost terms by name as listed (those only used when not 0 left out otherwise)
 * @param seconds simulated time actually run: steps / hz
 * @param steps world steps run
 * @param blownUp the simulation blew up (docs/physics.md, "Blow-ups")
 * @param blowUp why: {@code non-finite}, {@code runaway}, {@code joint}, {@code cap} or {@code energy}; null if it
 *     did not (and in a file of an older version)
 * @param tolerated the first blow-up cause seen that did not end the episode (an experiment of eq.-9 weights
 *     ends only on the original's two), or null
 * @param meanSpeed sum of v_x dt over the episode divided by its length, m/s
 * @param finalX root x at the end minus its start x, m
 * @param netSpeed finalX / seconds, m/s
 * @param finalY root y at the end (world), m
 * @param finalAngle root angle at the end, rad, not wrapped
 * @param maxAbsAngleDeviation max |theta - theta_0|, unwrapped, rad
 * @param minWindowSpeed2s the slowest 2-s window's mean speed, m/s
 * @param maxDepth deepest the root went below the surface, m
 * @param energy sum over steps and joints of |tau_j|, N·m
 * @param legacy the legacy switches in effect, by ID, sorted
 * @param fluid the fluid the episode ran in (null only in a file of an older version without it)
 * @param hz control steps per second
 * @param substeps physics steps per control step (1 in a record written before sub-steps existed)
 * @param integration how the physics step integrated the drag, {@code explicit} or {@code implicit} (explicit in
 *     a record written before it was a setting)
 * @param drive where the drives were evaluated, {@code held} or {@code substep} (held in a record written before it
 *     was a setting)
 * @param goals the requirements and objective as measured ({@link GoalResult#NONE}: an experiment of eq.-9 weights)
 * @param body an optimized body's slots and totals, or null for a character without a morphology
 * @param stroke the stroke's power per kg and kinematics ({@link StrokeMetrics#NONE} in a file without them)
 */
public record EvaluationRecord(String character, String experiment, String params, double cost,
    Map<String, Double> terms, double seconds, long steps, boolean blownUp, String blowUp, String tolerated,
    double meanSpeed, double finalX,
    double netSpeed, double finalY, double finalAngle, double maxAbsAngleDeviation, double minWindowSpeed2s,
    double maxDepth, double energy, List<String> legacy, FluidParams fluid, double hz, int substeps,
    String integration, String drive, GoalResult goals, Body body, StrokeMetrics stroke) {
  private static final ObjectMapper JSON = new ObjectMapper().disable(SerializationFeature.INDENT_OUTPUT);

  /**
   * An optimized body as built: each morphology slot's value (after normalising) and the totals.
   *
   * @param slots slot name -> value, in the layout's order
   * @param area total area of every body, m²
   * @param mass total mass, kg
   */
  public record Body(Map<String, Double> slots, double area, double mass) {
    public Body {
      slots = Collections.unmodifiableMap(new LinkedHashMap<>(slots));
    }

    static Body of(CharacterSpec character, BodyPlan plan) {
      Map<String, Double> slots = new LinkedHashMap<>();
      double[] v = plan.values();
      List<String> names = character.morphology().names();
      for (int k = 0; k < v.length; k++) {
        slots.put(names.get(k), v[k]);
      }
      return new Body(slots, plan.area(), plan.mass());
    }
  }

  public EvaluationRecord {
    terms = Collections.unmodifiableMap(new LinkedHashMap<>(terms));
    legacy = List.copyOf(legacy);
    meanSpeed = finiteOrNaN(meanSpeed);
    finalX = finiteOrNaN(finalX);
    netSpeed = finiteOrNaN(netSpeed);
    finalY = finiteOrNaN(finalY);
    finalAngle = finiteOrNaN(finalAngle);
    maxAbsAngleDeviation = finiteOrNaN(maxAbsAngleDeviation);
    minWindowSpeed2s = finiteOrNaN(minWindowSpeed2s);
    maxDepth = finiteOrNaN(maxDepth);
    energy = finiteOrNaN(energy);
    stroke = stroke == null ? StrokeMetrics.NONE : stroke;
  }

  /**
   * The record of result {@code r} of {@code character} and {@code experiment} for parameter file {@code file} (may
   * be null), in {@code settings}; {@code plan} is the body its vector gave (null leaves {@code body} out, as for a
   * character without a morphology).
   */
  public static EvaluationRecord of(CharacterSpec character, ExperimentSpec experiment, Path file,
      EpisodeSettings settings, EpisodeResult r, BodyPlan plan) {
    double simulated = r.steps() / settings.world().hz();
    return new EvaluationRecord(character.id(), experiment.name(), file == null ? null : file.toString(), r.cost(),
        r.terms().named(), simulated, r.steps(), r.blownUp(), r.blowUp() == null ? null : r.blowUp().id(),
        r.tolerated() == null ? null : r.tolerated().id(), r.meanSpeed(), r.finalX(),
        simulated > 0 ? r.finalX() / simulated : Double.NaN, r.finalY(), r.finalAngle(), r.maxAbsAngleDeviation(),
        r.minWindowSpeed2s(), r.maxDepth(), r.energy(),
        settings.legacy().stream().sorted().map(Legacy::id).toList(), settings.fluid(), settings.world().hz(),
        settings.world().substeps(), settings.world().integration().key(),
        settings.world().drive().key(), r.goals(),
        plan != null && character.morphology().active() ? Body.of(character, plan) : null, r.stroke());
  }

  /** True if every requirement holds and the simulation did not blow up (an experiment of weights: not blown up). */
  public boolean success() {
    return !blownUp && goals.success();
  }

  /** The object as evaluate --json prints it: the keys of docs/formats.md, in that order. */
  public Map<String, Object> toMap() {
    Map<String, Object> m = new LinkedHashMap<>();
    m.put("character", character);
    m.put("experiment", experiment);
    m.put("params", params);
    m.put("cost", cost);
    m.put("terms", terms);
    m.put("seconds", seconds);
    m.put("steps", steps);
    m.put("blown_up", blownUp);
    m.put("blow_up", blowUp);
    m.put("blow_up_tolerated", tolerated);
    m.put("mean_speed", nullIfNaN(meanSpeed));
    m.put("final_x", nullIfNaN(finalX));
    // Progress the positions show (final_x over the simulated time); can be below mean_speed when JBox2D's
    // position correction moves bodies against their velocity (fast, stiff strokes: docs/human.md).
    m.put("net_speed", nullIfNaN(netSpeed));
    m.put("final_y", nullIfNaN(finalY));
    m.put("final_angle", nullIfNaN(finalAngle));
    m.put("max_abs_angle_deviation", nullIfNaN(maxAbsAngleDeviation));
    m.put("min_window_speed_2s", nullIfNaN(minWindowSpeed2s));
    m.put("max_depth", nullIfNaN(maxDepth));
    m.put("energy", nullIfNaN(energy));
    m.put("legacy", legacy);
    m.put("fluid", fluid == null ? null : RunOptions.fluidMap(fluid));
    m.put("hz", hz);
    m.put("substeps", substeps);
    m.put("integration", integration);
    m.put("drive", drive);
    if (!goals.isEmpty()) {
      m.putAll(GoalsJson.map(goals, blownUp));
    }
    if (body != null) {
      Map<String, Object> b = new LinkedHashMap<>();
      b.put("slots", body.slots());
      b.put("area", body.area());
      b.put("mass", body.mass());
      m.put("body", b);
    }
    m.put("stroke", StrokeJson.map(stroke));
    return m;
  }

  /** One line of JSON, as evaluate --json prints it. */
  public String toJson() {
    try {
      return JSON.writeValueAsString(toMap());
    } catch (JsonProcessingException e) {
      throw new IllegalStateException(e);
    }
  }

  /** The most an eval.json holds (a few KiB with every requirement): a larger file is refused unread. */
  public static final long MAX_BYTES = InputFiles.MIB;

  /** Reads an eval.json file; IOException naming the file if it is not one. */
  public static EvaluationRecord read(Path file) throws IOException {
    JsonNode n;
    try {
      n = JSON.readTree(InputFiles.read(file, "an evaluate --json file", MAX_BYTES));
    } catch (org.swim2d.control.base.InputException e) { // too large, a folder, unreadable: named as the others are
      throw new IOException(e.getMessage());
    } catch (JsonProcessingException e) {
      throw new IOException(file + ": not JSON (" + e.getOriginalMessage() + ")");
    }
    try {
      return parse(n);
    } catch (IllegalArgumentException e) {
      throw new IOException(file + ": " + e.getMessage());
    }
  }

  /** Parses one evaluate --json object; IllegalArgumentException naming the key that is missing or wrong. */
  public static EvaluationRecord parse(String json) {
    try {
      return parse(JSON.readTree(json));
    } catch (JsonProcessingException e) {
      throw new IllegalArgumentException("not JSON (" + e.getOriginalMessage() + ")");
    }
  }

  /** Parses one evaluate --json object already read as a tree. */
  public static EvaluationRecord parse(JsonNode n) {
    if (n == null || !n.isObject() || !n.has("cost")) {
      throw new IllegalArgumentException("not an evaluate --json object (no 'cost')");
    }
    Map<String, Double> terms = new LinkedHashMap<>();
    if (n.hasNonNull("terms")) {
      for (Iterator<Map.Entry<String, JsonNode>> it = n.get("terms").fields(); it.hasNext(); ) {
        Map.Entry<String, JsonNode> e = it.next();
        terms.put(e.getKey(), number(e.getValue(), "terms." + e.getKey()));
      }
    }
    List<String> legacy = new ArrayList<>();
    if (n.hasNonNull("legacy")) {
      n.get("legacy").forEach(x -> legacy.add(x.asText()));
    }
    FluidParams fluid = null;
    if (n.hasNonNull("fluid")) {
      JsonNode f = n.get("fluid");
      fluid = FluidSetting.fromRecord(k -> {
        JsonNode v = f.get(k);
        return v == null || v.isNull() ? null : v.isNumber() ? (Object) v.asDouble() : v.isTextual() ? v.asText() : v;
      });
    }
    GoalResult goals = n.has("requirements") ? GoalsJson.read(n) : GoalResult.NONE;
    Body body = null;
    if (n.hasNonNull("body")) {
      JsonNode b = n.get("body");
      Map<String, Double> slots = new LinkedHashMap<>();
      field(b, "slots").fields().forEachRemaining(e -> slots.put(e.getKey(), number(e.getValue(), e.getKey())));
      body = new Body(slots, num(b, "area"), num(b, "mass"));
    }
    return new EvaluationRecord(text(n, "character"), text(n, "experiment"), text(n, "params"), num(n, "cost"),
        terms, num(n, "seconds"), n.path("steps").asLong(0), n.path("blown_up").asBoolean(false),
        text(n, "blow_up"), text(n, "blow_up_tolerated"), num(n, "mean_speed"), num(n, "final_x"), num(n, "net_speed"), num(n, "final_y"), num(n, "final_angle"),
        num(n, "max_abs_angle_deviation"), num(n, "min_window_speed_2s"), num(n, "max_depth"), num(n, "energy"),
        legacy, fluid, num(n, "hz"), n.path("substeps").asInt(1),
        n.path("integration").asText("explicit"), n.path("drive").asText("held"), goals, body, StrokeJson.read(n));
  }

  private static double finiteOrNaN(double v) {
    return Double.isFinite(v) ? v : Double.NaN;
  }
}
