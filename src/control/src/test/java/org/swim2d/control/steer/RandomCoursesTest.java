package org.swim2d.control.steer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.swim2d.control.base.InputException;
import org.swim2d.control.measure.Goals;
import org.swim2d.control.load.CharacterLoader;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.CourseLimits;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.control.spec.RandomPaths;
import org.swim2d.control.spec.SteeringGains;
import org.swim2d.control.spec.Waypoint;

/**
 * Courses drawn at random: the same seed gives the same courses, every waypoint within the stated bounds (depth,
 * legs along x, slope, turns back); a course over many paths names each path's requirements after it; every
 * steerable creature gets a steering experiment from its defaults; impossible bounds are one line.
 */
class RandomCoursesTest {
  @TempDir Path dir;

  @Test
  void theSameSeedDrawsTheSameCoursesWithinTheBounds() {
    RandomPaths spec = new RandomPaths(7, 200, 2, 5, 1.5, 4, 0.5, 3, 0.8, 0.4, 0.6);
    List<PathSpec> a = spec.draw();
    assertEquals(a, spec.draw());
    assertNotEquals(a, new RandomPaths(8, 200, 2, 5, 1.5, 4, 0.5, 3, 0.8, 0.4, 0.6).draw());
    int turns = 0;
    int legs = 0;
    double deepest = 0;
    for (PathSpec p : a) {
      assertTrue(p.size() >= 2 && p.size() <= 5, p.toString());
      assertTrue(p.name().startsWith("random7."), p.name());
      double x = 0;
      double depth = 0;
      double direction = 1;
      for (int k = 0; k < p.size(); k++) {
        Waypoint w = p.get(k);
        double dx = w.x() - x;
        // To the centimetre the waypoints are rounded to.
        assertTrue(Math.abs(dx) >= 1.5 - 0.011 && Math.abs(dx) <= 4 + 0.011, p + " leg " + k);
        assertTrue(w.depth() >= 0.5 - 0.006 && w.depth() <= 3 + 0.006, p.toString());
        assertTrue(Math.abs(w.depth() - depth) <= 0.8 * Math.abs(dx) + 0.02, "slope: " + p);
        assertEquals(0.6, w.radius(), 0);
        assertTrue(!w.hasLimit(), "the experiment gives the limits");
        if (k == 0) {
          assertTrue(dx > 0, "the first leg goes ahead: " + p);
        } else {
          legs++;
          if (Math.signum(dx) != direction) {
            turns++;
          }
        }
        direction = Math.signum(dx);
        x = w.x();
        depth = w.depth();
        deepest = Math.max(deepest, depth);
      }
    }
    // A leg after the first turns back with probability 0.4: 2.5 sigma of ~400 legs is about 0.06.
    assertEquals(0.4, (double) turns / legs, 0.07, turns + " of " + legs);
    assertTrue(deepest > 2.8, "dives reach the depth bound: " + deepest);
    assertEquals(0, count(new RandomPaths(7, 50, 3, 3, 1, 2, 0, 1, 1, 0, 0.5).draw()), "back 0: never");
    List<PathSpec> always = new RandomPaths(7, 50, 3, 3, 1, 2, 0, 1, 1, 1, 0.5).draw();
    assertEquals(2 * 50, count(always), "back 1: every leg after the first");
  }

  /** Legs that turn back. */
  private static int count(List<PathSpec> paths) {
    int turns = 0;
    for (PathSpec p : paths) {
      for (int k = 1; k < p.size(); k++) {
        double before = p.get(k - 1).x() - (k == 1 ? 0 : p.get(k - 2).x());
        double now = p.get(k).x() - p.get(k - 1).x();
        turns += Math.signum(before) != Math.signum(now) ? 1 : 0;
      }
    }
    return turns;
  }

  @Test
  void timeLimitsAreTheSlackTimesTheLegsAtTheSpeed() {
    PathSpec p = new PathSpec("p", List.of(Waypoint.at(3, 4, 0.5), Waypoint.at(-3, 4, 0.5)));
    // Legs 5 m and 6 m; at 0.4 m/s with slack 1.5: 18.75 s, rounded up to 18.8, and 41.25 s, to 41.3.
    PathSpec limited = new CourseLimits(0.4, 1.5).apply(p);
    assertEquals(18.8, limited.get(0).within(), 1e-12);
    assertEquals(41.3, limited.get(1).within(), 1e-12);
    assertThrows(IllegalArgumentException.class, () -> new CourseLimits(0.4, 0.9));
  }

