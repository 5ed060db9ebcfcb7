package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.swim2d.control.load.CharacterLoader;
import org.swim2d.control.spec.CharacterSpec;

/**
 * The experiment kind "course": its episode is the path follower's, its waypoints are requirements ("reached
 * within its radius by its time limit") and its objective the finish; a small fish reaches a short course, the
 * search gives the same bits for 1 and 2 threads, and bad input is one line naming the file and field, exit 2.
 */
class CourseExperimentTest {
  private static final ObjectMapper JSON = new ObjectMapper();

  @TempDir Path tmp;

  private static String resource(String name) {
    return FollowCommandTest.resource(name);
  }

  @Test
  void theMinnowReachesBothWaypointsInTimeAndTheEpisodeEndsThere() throws IOException {
    Cli.Run r = Cli.run("evaluate", resource("minnowCourse.json"), resource("minnow_course.csv"), "--json");
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    // The follower's reach times of the shipped course's first two waypoints (FollowCommandTest): within steps
    // 613 and 967 of 1/60 s; the course ends at the second, so the episode is 967 steps.
    assertEquals(967, j.get("steps").asLong(), r.out());
    JsonNode followed = JSON.readTree(Cli.run("follow", resource("minnowCourse.json"), resource("minnow_course.csv"),
        "--json").out()).get("waypoints");
    double t1 = followed.get(0).get("reached_at").asDouble();
    double t2 = followed.get(1).get("reached_at").asDouble();
    FollowCommandTest.assertWithinStep(613, t1);
    FollowCommandTest.assertWithinStep(967, t2);
    assertTrue(j.get("success").asBoolean(), r.out());
    JsonNode req = j.get("requirements");
    assertEquals(List.of("waypoint1", "waypoint2"), List.copyOf(toList(req.fieldNames())), r.out());
    assertEquals((t1 - 12) / 12, req.get("waypoint1").get("g").asDouble(), 1e-12);
    assertEquals((t2 - 18) / 18, req.get("waypoint2").get("g").asDouble(), 1e-12);
    assertEquals("finish", j.get("objective").get("quantity").asText(), r.out());
    assertEquals(t2, j.get("objective").get("value").asDouble(), 1e-12);

    // The same stroke with 9 s for the dive: late, so the first requirement fails by the distance still missing
    // at 9 s (in radii), the second still holds.
    Cli.Run late = Cli.run("evaluate", resource("minnowCourse.json"), "late", resource("minnow_course.csv"),
        "--json");
    assertEquals(0, late.status(), late.toString());
    JsonNode l = JSON.readTree(late.out());
    assertFalse(l.get("success").asBoolean(), late.out());
    double g1 = l.get("requirements").get("waypoint1").get("g").asDouble();
    assertTrue(g1 > 0 && g1 < 4, "missed by less than 2 m at 9 s: g " + g1);
    assertEquals((t2 - 18) / 18, l.get("requirements").get("waypoint2").get("g").asDouble(), 1e-12);

    // follow replays the course's own path (no --path) with the character's steering gains.
    Cli.Run f = Cli.run("follow", resource("minnowCourse.json"), resource("minnow_course.csv"), "--json");
    assertEquals(0, f.status(), f.toString());
    JsonNode fj = JSON.readTree(f.out());
    assertEquals(t1, fj.get("waypoints").get(0).get("reached_at").asDouble(), 1e-12);
    assertEquals(t2, fj.get("finished_at").asDouble(), 1e-12);
    assertEquals(12, fj.get("waypoints").get(0).get("within").asDouble());
    assertTrue(fj.get("all_in_time").asBoolean());
  }

  private static List<String> toList(java.util.Iterator<String> it) {
    List<String> out = new java.util.ArrayList<>();
    it.forEachRemaining(out::add);
    return out;
  }

