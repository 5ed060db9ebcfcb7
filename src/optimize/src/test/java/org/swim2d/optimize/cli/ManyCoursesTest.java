package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.load.CharacterLoader;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.ParameterFile;

/**
 * Courses over many paths: each path is one episode whose requirements are the path's own; the same bits for any
 * thread count; {@code courses} draws and swims random courses; a stroke that records no steering gains is refused;
 * pushes and currents change the course and bad ones are one line.
 */
class ManyCoursesTest {
  private static final ObjectMapper JSON = new ObjectMapper();

  @TempDir Path tmp;

  private static String resource(String name) {
    return FollowCommandTest.resource(name);
  }

  /** The minnow with its course gains and an experiment {@code experiment} in {@code tmp}. */
  private Path minnow(String experiment) throws IOException {
    Files.copy(Path.of(resource("minnow.json")), tmp.resolve("minnow.json"));
    Files.copy(Path.of(resource("dive.json")), tmp.resolve("dive.json"));
    Files.copy(Cli.root().resolve("paths/zig.json"), tmp.resolve("zig.json"));
    Path f = tmp.resolve("many.json");
    Files.writeString(f, "{\"id\": \"many\", \"base\": \"minnow.json\", \"steering\": {\"lookahead\": "
        + "0.5989452038120859, \"lead\": 1.6513029220018811}, \"experiments\": [" + experiment + "]}");
    return f;
  }

  @Test
  void eachPathIsOneEpisodeWithItsOwnRequirements() throws IOException {
    Path f = minnow("{\"name\": \"default\", \"paths\": [\"dive.json\", \"zig.json\"], \"within\": {\"speed\": "
        + "0.5, \"slack\": 1.5}}");
    CharacterSpec c = CharacterLoader.load(f);
    ExperimentSpec e = c.experiment(null);
    double[] x = ParameterFile.read(Path.of(resource("minnow_course.csv")), c.layout()).toArray();
    EpisodeResult many = new Evaluator(c, e, EpisodeSettings.defaults()).evaluate(x);
    assertEquals(List.of("dive.waypoint1", "dive.waypoint2", "zig.waypoint1", "zig.waypoint2", "zig.waypoint3"),
        many.goals().names());
    double[] g = many.constraints();
    double finish = 0;
    int k = 0;
    for (PathSpec p : e.paths()) {
      EpisodeResult one = new Evaluator(c, e.withPath(p), EpisodeSettings.defaults()).evaluate(x);
      for (double gi : one.constraints()) {
        assertEquals(gi, g[k++], 0, "path " + p.name() + ": the same bits as its own course");
      }
      finish += one.goals().objective().value();
    }
    // The minnow swims both (dive: 4 m ahead 3 m down, then 8 m on; zig: three legs of 3 m), each in time.
    assertTrue(many.goals().success(), many.goals().toString());
    assertEquals(finish / 2, many.goals().objective().value(), 1e-12, "the objective: the mean finish");
    assertTrue(finish / 2 > 5 && finish / 2 < 30, "mean finish " + finish / 2);
  }

  @Test
  void aRandomCourseRunRepeatsBitForBitForAnyThreadCount() throws IOException {
    Path f = minnow("{\"name\": \"default\", \"randomPaths\": {\"seed\": 4, \"count\": 3}, \"within\": "
        + "{\"speed\": 0.5}, \"population\": 6, \"search\": {\"maxEvaluations\": 12}}");
    Path a = tmp.resolve("a");
    Path b = tmp.resolve("b");
    for (Object[] run : new Object[][] {{a, "1"}, {b, "2"}}) {
      Cli.Run r = Cli.run(f.toString(), "--seed", "3", "--quiet", "--threads", (String) run[1], "--out",
          run[0].toString());
      assertEquals(0, r.status(), r.toString());
    }
    assertArrayEquals(Files.readAllBytes(a.resolve("params.csv")), Files.readAllBytes(b.resolve("params.csv")));
    assertArrayEquals(Files.readAllBytes(a.resolve("history.csv")), Files.readAllBytes(b.resolve("history.csv")));
    JsonNode x = JSON.readTree(a.resolve("run.json").toFile()).get("subject").get("options").get("experiment");
    assertEquals(3, x.get("paths").size(), x.toString());
    assertEquals("random seed 4, course 2", x.get("paths").get(1).get("file").asText());
    assertEquals(4, x.get("randomPaths").get("seed").asLong());
    assertEquals(0.5, x.get("within").get("speed").asDouble(), 0);
  }

