package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code follow}: a small fish whose gait was optimized with the follower swims the shipped course (down to 3 m,
 * up 8 m on, back past the start), the same to the bit every time; the JSON keys; bad input is one line, exit 2.
 */
class FollowCommandTest {
  private static final ObjectMapper JSON = new ObjectMapper();
  /** The gains the minnow's stroke was optimized with, which its parameter file records. */
  private static final String[] GAINS = {"--lookahead", "0.5989452038120859", "--lead", "1.6513029220018811"};

  @TempDir Path tmp;

  static String resource(String name) {
    return Cli.root().resolve("src/optimize/src/test/resources/steer").resolve(name).toString();
  }

  static String course() {
    return Cli.root().resolve("paths/course.json").toString();
  }

  private static String[] follow(String... extra) {
    List<String> a = new java.util.ArrayList<>(List.of("follow", resource("minnow.json"),
        resource("minnow_course.csv"), "--path", course()));
    a.addAll(List.of(extra));
    return a.toArray(new String[0]);
  }

  @Test
  void theMinnowSwimsTheShippedCourseWithinHalfAMetreOfEveryWaypoint() throws IOException {
    Cli.Run r = Cli.run(follow("--json"));
    assertEquals(0, r.status(), r.toString());
    assertEquals("", r.err());
    JsonNode j = JSON.readTree(r.out());
    assertEquals(3, j.get("reached").asInt(), r.out());
    assertTrue(j.get("all_in_time").asBoolean());
    JsonNode w = j.get("waypoints");
    // Reached within the steps of 1/60 s that entered each circle (the time interpolated inside the step): the
    // dive in step 613, the climb in step 967, back past the start in step 1935.
    assertWithinStep(613, w.get(0).get("reached_at").asDouble());
    assertWithinStep(967, w.get(1).get("reached_at").asDouble());
    assertWithinStep(1935, w.get(2).get("reached_at").asDouble());
    assertEquals(j.get("finished_at").asDouble(), w.get(2).get("reached_at").asDouble(), 0);
    assertEquals(1935, j.get("steps").asLong(), "the episode ends at the last waypoint");
    for (JsonNode p : w) {
      assertTrue(p.get("closest").asDouble() <= 0.5, "within the 0.5 m radius: " + p);
      assertTrue(p.get("cross_track_max").asDouble() < 0.6, "close to the leg all the way: " + p);
      assertTrue(p.get("cross_track_rms").asDouble() <= p.get("cross_track_max").asDouble());
    }
    assertTrue(j.get("final_x").asDouble() < -0.5 + 0.01, "past the start, going back");
    assertTrue(j.get("energy").asDouble() > 0 && j.get("work").asDouble() > 0);
    for (String k : List.of("character", "experiment", "params", "path", "lookahead", "lead", "reached",
        "waypoint_count", "all_in_time", "finished_at", "waypoints", "seconds", "steps", "blown_up", "final_x",
        "final_depth", "energy", "work", "legacy", "fluid", "hz")) {
      assertTrue(j.has(k), "key " + k);
    }
    for (String k : List.of("x", "depth", "radius", "within", "speed", "reached_at", "in_time", "closest",
        "cross_track_max", "cross_track_rms", "leg_speed")) {
      assertTrue(w.get(0).has(k), "waypoint key " + k);
    }
    assertEquals(0.5989452038120859, j.get("lookahead").asDouble(), 0, "the file's gains");
    assertEquals(1.6513029220018811, j.get("lead").asDouble(), 0);
    // Options override them.
    JsonNode other = JSON.readTree(Cli.run(follow("--json", "--lookahead", "2", "--lead", "0.25")).out());
    assertEquals(2, other.get("lookahead").asDouble(), 0);
    assertTrue(!other.get("finished_at").isNumber() || other.get("finished_at").asDouble() != 32.25);
    // The same run again gives the same bits.
    assertEquals(r.out(), Cli.run(follow("--json")).out());
  }

  @Test
  void theTableSaysWhenEachWaypointWasReached() {
    Cli.Run r = Cli.run(follow());
    assertEquals(0, r.status(), r.toString());
    assertTrue(r.out().contains("3 of 3 waypoints reached by 32.24"), r.out());
    assertTrue(r.out().contains("10.2163 s"), r.out());
  }