  /**
   * docs/steering.md's thrifty strokes (the least work within the same limits), in the world they were optimized in
   * (60 Hz, one physics step: {@code --substeps 1 --integration explicit}): every waypoint in time, the replay's work the optimizer's
   * recorded cost, a small fraction of the finish stroke's. At the converged default (docs/physics.md,
   * "Convergence") they miss a waypoint: they await re-optimization.
   */
  @ParameterizedTest(name = "{0}")
  @CsvSource({"tadpoleGaitCourse, 25", "eelCourse, 15", "fishGaitCourse, 400"})
  void theThriftyStrokesSwimTheCourseOnLittleWork(String id, double atMost) throws IOException {
    java.nio.file.Path params = java.nio.file.Path.of(Cli.params(id + "_thrifty.csv"));
    Cli.Run r = Cli.run("follow", id, "thrifty", params.toString(), "--substeps", "1", "--integration", "explicit", "--json");
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    assertEquals(3, j.get("reached").asInt(), r.out());
    Cli.Run converged = Cli.run("follow", id, "thrifty", params.toString(), "--json");
    assertFalse(JSON.readTree(converged.out()).get("all_in_time").asBoolean(), converged.out());
    assertTrue(j.get("all_in_time").asBoolean(), r.out());
    double cost = java.nio.file.Files.readAllLines(params).stream().filter(l -> l.startsWith("# cost: "))
        .mapToDouble(l -> Double.parseDouble(l.substring("# cost: ".length()))).findFirst().orElseThrow();
    assertEquals(cost, j.get("work").asDouble(), 1e-9 * cost, r.out());
    assertTrue(cost <= atMost, id + ": " + cost);
    // follow's stroke is evaluate's: the same episode to the last waypoint, within the course's power bounds
    JsonNode e = JSON.readTree(Cli.run("evaluate", id, "thrifty", params.toString(), "--substeps", "1", "--integration", "explicit", "--json")
        .out());
    assertEquals(e.get("stroke"), j.get("stroke"), r.out());
    assertEquals(e.get("requirements").get("power").get("value").asDouble(),
        j.get("stroke").get("mean_power").asDouble(), 0, r.out());
    assertTrue(e.get("requirements").get("power").get("holds").asBoolean()
        && e.get("requirements").get("peakPower").get("holds").asBoolean(), e.toString());
  }

  /**
   * docs/steering.md's table: the shipped course characters reach every waypoint in time, at these steps, in the
   * world their strokes were optimized in (60 Hz, one physics step: {@code --substeps 1 --integration explicit}).
   */
  @ParameterizedTest(name = "{0}")
  @CsvSource({"fishGaitCourse, 882, 1476, 2941", "humanFlyGaitCourse, 716, 1285, 2105"})
  void theShippedCourseCharactersSwimTheCourseOfTheTable(String id, int s1, int s2, int s3) throws IOException {
    Cli.Run r = Cli.run("follow", id, Cli.params(id + ".csv"), "--substeps", "1", "--integration", "explicit", "--json");
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    assertEquals(3, j.get("reached").asInt(), r.out());
    assertTrue(j.get("all_in_time").asBoolean(), r.out());
    int[] steps = {s1, s2, s3};
    for (int k = 0; k < 3; k++) {
      JsonNode w = j.get("waypoints").get(k);
      FollowCommandTest.assertWithinStep(steps[k], w.get("reached_at").asDouble());
      assertTrue(w.get("closest").asDouble() <= 0.5, r.out());
    }
    // Every waypoint in time; the finish strokes were optimized before the course had its power bounds (20 W/kg
    // mean, 100 W/kg peak: docs/authoring.md, "Plausible power"), which they break, and nothing else does.
    Cli.Run e = Cli.run("evaluate", id, Cli.params(id + ".csv"), "--substeps", "1", "--integration", "explicit", "--json");
    JsonNode ev = JSON.readTree(e.out());
    assertTrue(ev.get("requirements").get("waypoint3").get("holds").asBoolean(), e.out());
    java.util.List<String> unmet = new java.util.ArrayList<>();
    ev.get("requirements").fields().forEachRemaining(q -> {
      if (!q.getValue().get("holds").asBoolean()) {
        unmet.add(q.getKey());
      }
    });
    assertTrue(unmet.contains("power") && java.util.List.of("power", "peakPower").containsAll(unmet), id + ": " + unmet);
    assertTrue(ev.get("stroke").get("mean_power").asDouble() > 20, e.out());
  }

