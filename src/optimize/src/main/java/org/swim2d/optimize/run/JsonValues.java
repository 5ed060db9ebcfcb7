package org.swim2d.optimize.run;

import com.fasterxml.jackson.databind.JsonNode;

/**
 * The values of an evaluate --json object as its readers take them: a statistic that is undefined is NaN in the
 * record and null in the file, and a key an older version did not write reads as NaN or null.
 */
final class JsonValues {
  private JsonValues() {}

  static JsonNode field(JsonNode n, String key) {
    JsonNode v = n.get(key);
    if (v == null || v.isNull()) {
      throw new IllegalArgumentException("no '" + key + "'");
    }
    return v;
  }

  /** A text, null if absent. */
  static String text(JsonNode n, String key) {
    JsonNode v = n.get(key);
    return v == null || v.isNull() ? null : v.asText();
  }

  /** A number, NaN if absent or null (a key an older version did not write); IllegalArgumentException if not one. */
  static double num(JsonNode n, String key) {
    JsonNode v = n.get(key);
    return v == null || v.isNull() ? Double.NaN : number(v, key);
  }

  static double number(JsonNode v, String key) {
    if (!v.isNumber()) {
      throw new IllegalArgumentException("'" + key + "' is not a number: " + v);
    }
    return v.asDouble();
  }

  static Object nullIfNaN(double v) {
    return Double.isNaN(v) ? null : v;
  }
}