  @Test
  void coursesSwimsRandomCoursesTheSameEveryTime() throws IOException {
    Path f = minnow("{\"name\": \"default\", \"seconds\": 5}");
    String[] args = {"courses", f.toString(), resource("minnow_course.csv"), "--seed", "11", "--count", "4",
        "--speed", "0.5", "--json"};
    Cli.Run r = Cli.run(args);
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    assertEquals(4, j.get("courses").size());
    assertEquals("random11.1", j.get("courses").get(0).get("name").asText());
    long done = 0;
    for (JsonNode c : j.get("courses")) {
      assertTrue(c.get("reached").asInt() <= c.get("waypoints").size());
      assertTrue(c.get("work").asDouble() > 0);
      assertTrue(c.get("power").asDouble() > 0 && c.get("peak_power").asDouble() >= c.get("power").asDouble(),
          c.toString());
      assertTrue(c.get("within_power_bounds").isNull(), "the experiment has no power bounds");
      done += c.get("all_in_time").asBoolean() ? 1 : 0;
    }
    assertEquals(done, j.get("done").asLong());
    assertTrue(j.get("power_bounds").isNull() && j.get("done_within_power_bounds").isNull());
    assertEquals(r.out(), Cli.run(args).out(), "the same courses, the same bits");
    Cli.Run md = Cli.run("courses", f.toString(), resource("minnow_course.csv"), "--seed", "11", "--count", "4",
        "--speed", "0.5", "--markdown");
    assertTrue(md.out().startsWith("| many | minnow_course.csv | 1.5 x at 0.5 m/s | " + done + " of 4 | "),
        md.out());
  }

  @Test
  void coursesSaysWhichCoursesKeptTheExperimentsPowerBounds() throws IOException {
    // Four courses under a bound no course breaks, then under one that the minnow's stroke keeps on some courses
    // only: between the lowest and the highest mean power it swims them at (both experiments of requirements, so
    // both in the same default world).
    String[] args = {"courses", minnow("{\"name\": \"default\", \"seconds\": 5, \"requirements\": {\"power\": "
        + "{\"atMost\": 1e6}}}").toString(), resource("minnow_course.csv"), "--seed", "11", "--count", "4",
        "--speed", "0.5", "--json"};
    JsonNode free = JSON.readTree(Cli.run(args).out());
    assertEquals(free.get("done").asLong(), free.get("done_within_power_bounds").asLong(), free.toString());
    List<Double> power = new java.util.ArrayList<>();
    free.get("courses").forEach(c -> power.add(c.get("power").asDouble()));
    double bound = (java.util.Collections.min(power) + java.util.Collections.max(power)) / 2;
    Files.delete(tmp.resolve("many.json"));
    Files.delete(tmp.resolve("minnow.json"));
    Files.delete(tmp.resolve("dive.json"));
    Files.delete(tmp.resolve("zig.json"));
    Path f = minnow("{\"name\": \"default\", \"seconds\": 5, \"requirements\": {\"power\": {\"atMost\": "
        + bound + "}}}");
    args[1] = f.toString();
    Cli.Run r = Cli.run(args);
    assertEquals(0, r.status(), r.toString());
    JsonNode j = JSON.readTree(r.out());
    assertEquals(bound, j.get("power_bounds").get("power").asDouble(), 0);
    assertTrue(j.get("power_bounds").get("peakPower").isNull(), "no peak bound: null, not infinity");
    long within = 0;
    for (int k = 0; k < 4; k++) {
      JsonNode c = j.get("courses").get(k);
      assertEquals(power.get(k), c.get("power").asDouble(), 0, "the bounds change no course");
      assertEquals(power.get(k) <= bound, c.get("within_power_bounds").asBoolean(), c.toString());
      within += c.get("all_in_time").asBoolean() && power.get(k) <= bound ? 1 : 0;
    }
    assertTrue(power.stream().anyMatch(p -> p > bound) && power.stream().anyMatch(p -> p <= bound), "" + power);
    assertEquals(within, j.get("done_within_power_bounds").asLong());
    Cli.Run table = Cli.run(java.util.Arrays.copyOf(args, args.length - 1));
    assertTrue(table.out().contains(j.get("done").asLong() + " of 4 courses with every waypoint in time, " + within
        + " of them within the experiment's power bounds (power <= "), table.out());
  }

  @Test
  void coursesTakesGainsOverTheFilesAndSteersAStraightStrokeWithThem() throws IOException {
    String[] args = {"courses", resource("minnow.json"), resource("minnow_course.csv"), "--seed", "11", "--count",
        "2", "--speed", "0.5", "--json"};
    JsonNode recorded = JSON.readTree(Cli.run(args).out());
    List<String> given = new java.util.ArrayList<>(List.of(args));
    given.addAll(List.of("--lookahead", "2", "--lead", "0.5"));
    JsonNode j = JSON.readTree(Cli.run(given.toArray(new String[0])).out());
    assertEquals(2, j.get("lookahead").asDouble(), 0);
    assertEquals(0.5, j.get("lead").asDouble(), 0);
    assertNotEquals(recorded.get("lead").asDouble(), j.get("lead").asDouble());
    assertNotEquals(recorded.get("courses").get(0).get("work").asDouble(),
        j.get("courses").get(0).get("work").asDouble(), "other gains, another course as swum");
    Path straight = tmp.resolve("straight.csv");
    Files.writeString(straight, Files.readString(Path.of(resource("minnow_course.csv")))
        .replaceAll("(?m)^# (lookahead|lead):.*\\n", ""));
    Cli.Run r = Cli.run("courses", resource("minnow.json"), straight.toString(), "--seed", "11", "--count", "1",
        "--speed", "0.5", "--lookahead", "1", "--lead", "2", "--json");
    assertEquals(0, r.status(), "gains given: a file that records none is steered with them: " + r);
    assertEquals(2, JSON.readTree(r.out()).get("lead").asDouble(), 0);
  }

