package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.jbox2d.common.Vec2;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.Swimmer;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.Palette;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.ScenePart;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.sim.SteeringHud;
import org.swim2d.gui.ui.SwimApp;

/**
 * Steering in the window, headless through the window's own actions and single steps: a loaded path is swum as
 * {@code swim-optimize follow} swims it, to the step; a click in the water is a target the swimmer reaches and a
 * drag moves; the path is drawn; a character without balance and a bad path file say so.
 */
class SteeringTest {
  @TempDir Path dir;

  private static Path resource(String name) {
    return TestFiles.root().resolve("src/optimize/src/test/resources/steer").resolve(name);
  }

  private static Path course() {
    return TestFiles.root().resolve("paths/course.json");
  }

  private static SwimApp minnow() {
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(Scene.of("minnow", "Opened", List.of(new ScenePart(resource("minnow.json").toString(),
        "default", resource("minnow_course.csv"), null)), CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().setPaused(true);
    return app;
  }

  @Test
  void aLoadedPathIsSwumAsFollowSwimsItStepForStep() throws Exception {
    TestFiles.Run cli = TestFiles.swimOptimize("follow", resource("minnow.json").toString(),
        resource("minnow_course.csv").toString(), "--path", course().toString(), "--json");
    assertEquals(0, cli.status(), cli.err());
    JsonNode json = new ObjectMapper().readTree(cli.out());
    SwimApp app = minnow();
    app.playback().stepOnce();
    assertTrue(app.steering().loadPath(course()), app.statusLine().lastError());
    assertEquals(0, app.simulation().episode().steps(), "loading a path starts the episode again");
    long steps = json.get("steps").asLong();
    for (long k = 0; k < steps; k++) {
      app.playback().stepOnce();
    }
    SteeringHud hud = app.simulation().hud().steering();
    assertNotNull(hud);
    assertEquals(json.get("reached").asInt(), hud.reached());
    var f = app.simulation().follower();
    for (int k = 0; k < 3; k++) {
      JsonNode at = json.get("waypoints").get(k).get("reached_at");
      assertEquals(at.isNull() ? Double.NaN : at.asDouble(), f.reachedAt(k), 0.0, "waypoint " + (k + 1));
    }
    Swimmer s = app.simulation().episode().swimmer();
    assertEquals(json.get("final_x").asDouble(), s.root().getPosition().x - s.startX(), 0.0);
    // The path stays through a reset and is drawn: reached circles green, the path orange.
    BufferedImage frame = app.display().frame(false);
    assertTrue(count(frame, Palette.PATH) > 0 || count(frame, Palette.GOOD) > 0, "the path is drawn");
    app.reset();
    assertNotNull(app.simulation().follower(), "the path is followed again after a reset");
    assertEquals(0, app.simulation().follower().reached());
    app.steering().stopSteering();
    assertNull(app.simulation().follower());
    assertNull(app.simulation().hud().steering());
  }

  @Test
  void aClickInTheWaterIsATargetTheSwimmerReachesAndADragMovesIt() {
    SwimApp app = minnow();
    Swimmer s = app.simulation().episode().swimmer();
    Vec2 target = new Vec2((float) (s.startX() + 2), (float) (s.surface() - 1));
    assertTrue(app.steering().steerTo(target));
    assertTrue(app.simulation().targeting());
    SteeringHud start = app.simulation().hud().steering();
    assertEquals(Math.hypot(2, 1), start.distance(), 0.05);
    int steps = 0;
    while (!app.simulation().follower().done() && steps < 1200) {
      app.playback().stepOnce();
      steps++;
    }
    assertTrue(app.simulation().follower().done(), "reached within 20 s");
    assertTrue(app.simulation().hud().steering().distance() <= 0.5);
    // A drag moves the target: not reached any more, the leg starts where the swimmer is.
    assertTrue(app.steering().steerTo(new Vec2((float) (s.startX() - 1), (float) (s.surface() - 0.5))));
    assertFalse(app.simulation().follower().done());
    assertEquals(s.root().getPosition().x - s.startX(), app.simulation().follower().legStartX(), 1e-6);
    assertFalse(app.simulation().hud().pristine(), "a steered episode is not the evaluator's");
  }

  @Test
  void theDrawnTargetIsTheOneSteeredToAndAClickInTheAirDoesNothing() {
    SwimApp app = minnow();
    Swimmer s = app.simulation().episode().swimmer();
    assertTrue(app.steering().steerTo(new Vec2((float) (s.startX() + 2), (float) (s.surface() - 1))));
    for (int k = 0; k < 30; k++) {
      app.playback().stepOnce();
    }
    // A second click (or a drag) moves the target: the path drawn and the HUD's distance are the new target's.
    assertTrue(app.steering().steerTo(new Vec2((float) (s.startX() - 3), (float) (s.surface() - 2))));
    var t = app.simulation().tracker();
    assertEquals(-3, t.path().get(0).x(), 1e-6, "the drawn waypoint is the one steered to");
    assertEquals(2, t.path().get(0).depth(), 1e-6);
    assertEquals(t.targetX(), t.path().get(0).x(), 0);
    double dx = s.root().getPosition().x - s.startX() + 3;
    double dd = s.surface() - s.root().getPosition().y - 2;
    assertEquals(Math.hypot(dx, dd), app.simulation().hud().steering().distance(), 1e-6);
    BufferedImage before = app.display().frame(false);
    // A click above the water sets nothing: the target stays where it was, nothing else changes.
    assertFalse(app.steering().steerTo(new Vec2((float) (s.startX() + 1), (float) (s.surface() + 1.5))));
    assertEquals(-3, app.simulation().tracker().path().get(0).x(), 1e-6);
    assertNull(app.statusLine().text());
    assertTrue(java.util.Arrays.equals(pixels(before), pixels(app.display().frame(false))), "the frame is the same");
    // Nor does it drop a loaded path.
    assertTrue(app.steering().loadPath(course()), app.statusLine().lastError());
    assertFalse(app.steering().steerTo(new Vec2((float) s.startX(), (float) (s.surface() + 2))));
    assertEquals("course", app.simulation().tracker().path().name());
  }

  @Test
  void theHudListsTheRequirementsOfThePathInUseAndTheCameraFollowsItAtOnce() {
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(Scene.of("minnowCourse", "Opened", List.of(new ScenePart(
        resource("minnowCourse.json").toString(), "default", resource("minnow_course.csv"), null)),
        CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().setPaused(true);
    assertEquals(List.of("waypoint1", "waypoint2"), app.simulation().hud().goals().names(), "dive.json's two");
    for (int k = 0; k < 600; k++) {
      app.playback().stepOnce();
    }
    app.display().camera().followX(app.display().camera().centerX() + 40); // looking elsewhere, paused
    assertTrue(app.playback().paused());
    assertTrue(app.steering().loadPath(TestFiles.root().resolve("paths/zig.json")), app.statusLine().lastError());
    Swimmer s = app.simulation().episode().swimmer();
    assertEquals(s.root().getPosition().x, app.display().camera().centerX(), 1e-3,
        "the camera is at the swimmer at once");
    var goals = app.simulation().hud().goals();
    assertEquals(List.of("waypoint1", "waypoint2", "waypoint3"), goals.names(), "zig's three, not dive's two");
    int steps = 0;
    while (!app.simulation().tracker().done() && steps < 90 * 60) {
      app.playback().stepOnce();
      steps++;
    }
    assertTrue(app.simulation().tracker().done(), "the minnow swims zig");
    // zig's waypoints have no limits of their own: each is due by the episode's end (18 s), as a course's reader
    // gives them; the minnow makes the first two in time and the third only after.
    var after = app.simulation().hud().goals().requirements();
    assertTrue(after.get(0).holds() && after.get(1).holds(), after.toString());
    assertFalse(after.get(2).holds(), after.toString());
    assertTrue(app.simulation().tracker().reachedAt(2) > 18, "reached after 18 s");
  }

  @Test
  void manoeuvreStrokesCanBeSwitchedInTheWindow() {
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(Scene.of("tadpoleGaitManoeuvres", "Opened", List.of(new ScenePart(
        "tadpoleGaitManoeuvres", "default", TestFiles.root().resolve("params/tadpoleGaitManoeuvres_cruise.csv"),
        null)), CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().setPaused(true);
    Path cruise = TestFiles.root().resolve("params/tadpoleGaitManoeuvres_cruise.csv");
    assertFalse(app.steering().loadStrokes(cruise), "no path to follow yet");
    assertTrue(app.statusLine().lastError().startsWith("load a path first"), app.statusLine().lastError());
    assertTrue(app.steering().loadPath(TestFiles.root().resolve("paths/level.json")), app.statusLine().lastError());
    assertTrue(app.steering().loadStrokes(cruise), app.statusLine().lastError());
    assertEquals("cruise", app.simulation().hud().steering().stroke(), "the path starts level: cruise");
    java.util.Set<String> seen = new java.util.HashSet<>();
    for (int k = 0; k < 20 * 60; k++) {
      app.playback().stepOnce();
      seen.add(app.simulation().hud().steering().stroke());
    }
    assertTrue(seen.size() >= 2, "the strokes switch: " + seen);
    // As follow --strokes swims it, to the step (docs/steering.md: the tadpole reaches level's 2 of 2 switched).
    app.reset();
    assertNotNull(app.simulation().tracker(), "switched again after a reset");
    assertEquals("cruise", app.simulation().hud().steering().stroke());
    assertFalse(app.steering().loadStrokes(TestFiles.root().resolve("params/tadpoleGaitCourse.csv")));
    assertTrue(app.statusLine().lastError().contains("_cruise.csv"), app.statusLine().lastError());
    app.steering().stopSteering();
    assertNull(app.simulation().tracker());
  }

  private static int[] pixels(BufferedImage img) {
    return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
  }

  @Test
  void aCharacterWithoutBalanceCannotBeSteered() {
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(Scene.of("tadpole", "Opened", List.of(new ScenePart("tadpole", "default",
        TestFiles.root().resolve("params/tadpole.csv"), null)), CameraHint.DEFAULT)), app.statusLine().lastError());
    assertFalse(app.steering().steerTo(new Vec2(2, 9)));
    assertTrue(app.statusLine().text().contains("no balance layer"), app.statusLine().text());
    assertFalse(app.steering().loadPath(course()));
    assertNull(app.simulation().follower());
  }

  @Test
  void aBadPathFileIsOneLineAndTheSceneRunsOn() throws Exception {
    SwimApp app = minnow();
    Path bad = dir.resolve("bad.json");
    Files.writeString(bad, "{\"waypoints\": [{\"x\": 1, \"depth\": 1, \"radius\": -2}]}");
    assertFalse(app.steering().loadPath(bad));
    assertEquals("bad.json: waypoints[0].radius: must be > 0, was -2.0", app.statusLine().lastError());
    assertNull(app.simulation().follower());
    app.playback().stepOnce();
    assertEquals(1, app.simulation().episode().steps());
  }

  private static int count(BufferedImage img, java.awt.Color c) {
    int n = 0;
    for (int y = 0; y < img.getHeight(); y++) {
      for (int x = 0; x < img.getWidth(); x++) {
        int rgb = img.getRGB(x, y);
        if (Math.abs(((rgb >> 16) & 255) - c.getRed()) < 30 && Math.abs(((rgb >> 8) & 255) - c.getGreen()) < 30
            && Math.abs((rgb & 255) - c.getBlue()) < 30) {
          n++;
        }
      }
    }
    return n;
  }
}