  @Test
  void impossibleBoundsAreRefused() {
    IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
        () -> new RandomPaths(1, 4, 3, 4, 1, 2, 3, 4, 1, 0.3, 0.5));
    assertTrue(e.getMessage().startsWith("no course fits: the first waypoint is at least 3.0 m deep but at most "
        + "2.0 m ahead at a slope of at most 1.0"), e.getMessage());
    assertThrows(IllegalArgumentException.class, () -> new RandomPaths(1, 4, 4, 3, 1, 2, 0, 1, 1, 0.3, 0.5));
    assertThrows(IllegalArgumentException.class, () -> new RandomPaths(1, 4, 3, 4, 1, 2, 2, 1, 1, 0.3, 0.5));
    assertThrows(IllegalArgumentException.class, () -> new RandomPaths(1, 4, 3, 4, 1, 2, 0, 1, 1, 1.5, 0.5));
    assertThrows(IllegalArgumentException.class, () -> new RandomPaths(1, 0, 3, 4, 1, 2, 0, 1, 1, 0.3, 0.5));
  }

  private CharacterSpec chain(String experiments) throws IOException {
    Path f = dir.resolve("chain.json");
    Files.writeString(f, PathFollowerTest.CHAIN.replace(
        "\"experiments\": [{\"name\": \"default\", \"seconds\": 4, \"goalDisplacement\": 1, \"weights\": "
            + "{\"displacement\": 1}}]", "\"experiments\": [" + experiments + "]"));
    return CharacterLoader.load(f);
  }

  @Test
  void aCourseOverManyPathsNamesEachPathsRequirements() throws IOException {
    Files.writeString(dir.resolve("a.json"), "{\"waypoints\": [{\"x\": 2, \"depth\": 1, \"within\": 8}]}");
    Files.writeString(dir.resolve("b.json"),
        "{\"waypoints\": [{\"x\": 2, \"depth\": 1, \"within\": 6}, {\"x\": 0, \"depth\": 1, \"within\": 12}]}");
    CharacterSpec c = chain("{\"name\": \"default\", \"paths\": [\"a.json\", \"b.json\"], "
        + "\"requirements\": {\"work\": {\"atMost\": 50}}}");
    ExperimentSpec e = c.experiment(null);
    assertEquals(2, e.paths().size());
    assertEquals(12, e.seconds(), 0, "the latest limit of any path");
    assertEquals(List.of("a.work", "a.waypoint1", "b.work", "b.waypoint1", "b.waypoint2"), Goals.of(e).names());
    assertEquals(8, e.withPath(e.paths().get(0)).seconds(), 0, "path a's episode ends at its own last limit");
    assertTrue(c.files().contains(dir.resolve("b.json")), "both path files are in the content hash");

    CharacterSpec r = chain("{\"name\": \"default\", \"randomPaths\": {\"seed\": 3, \"count\": 3}, "
        + "\"within\": {\"speed\": 0.5}}");
    ExperimentSpec re = r.experiment(null);
    assertEquals(new RandomPaths(3, 3, 3, 4, 2, 6, 0.5, 3.5, 1, 0.35, 0.5).draw().stream()
        .map(new CourseLimits(0.5, 1.5)::apply).toList(), re.paths());
    assertEquals("random3.1.waypoint1", Goals.of(re).names().get(0));
  }

  @Test
  void everySteerableCreatureGetsASteeringExperimentFromItsDefaults() throws IOException {
    CharacterSpec c = chain("{\"name\": \"default\", \"seconds\": 12, \"settle\": 2, \"fluid\": "
        + "{\"dragExponent\": 2}, \"requirements\": {\"speed\": {\"atLeast\": 0.5}}, \"objective\": "
        + "{\"minimize\": \"work\"}}");
    ExperimentSpec steer = c.experiment("steer");
    assertEquals(4, steer.paths().size());
    assertEquals(RandomPaths.defaults(1, 4), steer.randomPaths());
    assertEquals(new CourseLimits(0.5, 1.5), steer.limits(), "the default's speed, 1.5 x the legs");
    assertEquals(2, steer.fluidOver(org.swim2d.physics.FluidParams.water()).dragExponent(), 0, "its fluid");
    assertEquals(new SteeringGains(1, 2), steer.gains(), "no steering slots: the gains are fixed");
    assertNull(steer.start(), "no params/chain.csv beside the file");
    assertEquals(List.of(), steer.requirements(), "no power bounds to keep, no speed or work bound taken");
    assertEquals("finish", steer.objective().quantity());
    // The default's power bounds are kept (no sprint no muscle could drive), its other requirements are not.
    ExperimentSpec bounded = chain("{\"name\": \"default\", \"seconds\": 12, \"requirements\": {\"speed\": "
        + "{\"atLeast\": 0.5}, \"work\": {\"atMost\": 30}, \"power\": {\"atMost\": 20}, \"peakPower\": "
        + "{\"atMost\": 100}}, \"objective\": {\"minimize\": \"work\"}}").experiment("steer");
    assertEquals(List.of("power", "peakPower"),
        bounded.requirements().stream().map(org.swim2d.control.spec.RequirementSpec::quantity).toList());
    assertEquals(20, bounded.requirements().get(0).atMost(), 0);
    assertEquals(100, bounded.requirements().get(1).atMost(), 0);
    // With a steering section the character's gains steer.
    Path f = dir.resolve("chain.json");
    Files.writeString(f, Files.readString(f).replace("\"root\"", "\"steering\": {}, \"root\""));
    assertNull(CharacterLoader.load(f).experiment("steer").gains());
    // A file's own experiment of that name wins.
    assertEquals(1, chain("{\"name\": \"default\", \"seconds\": 4}, {\"name\": \"steer\", \"seconds\": 3}")
        .experiment("steer").seconds(), 3);
  }

  @ParameterizedTest(name = "{1}")
  @CsvSource(delimiter = '|', value = {
    "\"randomPaths\": {\"depth\": [3, 4], \"ahead\": [1, 2]}, \"within\": {\"speed\": 1}|chain.json: experiments[0].randomPaths: no course fits: the first waypoint is at least 3.0 m deep but at most 2.0 m ahead at a slope of at most 1.0 (2.0 m); widen ahead, slope or depth",
    "\"randomPaths\": {\"waypoints\": [4, 3]}, \"within\": {\"speed\": 1}|chain.json: experiments[0].randomPaths: waypoints must be [lo, hi] with 1 <= lo <= hi <= 100, was [4, 3]",
    "\"randomPaths\": {\"back\": 2}, \"within\": {\"speed\": 1}|chain.json: experiments[0].randomPaths: back must be a probability in [0, 1], was 2.0",
    "\"randomPaths\": {\"count\": 2, \"sead\": 1}, \"within\": {\"speed\": 1}|chain.json: experiments[0].randomPaths.sead: unknown field (allowed: ahead, back, count, depth, radius, seed, slope, waypoints)",
    "\"randomPaths\": {}, \"within\": [3, 4]|chain.json: experiments[0].within: gives one time limit per waypoint of one path; for many paths give {\"speed\": m/s, \"slack\": factor} (each limit the factor times the legs up to it at that speed)",
    "\"randomPaths\": {}, \"within\": {\"speed\": 0}|chain.json: experiments[0].within.speed: must be > 0, was 0.0",
    "\"randomPaths\": {}|chain.json: experiments[0]: a course needs \"seconds\" or a time limit for its last waypoint (\"within\")",
    "\"randomPaths\": {}, \"path\": \"a.json\"|chain.json: experiments[0].randomPaths: a course gives one of path, paths, randomPaths, not path and randomPaths",
    "\"randomPaths\": {}, \"within\": {\"speed\": 1}, \"disturbance\": {\"push\": {\"at\": 99, \"impulse\": [0, 1]}}|chain.json: experiments[0].disturbance.push.at: must be within the episode's 24.9 s, was 99.0",
    "\"randomPaths\": {}, \"within\": {\"speed\": 1}, \"disturbance\": {\"current\": [1e999, 0]}|chain.json: experiments[0].disturbance.current[0]: must be finite, was Infinity",
  })
  void badRandomCoursesAndDisturbancesAreOneLine(String experiment, String message) throws IOException {
    InputException e = assertThrows(InputException.class, () -> chain("{\"name\": \"default\", " + experiment + "}"));
    assertEquals(message, e.getMessage());
  }
}