  @Test
  void aPushOrACurrentChangesTheCourse() throws IOException {
    String[] base = {"follow", resource("minnow.json"), resource("minnow_course.csv"), "--path",
        FollowCommandTest.course(), "--json"};
    JsonNode still = JSON.readTree(Cli.run(base).out());
    assertTrue(still.get("disturbance").isNull());
    List<String> pushed = new java.util.ArrayList<>(List.of(base));
    pushed.addAll(List.of("--push", "5,0,3"));
    Cli.Run r = Cli.run(pushed.toArray(new String[0]));
    assertEquals(0, r.status(), r.toString());
    JsonNode p = JSON.readTree(r.out());
    assertEquals(5, p.get("disturbance").get("push").get("at").asDouble(), 0);
    assertNotEquals(still.get("waypoints").get(0).get("reached_at").asDouble(),
        p.get("waypoints").get(0).get("reached_at").asDouble(), "pushed up on the way down: later at the dive");
    List<String> current = new java.util.ArrayList<>(List.of(base));
    current.addAll(List.of("--current", "0.1,-0.05"));
    JsonNode cj = JSON.readTree(Cli.run(current.toArray(new String[0])).out());
    assertEquals(-0.05, cj.get("fluid").get("flow_up").asDouble(), 0);
    assertEquals(0.1, cj.get("fluid").get("flow").asDouble(), 0);
    assertNotEquals(still.get("finished_at").asDouble(), cj.get("finished_at").asDouble());
  }

  @Test
  void badDisturbancesAndAStrokeWithoutGainsAreOneLine() throws IOException {
    Path straight = tmp.resolve("straight.csv");
    Files.writeString(straight, Files.readString(Path.of(resource("minnow_course.csv")))
        .replaceAll("(?m)^# (lookahead|lead):.*\\n", ""));
    String minnow = resource("minnow.json");
    String params = resource("minnow_course.csv");
    String course = FollowCommandTest.course();
    List<List<String>> cases = List.of(
        List.of("follow", minnow, params, "--path", course, "--push", "130,0,1"),
        List.of("follow", minnow, params, "--path", course, "--push", "5,0"),
        List.of("follow", minnow, params, "--path", course, "--current", "NaN,0"),
        List.of("follow", minnow, straight.toString(), "--path", course),
        List.of("courses", minnow, params, "--seed", "1", "--count", "0", "--speed", "0.5"),
        List.of("courses", minnow, params, "--seed", "1", "--count", "3"),
        List.of("courses", minnow, params, "--seed", "1", "--speed", "0.5", "--push", "500,0,1"),
        List.of("courses", minnow, params, "--seed", "1", "--speed", "0.5", "--lead", "4"));
    List<String> expected = List.of(
        "swim-optimize: --push: at 130 s is not within the episode's 120 s",
        "swim-optimize: --push must be 3 finite numbers T,JX,JY: when (s) and the impulse (N s), was 5,0",
        "swim-optimize: --current must be 2 finite numbers VX,VY: the flow, m/s, was NaN,0",
        "swim-optimize: " + straight + ": records no steering gains (no '# lookahead:' / '# lead:' lines, no "
            + "steering section in minnow): a stroke optimized to swim straight does not steer; optimize one "
            + "that does (swim-optimize minnow steer) or give --lookahead and --lead",
        "swim-optimize: --count must be in [1, 1000], was 0",
        "swim-optimize: --speed: needed: experiment default gives no speed for the time limits (\"within\": "
            + "{\"speed\": ..})",
        "swim-optimize: --push: at 500 s is not within course random1.1's 43 s",
        "swim-optimize: --lead must be in (0, pi], was 4");
    for (int i = 0; i < cases.size(); i++) {
      Cli.Run r = Cli.run(cases.get(i).toArray(new String[0]));
      assertEquals(2, r.status(), r.toString());
      assertEquals("", r.out(), "nothing on stdout");
      assertEquals(expected.get(i), r.err().strip(), r.toString());
    }
    try (var files = Files.list(tmp)) {
      assertEquals(1, files.count(), "nothing written but the test's own file");
    }
  }
}
