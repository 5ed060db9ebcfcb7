package org.swim2d.report;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.io.ParameterSet;
import org.swim2d.optimize.run.EvaluationRecord;
import org.swim2d.optimize.setting.Setting;
import org.swim2d.optimize.setting.SettingValues;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.WorldSettings;

/**
 * The bar a swimming human must meet (docs/human.md): its parameters replayed for 10 s as {@code evaluate
 * --json} replays them, in the default fluid and in eight others, each number against its bound.
 *
 * <p>Default fluid: {@code mean_speed} and {@code net_speed} at least 0.5 m/s, {@code min_window_speed_2s} above 0
 * (it never stalls for 2 s), {@code max_abs_angle_deviation} below 0.5 rad (it does not roll), {@code max_depth} at
 * most 0.5 m (it stays at the surface). Density 0.88 and 1.32, drag 0.56 and 0.84 (x0.8 and x1.2) and their four
 * combinations: {@code mean_speed} and {@code net_speed} at least 0.3 m/s. Both speeds, because {@code
 * mean_speed} integrates the torso's velocity and {@code net_speed} is {@code final_x} / 10 s: JBox2D's position
 * correction can move a fast stroke back while its velocity says forward.
 */
final class HumanBar {
  /** How long each replay runs, s. */
  public static final String SECONDS = "10";

  /** A comparison of a number with its bound. */
  public enum Op {
    AT_LEAST(">="), ABOVE(">"), BELOW("<"), AT_MOST("<=");

    private final String text;

    Op(String text) {
      this.text = text;
    }

    boolean holds(double value, double bound) {
      return switch (this) {
        case AT_LEAST -> value >= bound;
        case ABOVE -> value > bound;
        case BELOW -> value < bound;
        case AT_MOST -> value <= bound;
      };
    }

    public String text() {
      return text;
    }
  }

  /**
   * One criterion: a number of evaluate --json under some fluid options, and its bound.
   *
   * @param label how the line names it after the character, e.g. {@code mean_speed (10 s)}
   * @param key the evaluate --json key
   * @param fluid the fluid options of the replay, e.g. {@code --density 0.88}; empty for the default fluid
   * @param op the comparison
   * @param bound the bound, as the line prints it
   */
  public record Criterion(String label, String key, String fluid, Op op, String bound) {
    public Criterion {
      Double.parseDouble(bound);
    }

    boolean holds(double value) {
      return op.holds(value, Double.parseDouble(bound));
    }
  }

  /** One criterion's outcome. */
  public record Result(String character, Criterion criterion, double value) {
    public boolean pass() {
      return criterion.holds(value);
    }

    /** The line as the bar prints it: {@code PASS  humanFlySwim mean_speed (10 s)   0.7684 >= 0.5}. */
    public String line() {
      return String.format(Locale.ROOT, "%-4s  %-52s %12.4f %s %s", pass() ? "PASS" : "FAIL",
          character + " " + criterion.label(), value, criterion.op().text(), criterion.bound());
    }
  }

  /** The fluids besides the default: density and drag at x0.8 and x1.2, alone and combined. */
  static final List<String> FLUIDS = List.of("--density 0.88", "--density 1.32", "--drag 0.56", "--drag 0.84",
      "--density 0.88 --drag 0.56", "--density 0.88 --drag 0.84", "--density 1.32 --drag 0.56",
      "--density 1.32 --drag 0.84");

  /** Every criterion, in the order the bar checks and prints them. */
  public static final List<Criterion> CRITERIA = criteria();

  private static final ObjectMapper JSON = new ObjectMapper();

  private HumanBar() {}

  private static List<Criterion> criteria() {
    List<Criterion> c = new ArrayList<>(List.of(
        new Criterion("mean_speed (10 s)", "mean_speed", "", Op.AT_LEAST, "0.5"),
        new Criterion("net_speed (final_x / 10 s)", "net_speed", "", Op.AT_LEAST, "0.5"),
        new Criterion("min_window_speed_2s", "min_window_speed_2s", "", Op.ABOVE, "0"),
        new Criterion("max_abs_angle_deviation (rad)", "max_abs_angle_deviation", "", Op.BELOW, "0.5"),
        new Criterion("max_depth (m)", "max_depth", "", Op.AT_MOST, "0.5")));
    for (String f : FLUIDS) {
      c.add(new Criterion("mean_speed " + f, "mean_speed", f, Op.AT_LEAST, "0.3"));
      c.add(new Criterion("net_speed " + f, "net_speed", f, Op.AT_LEAST, "0.3"));
    }
    return List.copyOf(c);
  }

  /** A replay: the evaluate --json object of {@code character}'s {@code params} under fluid options. */
  @FunctionalInterface
  public interface Replay {
    JsonNode evaluate(String character, Path params, String fluid) throws IOException;
  }

  /** Checks every criterion for one character, replaying each fluid once. */
  public static List<Result> check(String character, Path params, Replay replay) throws IOException {
    java.util.Map<String, JsonNode> byFluid = new java.util.HashMap<>();
    List<Result> results = new ArrayList<>();
    for (Criterion c : CRITERIA) {
      JsonNode json = byFluid.get(c.fluid());
      if (json == null) {
        json = replay.evaluate(character, params, c.fluid());
        byFluid.put(c.fluid(), json);
      }
      JsonNode v = json.get(c.key());
      if (v == null || !v.isNumber()) {
        throw new IOException(params + ": evaluate --json" + (c.fluid().isEmpty() ? "" : " " + c.fluid())
            + " gave no number '" + c.key() + "'");
      }
      results.add(new Result(character, c, v.asDouble()));
    }
    return results;
  }

  /**
   * The replay as swim-optimize's evaluate makes it, for {@value #SECONDS} s: the character with the default legacy
   * switches, the experiment the file's {@code # experiment:} line records (if the character has it, else the
   * default), that experiment's fluid with the fluid options over it, scored by the {@link Evaluator}; the object
   * evaluate --json prints ({@link EvaluationRecord}).
   */
  public static JsonNode evaluate(String character, Path params, String fluid) throws IOException {
    SettingValues given = new SettingValues();
    String[] words = fluid.isEmpty() ? new String[0] : fluid.split(" ");
    for (int k = 0; k + 1 < words.length; k += 2) {
      given.put(option(words[k]), Double.parseDouble(words[k + 1]));
    }
    CharacterSpec c = CharacterLibrary.locate().load(character,
        given.episode(FluidParams.water(), WorldSettings.defaults()).legacy());
    ParameterSet p = ParameterFile.read(params, c.layout());
    ExperimentSpec e = c.experiment(p.get("experiment").filter(n -> c.findExperiment(n).isPresent()).orElse(null));
    EpisodeSettings settings = given.episode(e.fluidOver(FluidParams.water()), e.world());
    EpisodeResult r = new Evaluator(c, e, settings).evaluate(p.toArray(), Double.parseDouble(SECONDS), List.of());
    return JSON.readTree(EvaluationRecord.of(c, e, params, settings, r, null).toJson());
  }

  /** The episode setting of a fluid option ({@code --density}). */
  private static Setting option(String name) {
    for (Setting s : Setting.values()) {
      if (s.group() == Setting.Group.EPISODE && s.option().equals(name)) {
        return s;
      }
    }
    throw new IllegalArgumentException("no fluid option " + name);
  }
}
