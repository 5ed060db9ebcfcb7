package org.swim2d.optimize.run;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.LinkedHashMap;
import java.util.Map;
import org.swim2d.control.PowerMeter;
import org.swim2d.control.StrokeMetrics;

/** The {@code stroke} object of evaluate --json, follow --json and eval.json (docs/formats.md), written and read. */
public final class StrokeJson {
  private StrokeJson() {}

  /**
   * The {@code stroke} object of evaluate --json and follow --json (docs/formats.md): the power per kg and the
   * kinematics with St, Re and Sw.
   */
  public static Map<String, Object> map(StrokeMetrics s) {
    Map<String, Object> m = new LinkedHashMap<>();
    m.put("mass", JsonValues.nullIfNaN(s.mass()));
    m.put("mean_power", JsonValues.nullIfNaN(s.meanPower()));
    m.put("peak_power", JsonValues.nullIfNaN(s.peakPower()));
    m.put("peak_window", PowerMeter.PEAK_WINDOW);
    m.put("frequency", JsonValues.nullIfNaN(s.frequency()));
    m.put("gait_frequency", JsonValues.nullIfNaN(s.gaitFrequency()));
    m.put("tail_frequency", JsonValues.nullIfNaN(s.tailFrequency()));
    m.put("tail_amplitude", JsonValues.nullIfNaN(s.tailAmplitude()));
    m.put("speed", JsonValues.nullIfNaN(s.speed()));
    m.put("body_length", JsonValues.nullIfNaN(s.bodyLength()));
    m.put("body_lengths_per_second", JsonValues.nullIfNaN(s.bodyLengthsPerSecond()));
    m.put("strouhal", JsonValues.nullIfNaN(s.strouhal()));
    m.put("viscosity", s.viscosity());
    m.put("reynolds", JsonValues.nullIfNaN(s.reynolds()));
    m.put("swimming_number", JsonValues.nullIfNaN(s.swimmingNumber()));
    return m;
  }

  /** A {@code stroke} object read back (its derived numbers recomputed); {@link StrokeMetrics#NONE} if absent. */
  static StrokeMetrics read(JsonNode n) {
    if (!n.hasNonNull("stroke")) {
      return StrokeMetrics.NONE;
    }
    JsonNode s = n.get("stroke");
    double nu = JsonValues.num(s, "viscosity");
    return new StrokeMetrics(JsonValues.num(s, "mass"), JsonValues.num(s, "mean_power"), JsonValues.num(s, "peak_power"), JsonValues.num(s, "gait_frequency"),
        JsonValues.num(s, "tail_frequency"), JsonValues.num(s, "tail_amplitude"), JsonValues.num(s, "speed"), JsonValues.num(s, "body_length"),
        Double.isNaN(nu) ? StrokeMetrics.NONE.viscosity() : nu);
  }
}