  @Test
  void aTimeLimitMissedOrAShortEpisodeIsReported() throws IOException {
    Path p = tmp.resolve("tight.json");
    Files.writeString(p, "{\"waypoints\": [{\"x\": 4, \"depth\": 3, \"within\": 5}, {\"x\": 8, \"depth\": 0.5}, "
        + "{\"x\": -1, \"depth\": 0.5}]}");
    Cli.Run r = Cli.run("follow", resource("minnow.json"), resource("minnow_course.csv"), "--path", p.toString(),
        "--seconds", "12", "--json", GAINS[0], GAINS[1], GAINS[2], GAINS[3]);
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    assertEquals(1, j.get("reached").asInt());
    assertTrue(!j.get("all_in_time").asBoolean());
    assertTrue(!j.get("waypoints").get(0).get("in_time").asBoolean(), "reached at 10.2 s, after its 5 s");
    assertTrue(j.get("waypoints").get(1).get("reached_at").isNull());
    assertEquals(720, j.get("steps").asLong());
    JsonNode late = j.get("waypoints").get(0);
    JsonNode steered = j.get("waypoints").get(1);
    JsonNode never = j.get("waypoints").get(2);
    assertEquals("reached late", late.get("status").asText());
    assertEquals("not reached", steered.get("status").asText());
    assertTrue(steered.get("closest").asDouble() > 0.5, "steered to, measured, outside its radius: " + steered);
    assertTrue(steered.get("cross_track_max").asDouble() > 0, steered.toString());
    // Never steered to: nothing measured, so null with the reason, not a closest of Infinity and a perfect 0.
    assertEquals("never steered to", never.get("status").asText());
    for (String k : List.of("reached_at", "closest", "cross_track_max", "cross_track_rms", "leg_speed")) {
      assertTrue(never.get(k).isNull(), k + ": " + never);
    }
    Cli.Run table = Cli.run("follow", resource("minnow.json"), resource("minnow_course.csv"), "--path",
        p.toString(), "--seconds", "12", GAINS[0], GAINS[1], GAINS[2], GAINS[3]);
    assertTrue(table.out().contains("never steered to"), table.out());
    assertTrue(!table.out().contains("Infinity"), table.out());
  }

  @Test
  void badInputIsOneLineAndExitTwo() throws IOException {
    Path noWaypoints = tmp.resolve("empty.json");
    Files.writeString(noWaypoints, "{\"waypoints\": []}");
    Path nan = tmp.resolve("nan.json");
    Files.writeString(nan, "{\"waypoints\": [{\"x\": 1, \"depth\": NaN}]}");
    Path unknown = tmp.resolve("unknown.json");
    Files.writeString(unknown, "{\"waypoints\": [{\"x\": 1, \"depth\": 1, \"speeed\": 1}]}");
    Path radius = tmp.resolve("radius.json");
    Files.writeString(radius, "{\"radius\": -1, \"waypoints\": [{\"x\": 1, \"depth\": 1}]}");
    String minnow = resource("minnow.json");
    String params = resource("minnow_course.csv");
    List<List<String>> cases = List.of(
        List.of("follow", minnow, params, "--path", noWaypoints.toString()),
        List.of("follow", minnow, params, "--path", nan.toString()),
        List.of("follow", minnow, params, "--path", unknown.toString()),
        List.of("follow", minnow, params, "--path", radius.toString()),
        List.of("follow", minnow, params, "--path", tmp.resolve("missing.json").toString()),
        List.of("follow", minnow, params, "--path", course(), "--lookahead", "0"),
        List.of("follow", minnow, params, "--path", course(), "--lead", "4"),
        List.of("follow", minnow, params, "--path", course(), "--seconds", "-1"),
        List.of("follow", minnow, params),
        List.of("follow", "tadpole", Cli.params("tadpole.csv"), "--path", course()));
    List<String> expected = List.of(
        "swim-optimize: empty.json: waypoints: needs at least one waypoint",
        "swim-optimize: nan.json: waypoints[0].depth: must be finite, was NaN",
        "swim-optimize: unknown.json: waypoints[0].speeed: unknown field (allowed: depth, radius, speed, within, x)",
        "swim-optimize: radius.json: radius: must be > 0, was -1.0",
        "swim-optimize: " + tmp.resolve("missing.json") + ": file not found",
        "swim-optimize: --lookahead must be > 0, was 0",
        "swim-optimize: --lead must be in (0, pi], was 4",
        "swim-optimize: --seconds must be in (0, 86400], was -1",
        "swim-optimize: --path: needed: experiment default of minnow is not a course (no \"path\")",
        "swim-optimize: tadpole: has no balance layer to steer (a gait with balance gains, docs/steering.md); "
            + "the paper's controllers always hold the start attitude");
    assertBadInput(cases, expected);
  }

  /** {@code t} lies in step {@code step} of 1/60 s: after the step before it ended, at most when it ended. */
  static void assertWithinStep(int step, double t) {
    assertTrue(t > (step - 1) / 60.0 && t <= step / 60.0, t + " s is not in step " + step);
  }

  /** The tadpole's four manoeuvre strokes, as {@code --strokes} takes them, with {@code turn} replaced. */
  private static String strokes(String turn) {
    String id = "tadpoleGaitManoeuvres";
    return "cruise=" + Cli.params(id + "_cruise.csv") + ",climb=" + Cli.params(id + "_climb.csv") + ",dive="
        + Cli.params(id + "_dive.csv") + ",turn=" + turn;
  }