  /**
   * The tadpole's and the eel's shipped course strokes blow up in the world they were optimized in (60 Hz, one
   * physics step: {@code --substeps 1 --integration explicit}): their smallest body (the tadpole's fin, the eel's tail tip) turns at JBox2D's
   * rotation cap, pi/2 per step (docs/physics.md, "Blow-ups"); they are to be optimized again, and then go back into
   * the table above.
   */
  @ParameterizedTest(name = "{0}")
  @CsvSource({"tadpoleGaitCourse, 577", "eelCourse, 18"})
  void theTadpolesAndTheEelsCourseStrokesRideTheRotationCap(String id, int steps) throws IOException {
    Cli.Run r = Cli.run("follow", id, Cli.params(id + ".csv"), "--substeps", "1", "--integration", "explicit", "--json");
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    assertTrue(j.get("blown_up").asBoolean(), r.out());
    assertEquals("cap", j.get("blow_up").asText(), r.out());
    assertEquals(steps, j.get("steps").asInt(), r.out());
    assertTrue(j.get("reached").asInt() < 3, r.out());
    Cli.Run e = Cli.run("evaluate", id, Cli.params(id + ".csv"), "--substeps", "1", "--integration", "explicit", "--json");
    JsonNode ej = JSON.readTree(e.out());
    assertEquals("cap", ej.get("blow_up").asText(), e.out());
    assertTrue(!ej.get("success").asBoolean(), e.out());
  }

  @Test
  void theWorkObjectiveIsTheWorkOfTheCourseUpToTheFinish() throws IOException {
    Cli.Run r = Cli.run("evaluate", resource("minnowCourse.json"), "work", resource("minnow_course.csv"), "--json");
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    Cli.Run f = Cli.run("follow", resource("minnowCourse.json"), "work", resource("minnow_course.csv"), "--json");
    JsonNode fj = JSON.readTree(f.out());
    assertEquals("work", j.get("objective").get("quantity").asText());
    assertEquals(fj.get("work").asDouble(), j.get("objective").get("value").asDouble(),
        1e-9 * fj.get("work").asDouble(), "the course's work, measured to its end");
    assertTrue(fj.get("work").asDouble() > 0);
  }

  @Test
  void aCourseWithItsSteeringGainsAsSlotsRepeatsBitForBitForAnyThreadCount() throws Exception {
    Path a = tmp.resolve("a");
    Path b = tmp.resolve("b");
    for (Object[] run : new Object[][] {{a, "1"}, {b, "2"}}) {
      Cli.Run r = Cli.run(resource("minnowSteered.json"), "--seed", "3", "--quiet", "--threads", (String) run[1],
          "--out", run[0].toString());
      assertEquals(0, r.status(), r.toString());
    }
    String params = Files.readString(a.resolve("params.csv"));
    assertTrue(params.contains("steering.lookahead") && params.contains("steering.lead"), params);
    assertArrayEquals(Files.readAllBytes(a.resolve("params.csv")), Files.readAllBytes(b.resolve("params.csv")));
    assertArrayEquals(Files.readAllBytes(a.resolve("history.csv")), Files.readAllBytes(b.resolve("history.csv")));
    // run.json records the course: the path file, the SHA-256 of its bytes and the time limits the course used.
    JsonNode path = new ObjectMapper().readTree(a.resolve("run.json").toFile()).get("subject").get("options")
        .get("experiment").get("path");
    Path dive = Path.of(resource("dive.json")).toAbsolutePath().normalize();
    assertEquals(dive.toString(), path.get("file").asText(), path.toString());
    assertEquals(java.util.HexFormat.of().formatHex(java.security.MessageDigest.getInstance("SHA-256")
        .digest(Files.readAllBytes(dive))), path.get("sha256").asText());
    assertEquals(List.of(3.0, 4.0), List.of(path.get("waypoints").get(0).get("within").asDouble(),
        path.get("waypoints").get(1).get("within").asDouble()), "the experiment's limits, not the file's");
  }

  @Test
  void listNamesACoursesPathAndLimits() {
    Cli.Run r = Cli.run("list");
    assertTrue(r.out().contains("path course.json (3 waypoints, within 19, 37, 70 s)"), r.out());
  }

