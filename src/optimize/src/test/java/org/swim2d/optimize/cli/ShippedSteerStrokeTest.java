package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import org.junit.jupiter.api.Test;

/**
 * A shipped steering stroke (params/turtle_steer.csv: the turtle's `steer` experiment, optimized on 4 courses drawn
 * from seed 1) swims courses it was never optimized on: two of the 20 courses of seed 1000 that docs/steering.md
 * measures, one that turns back at every waypoint and a dive-and-climb, every waypoint within 0.5 m by its limit,
 * at the default step and at half of it.
 */
class ShippedSteerStrokeTest {
  private static final ObjectMapper JSON = new ObjectMapper();

  private static JsonNode courses(String... extra) throws IOException {
    java.util.List<String> args = new java.util.ArrayList<>(java.util.List.of("courses", "turtle", "steer",
        Cli.root().resolve("params/turtle_steer.csv").toString(), "--seed", "1000", "--count", "2", "--json"));
    args.addAll(java.util.List.of(extra));
    Cli.Run r = Cli.run(args.toArray(new String[0]));
    assertEquals(0, r.status(), r.toString());
    return JSON.readTree(r.out());
  }

  @Test
  void theTurtlesSteerStrokeSwimsCoursesItNeverSaw() throws IOException {
    JsonNode j = courses();
    assertEquals(1, j.get("lookahead").asDouble(), 0, "the steer experiment's fixed gains, recorded in the file");
    assertEquals(2, j.get("lead").asDouble(), 0);
    int turnsBack = 0;
    for (JsonNode c : j.get("courses")) {
      assertTrue(c.get("name").asText().startsWith("random1000."), "not one of the training courses (seed 1)");
      JsonNode w = c.get("waypoints");
      for (int k = 1; k < w.size(); k++) {
        double before = w.get(k - 1).get(0).asDouble() - (k == 1 ? 0 : w.get(k - 2).get(0).asDouble());
        double leg = w.get(k).get(0).asDouble() - w.get(k - 1).get(0).asDouble();
        turnsBack += before * leg < 0 ? 1 : 0;
      }
      assertEquals(w.size(), c.get("in_time").asInt(), c.toString());
      assertTrue(c.get("all_in_time").asBoolean(), c.toString());
      assertFalse(c.get("blown_up").asBoolean());
      assertTrue(c.get("finished_at").asDouble() < c.get("limit").asDouble());
    }
    assertEquals(3, turnsBack, "random1000.1 turns back at each of its waypoints: the manoeuvre courses fail on");
    assertEquals(2, j.get("done").asInt());
  }

  @Test
  void andStillDoesAtHalfTheStep() throws IOException {
    JsonNode j = courses("--substeps", "32");
    assertEquals(2, j.get("done").asInt(), j.toString());
  }
}