  @Test
  void switchedStrokesTakeTheTadpoleToTheFirstWaypointOfTheLevelCourse() throws IOException {
    String level = Cli.root().resolve("paths/level.json").toString();
    String[] args = {"follow", "tadpoleGaitManoeuvres", "--strokes",
        strokes(Cli.params("tadpoleGaitManoeuvres_turn.csv")), "--path", level, "--seconds", "30", "--substeps", "1", "--integration", "explicit",
        "--json"}; // the world the strokes were optimized in
    Cli.Run r = Cli.run(args);
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    assertEquals(1, j.get("reached").asInt(), r.out());
    JsonNode w = j.get("waypoints").get(0);
    // 6 m on at 0.5 m deep, weaving between climb and dive: within the step of 1727
    assertEquals(28.776315, w.get("reached_at").asDouble(), 1e-6, r.out());
    assertTrue(w.get("closest").asDouble() <= 0.5);
    assertTrue(w.get("cross_track_max").asDouble() < 0.5, "close to the leg: " + w);
    assertEquals(16, j.get("switches").asInt());
    assertEquals(330 / 60.0, j.get("seconds_in").get("cruise").asDouble(), 1e-9);
    assertEquals(672 / 60.0, j.get("seconds_in").get("climb").asDouble(), 1e-9);
    assertEquals(798 / 60.0, j.get("seconds_in").get("dive").asDouble(), 1e-9);
    assertEquals(0, j.get("seconds_in").get("turn").asDouble(), 0, "never more than 1.2 rad off");
    assertEquals(1800, j.get("steps").asLong());
    assertEquals(r.out(), Cli.run(args).out(), "the same to the bit");
    // the cruise stroke steered by set-points (lead 0.5) instead of held: there a little sooner
    String[] steered = java.util.Arrays.copyOf(args, args.length + 1);
    steered[args.length] = "--steer-cruise";
    JsonNode k = JSON.readTree(Cli.run(steered).out());
    assertTrue(k.get("steer_cruise").asBoolean());
    assertEquals(28.196804, k.get("waypoints").get(0).get("reached_at").asDouble(), 1e-6, k.toString());
    assertEquals(255 / 60.0, k.get("seconds_in").get("cruise").asDouble(), 1e-9);
  }

  @Test
  void badStrokesAreOneLineAndExitTwo() throws IOException {
    String level = Cli.root().resolve("paths/level.json").toString();
    String good = Cli.params("tadpoleGaitManoeuvres_turn.csv");
    Path shortFile = tmp.resolve("short.csv");
    Files.writeString(shortFile, "0.05,\n".repeat(33));
    List<List<String>> cases = List.of(
        List.of("follow", "tadpoleGaitManoeuvres", "--strokes", strokes(good) + ",glide=" + good, "--path", level),
        List.of("follow", "tadpoleGaitManoeuvres", "--strokes", "cruise=" + good + ",climb=" + good, "--path", level),
        List.of("follow", "tadpoleGaitManoeuvres", "--strokes", strokes(tmp.resolve("missing.csv").toString()),
            "--path", level),
        List.of("follow", "tadpoleGaitManoeuvres", "--strokes", strokes(shortFile.toString()), "--path", level),
        List.of("follow", "tadpoleGaitManoeuvres", "--strokes", strokes(good), "--thresholds", "1.2,0.2",
            "--path", level),
        List.of("follow", "tadpoleGaitManoeuvres", good, "--steer-cruise", "--path", level));
    List<String> expected = List.of(
        "swim-optimize: --strokes: unknown stroke 'glide' (known: cruise, climb, dive, turn)",
        "swim-optimize: --strokes: no dive stroke (needs cruise, climb, dive, turn)",
        "swim-optimize: " + tmp.resolve("missing.csv") + ": file not found",
        "swim-optimize: " + shortFile + ": expected 34 values, got 33",
        "swim-optimize: --thresholds must be E1,E2 with 0 <= E1 < E2 <= pi (rad), was 1.2,0.2",
        "swim-optimize: --steer-cruise: only with --strokes");
    assertBadInput(cases, expected);
  }

  /** Each case exits 2 with its one line on stderr, nothing on stdout, and writes nothing into tmp. */
  private void assertBadInput(List<List<String>> cases, List<String> expected) throws IOException {
    try (var files = Files.list(tmp)) {
      long before = files.count();
      for (int i = 0; i < cases.size(); i++) {
        Cli.Run r = Cli.run(cases.get(i).toArray(new String[0]));
        assertEquals(2, r.status(), r.toString());
        assertEquals("", r.out(), "nothing on stdout");
        assertEquals(expected.get(i), r.err().strip(), r.toString());
        assertEquals(1, r.err().lines().count());
      }
      try (var after = Files.list(tmp)) {
        assertEquals(before, after.count(), "nothing written");
      }
    }
  }
}