  /** A good course character in {@code tmp} with the first {@code from} replaced by {@code to}. */
  private Path course(String from, String to) throws IOException {
    Files.copy(Path.of(resource("minnow.json")), tmp.resolve("minnow.json"));
    Files.writeString(tmp.resolve("p.json"), "{\"waypoints\": [{\"x\": 2, \"depth\": 1}, {\"x\": 4, \"depth\": 0}]}");
    Files.writeString(tmp.resolve("nan.json"), "{\"waypoints\": [{\"x\": NaN, \"depth\": 1}]}");
    String good = "{\"id\": \"c\", \"base\": \"minnow.json\", \"steering\": {\"lookahead\": 1},\n"
        + " \"experiments\": [{\"name\": \"default\", \"path\": \"p.json\", \"within\": [5, 9]}]}";
    assertTrue(good.contains(from), from);
    Path f = tmp.resolve("c.json");
    Files.writeString(f, good.replaceFirst(Pattern.quote(from), to));
    return f;
  }

  @Test
  void aCoursesPathFileIsPartOfTheCharactersContentHash() throws IOException {
    Path f = course("\"p.json\"", "\"p.json\"");
    CharacterSpec before = CharacterLoader.load(f);
    assertTrue(before.files().contains(tmp.resolve("p.json")), before.files().toString());
    Files.writeString(tmp.resolve("p.json"), "{\"waypoints\": [{\"x\": 3, \"depth\": 1}, {\"x\": 4, \"depth\": 0}]}");
    assertNotEquals(before.contentHash(), CharacterLoader.load(f).contentHash(),
        "a resumed run whose course changed is refused as for any changed file");
  }

  @ParameterizedTest(name = "{2}")
  @CsvSource(delimiter = '|', value = {
    "\"p.json\"|\"q.json\"|c.json: experiments[0].path: path file %s/q.json does not exist",
    "\"p.json\"|3|c.json: experiments[0].path: must be a path file's name relative to this file (\"../paths/course.json\")",
    "\"p.json\"|\"nan.json\"|nan.json: waypoints[0].x: must be finite, was NaN",
    "[5, 9]|[5]|c.json: experiments[0].within: must give one time limit per waypoint (2), gave 1",
    "[5, 9]|[5, 4]|c.json: experiments[0].within[1]: must not be earlier than the waypoint before's 5.0 s, was 4.0",
    "[5, 9]|[0, 9]|c.json: experiments[0].within[0]: must be > 0 (s), was 0.0",
    "[5, 9]|[5, 9], \"seconds\": 8|c.json: experiments[0].within[1]: waypoint 2's time limit 9.0 s is after the episode's end (seconds 8.0)",
    "\"within\": [5, 9]|\"weights\": {\"speed\": 1}|c.json: experiments[0].weights: an experiment with requirements or an objective has no eq.-9 weights; give one or the other",
    "\"within\": [5, 9]|\"within\": [5, 9], \"objective\": {\"minimize\": \"finsh\"}|c.json: experiments[0].objective.minimize: unknown quantity 'finsh' (known: depth, distance, energy, finish, peakPower, pitch, pitchRate, power, reach, speed, work)",
    "{\"lookahead\": 1}|{\"lead\": 4}|c.json: steering.lead: must be in (0, pi] (rad), was 4.0",
    "{\"lookahead\": 1}|{\"lookahead\": {\"bounds\": [2, 1]}}|c.json: steering.lookahead.bounds: must be [lo, hi] with 0 < lo <= hi, was [2.0, 1.0]",
    "{\"lookahead\": 1}|{\"lookahed\": 1}|c.json: steering.lookahed: unknown field (allowed: lead, lookahead)",
  })
  void badCoursesAreOneLineStatusTwo(String from, String to, String message) throws IOException {
    Path f = course(from, to);
    Path out = tmp.resolve("out");
    Cli.Run r = Cli.run(f.toString(), "--out", out.toString(), "--iterations", "1");
    assertEquals(2, r.status(), r.toString());
    assertEquals("swim-optimize: " + String.format(message, tmp) + "\n", r.err());
    assertFalse(Files.exists(out), "nothing written");
  }
}
