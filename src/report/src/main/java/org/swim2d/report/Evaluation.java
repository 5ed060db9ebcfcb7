package org.swim2d.report;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Path;

/**
 * The numbers of one {@code swim-optimize evaluate --json} object that the report uses (keys in
 * docs/formats.md); a {@code null} statistic becomes NaN.
 *
 * @param cost the experiment's cost
 * @param meanSpeed mean forward speed of the root over the episode, m/s
 * @param finalX displacement of the root, m
 * @param energy sum over steps and joints of abs(tau), N·m
 * @param finalAngle root angle at the end, rad, not wrapped
 * @param maxAngleDeviation max abs(theta - theta_0) over the episode, unwrapped, rad
 * @param blownUp the simulation became non-finite
 */
public record Evaluation(double cost, double meanSpeed, double finalX, double energy, double finalAngle,
    double maxAngleDeviation, boolean blownUp) {
  private static final ObjectMapper JSON = new ObjectMapper();

  /** Reads an evaluate --json file. */
  public static Evaluation read(Path file) throws IOException {
    return parse(JSON.readTree(file.toFile()), file.toString());
  }

  /** Parses one evaluate --json object; {@code where} names it in errors. */
  public static Evaluation parse(JsonNode n, String where) {
    if (n == null || !n.has("cost")) {
      throw new IllegalArgumentException(where + ": not an evaluate --json object (no 'cost')");
    }
    return new Evaluation(num(n, "cost"), num(n, "mean_speed"), num(n, "final_x"), num(n, "energy"),
        num(n, "final_angle"), num(n, "max_abs_angle_deviation"), n.path("blown_up").asBoolean(false));
  }

  private static double num(JsonNode n, String key) {
    JsonNode v = n.get(key);
    return v == null || v.isNull() ? Double.NaN : v.asDouble();
  }
}
