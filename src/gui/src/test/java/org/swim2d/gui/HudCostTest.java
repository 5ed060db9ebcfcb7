package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Path;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.swim2d.control.Episode;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.sim.HudState;
import org.swim2d.gui.ui.SwimApp;

/**
 * At the end of the experiment's episode the HUD's cost is what {@code swim-optimize evaluate --json} prints for
 * the same file, bit for bit: the window steps the same Episode with the same observers. Goes through the same
 * classes as the window (SwimApp, single steps), headless.
 */
class HudCostTest {
  @TempDir Path dir;

  /** tadpole.json with its default experiment scored over three fluids (density and drag varied). */
  private Path robustTadpole() throws Exception {
    var json = new ObjectMapper();
    var root = (com.fasterxml.jackson.databind.node.ObjectNode) json.readTree(
        TestFiles.root().resolve("characters/tadpole.json").toFile());
    root.put("id", "robustTadpole");
    var experiments = json.createArrayNode();
    var e = (com.fasterxml.jackson.databind.node.ObjectNode) root.get("experiments").get(0).deepCopy();
    e.set("fluidVariants", json.readTree("[{\"density\": 0.9, \"drag\": 1.2}, {}, {\"density\": 1.2}]"));
    experiments.add(e);
    root.set("experiments", experiments);
    Path file = dir.resolve("robustTadpole.json");
    json.writeValue(file.toFile(), root);
    return file;
  }

  @ParameterizedTest
  @CsvSource({"tadpole, default, 3", "paddle, speed2, 5", "humanFlyRefTraj, default, 7", "robust, default, 9"})
  void hudCostAtTheEpisodesEndEqualsEvaluate(String character, String experiment, long seed) throws Exception {
    boolean robust = character.equals("robust");
    if (robust) {
      character = robustTadpole().toString(); // an experiment scored as the mean over three fluids
    }
    Path file = TestFiles.params(dir, character, experiment, seed);
    TestFiles.Run cli = TestFiles.swimOptimize("evaluate", character, experiment, file.toString(), "--json");
    assertEquals(0, cli.status(), cli.err());
    JsonNode json = new ObjectMapper().readTree(cli.out());
    double expected = json.get("cost").asDouble();

    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(org.swim2d.gui.scene.Scene.of("t", "Opened", java.util.List.of(
        new org.swim2d.gui.scene.ScenePart(character, experiment, file, null)),
        org.swim2d.gui.scene.CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().setPaused(true);
    long steps = Episode.stepsFor(json.get("seconds").asDouble(), app.simulation().episode().dt());
    for (long k = 0; k < steps - 1; k++) {
      app.playback().stepOnce();
    }
    assertNull(app.simulation().hud().atEnd(), "not frozen one step early");
    app.playback().stepOnce();
    HudState hud = app.simulation().hud();
    assertNotNull(hud.atEnd());
    assertTrue(hud.pristine());
    assertEquals(expected, hud.atEnd().cost(), 0.0, "HUD cost at the end vs swim-optimize evaluate");
    if (!robust) { // a robust experiment's live cost is this fluid's; its end result is the mean over fluids
      assertEquals(expected, hud.cost(), 0.0, "cost so far at the end");
    }
    assertEquals(json.get("terms").get("displacement").asDouble(), hud.atEnd().terms().get("displacement"), 0.0);
    assertEquals(json.get("mean_speed").asDouble(), hud.swimmers().get(0).meanSpeed(), 0.0);
    assertEquals(json.get("energy").asDouble(), hud.swimmers().get(0).energy(), 0.0);

    // Stepping on keeps the frozen end result; touching the fluid marks the episode as changed.
    app.playback().stepOnce();
    assertEquals(expected, app.simulation().hud().atEnd().cost(), 0.0);
    app.setFluid(app.fluid().withDensity(1.2));
    assertFalse(app.simulation().hud().pristine());
    app.setFluid(app.fluid().withDensity(1.1));
    app.reset();
    assertTrue(app.simulation().hud().pristine(), "a reset with the default fluid is the evaluator's again");
    assertEquals(0, app.simulation().episode().steps());
  }

  /** A run made with other flags replays with them (from run.json, or from the file's comments alone). */
  @org.junit.jupiter.api.Test
  void aRunWithOtherFlagsReplaysWithThem() throws Exception {
    Path run = dir.resolve("runs/tadpole_lowIters-flags");
    TestFiles.Run made = TestFiles.swimOptimize("tadpole", "lowIters", "--out", run.toString(), "--quiet",
        "--threads", "1", "--density", "1.3", "--drag", "0.9", "--legacy", "pd-sign,energy-sum");
    assertEquals(0, made.status(), made.err());
    Path alone = dir.resolve("tadpole_lowIters_flags.csv");
    java.nio.file.Files.copy(run.resolve("params.csv"), alone);
    for (Path file : new Path[] {run.resolve("params.csv"), alone}) {
      TestFiles.Run cli = TestFiles.swimOptimize("evaluate", "tadpole", "lowIters", file.toString(), "--json",
          "--density", "1.3", "--drag", "0.9", "--legacy", "pd-sign,energy-sum");
      assertEquals(0, cli.status(), cli.err());
      double expected = new ObjectMapper().readTree(cli.out()).get("cost").asDouble();
      SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
      assertTrue(app.openParameters(file), app.statusLine().lastError());
      assertEquals(1.3, app.fluid().density(), 0.0, file.toString());
      assertEquals(0.9, app.fluid().dragCoefficient(), 0.0);
      assertEquals(org.swim2d.control.base.Legacy.parse("pd-sign,energy-sum"), app.settings().legacy());
      app.playback().setPaused(true);
      for (int k = 0; k < 600; k++) {
        app.playback().stepOnce();
      }
      HudState hud = app.simulation().hud();
      assertTrue(hud.pristine(), file.toString());
      assertEquals(expected, hud.atEnd().cost(), 0.0, file.toString());
    }
  }

  /** Legacy switches ticked in the window rebuild the episode with them: its end cost is evaluate --legacy's. */
  @org.junit.jupiter.api.Test
  void legacySwitchesTickedInTheWindowGiveEvaluatesCost() throws Exception {
    Path file = TestFiles.paths().params().resolve("tadpole.csv");
    TestFiles.Run cli = TestFiles.swimOptimize("evaluate", "tadpole", file.toString(), "--json", "--legacy",
        "pd-sign");
    assertEquals(0, cli.status(), cli.err());
    double expected = new ObjectMapper().readTree(cli.out()).get("cost").asDouble();
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.openParameters(file), app.statusLine().lastError());
    app.playback().setPaused(true);
    app.playback().stepOnce();
    app.setLegacy(java.util.Set.of(org.swim2d.control.base.Legacy.PD_SIGN));
    assertEquals(0, app.simulation().episode().steps(), "a legacy change starts the episode again");
    for (int k = 0; k < 600; k++) {
      app.playback().stepOnce();
    }
    assertEquals(expected, app.simulation().hud().atEnd().cost(), 0.0);
    TestFiles.Run corrected = TestFiles.swimOptimize("evaluate", "tadpole", file.toString(), "--json");
    double plain = new ObjectMapper().readTree(corrected.out()).get("cost").asDouble();
    assertTrue(Math.abs(plain - expected) > 1e-6, "the switch matters here: " + plain + " vs " + expected);
  }

  /** In the three-paddle scene each paddle's HUD cost is its own experiment's, as evaluate gives it alone. */
  @org.junit.jupiter.api.Test
  void eachPaddleOfTheFigure5SceneShowsItsOwnExperimentsCost() throws Exception {
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    var scene = app.scenes().stream().filter(s -> s.name().equals("paddle_speed")).findFirst().orElseThrow();
    assertTrue(app.load(scene), app.statusLine().lastError());
    app.playback().setPaused(true);
    for (int k = 0; k < 600; k++) {
      app.playback().stepOnce();
    }
    var swimmers = app.simulation().hud().swimmers();
    assertEquals(3, swimmers.size());
    for (int i = 1; i <= 3; i++) {
      Path file = TestFiles.paths().params().resolve("paddle_speed" + i + ".csv");
      TestFiles.Run cli = TestFiles.swimOptimize("evaluate", "paddle", "speed" + i, file.toString(), "--json");
      assertEquals(0, cli.status(), cli.err());
      double expected = new ObjectMapper().readTree(cli.out()).get("cost").asDouble();
      assertEquals(expected, swimmers.get(i - 1).cost(), 0.0, "paddle speed" + i);
    }
  }

  /**
   * The HUD shows the deep gait's weight of a character that has one: 0 at the surface in water, 1 once the crawl
   * has sunk in a fluid 20 % lighter (its torso passes 0.8 m at 1.82 s); none (NaN) for a character without.
   */
  @org.junit.jupiter.api.Test
  void theHudShowsTheDeepGaitTakingOver() throws Exception {
    Path crawl = TestFiles.root().resolve("params/humanCrawlSwim.csv");
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(org.swim2d.gui.scene.Scene.of("t", "Opened", java.util.List.of(
        new org.swim2d.gui.scene.ScenePart("humanCrawlSwim", "default", crawl, null)),
        org.swim2d.gui.scene.CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().setPaused(true);
    for (int k = 0; k < 180; k++) {
      app.playback().stepOnce();
    }
    assertEquals(0.0, app.simulation().hud().swimmers().get(0).deepGait(), 0.0, "water: the surface stroke");
    app.setFluid(app.fluid().withDensity(0.88));
    app.reset();
    for (int k = 0; k < 180; k++) {
      app.playback().stepOnce();
    }
    assertEquals(1.0, app.simulation().hud().swimmers().get(0).deepGait(), 0.0, "sunk after 3 s: the deep gait");

    Path tadpole = TestFiles.root().resolve("params/tadpole.csv");
    assertTrue(app.load(org.swim2d.gui.scene.Scene.of("t", "Opened", java.util.List.of(
        new org.swim2d.gui.scene.ScenePart("tadpole", "default", tadpole, null)),
        org.swim2d.gui.scene.CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().stepOnce();
    assertTrue(Double.isNaN(app.simulation().hud().swimmers().get(0).deepGait()), "no deep gait");
  }

  /**
   * An experiment of requirements with its own fluid: the window starts in that fluid (so it is pristine), and at
   * the end each requirement's value and whether it holds is what evaluate --json prints, bit for bit.
   */
  @org.junit.jupiter.api.Test
  void theHudShowsEachRequirementAsEvaluateDoes() throws Exception {
    var json = new ObjectMapper();
    var root = (com.fasterxml.jackson.databind.node.ObjectNode) json.readTree(
        TestFiles.root().resolve("characters/tadpole.json").toFile());
    root.put("id", "tadpoleGoals");
    root.set("experiments", json.readTree("[{\"name\": \"default\", \"seconds\": 10, \"settle\": 1,"
        + " \"fluid\": {\"dragExponent\": 2}, \"requirements\": {\"speed\": {\"atLeast\": 0.3},"
        + " \"pitch\": {\"atMost\": 0.5}, \"depth\": {\"within\": [0, 1.5]}, \"work\": {\"atMost\": 50}}}]"));
    Path character = dir.resolve("tadpoleGoals.json");
    json.writeValue(character.toFile(), root);
    Path file = TestFiles.paths().params().resolve("tadpole.csv");
    TestFiles.Run cli = TestFiles.swimOptimize("evaluate", character.toString(), file.toString(), "--json");
    assertEquals(0, cli.status(), cli.err());
    JsonNode expected = json.readTree(cli.out());

    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(org.swim2d.gui.scene.Scene.of("t", "Opened", java.util.List.of(
        new org.swim2d.gui.scene.ScenePart(character.toString(), "default", file, null)),
        org.swim2d.gui.scene.CameraHint.DEFAULT)), app.statusLine().lastError());
    assertEquals(2, app.fluid().dragExponent(), 0.0, "the experiment's own fluid");
    app.playback().setPaused(true);
    for (int k = 0; k < 600; k++) {
      app.playback().stepOnce();
    }
    HudState hud = app.simulation().hud();
    assertTrue(hud.pristine());
    assertEquals(expected.get("cost").asDouble(), hud.atEnd().cost(), 0.0);
    var goals = hud.goals().requirements();
    assertEquals(5, goals.size());
    for (var r : goals) {
      JsonNode e = expected.get("requirements").get(r.name());
      assertEquals(e.get("value").asDouble(), r.value(), 0.0, r.name());
      assertEquals(e.get("holds").asBoolean(), r.holds(), r.name());
    }
  }

  /**
   * The HUD says why a simulation blew up: the eel's shipped course stroke turns its tail tip at JBox2D's rotation
   * cap within 18 steps (docs/physics.md, "Blow-ups"), where evaluate stops it too.
   */
  @org.junit.jupiter.api.Test
  void theHudSaysWhyTheSimulationBlewUp() throws Exception {
    Path file = TestFiles.paths().params().resolve("eelCourse.csv");
    // The window replays the file in the world it records (60 Hz, one physics step), where it rides the cap.
    TestFiles.Run cli = TestFiles.swimOptimize("evaluate", "eelCourse", file.toString(), "--substeps", "1", "--integration", "explicit", "--json");
    JsonNode expected = new ObjectMapper().readTree(cli.out());
    assertEquals("cap", expected.get("blow_up").asText(), cli.out());
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(org.swim2d.gui.scene.Scene.of("t", "Opened", java.util.List.of(
        new org.swim2d.gui.scene.ScenePart("eelCourse", "default", file, null)),
        org.swim2d.gui.scene.CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().setPaused(true);
    for (int k = 0; k < 30; k++) {
      app.playback().stepOnce();
    }
    HudState hud = app.simulation().hud();
    assertTrue(hud.blownUp());
    assertEquals(org.swim2d.control.BlowUp.CAP, hud.blowUp());
    // evaluate's steps are those the statistics saw: all but the one that blew up
    assertEquals(expected.get("steps").asLong() + 1, hud.steps());
  }

  /**
   * A course experiment in the window is the evaluator's episode: swum along its own path with its gains, pristine,
   * its result frozen at the last waypoint with the cost and requirements evaluate --json prints, bit for bit.
   */
  @org.junit.jupiter.api.Test
  void aCourseExperimentsHudAtItsFinishIsEvaluates() throws Exception {
    Path file = TestFiles.paths().params().resolve("fishGaitCourse.csv");
    // The window replays a file in the world it records (fishGaitCourse.csv: 60 Hz, one physics step), so evaluate
    // does.
    TestFiles.Run cli = TestFiles.swimOptimize("evaluate", "fishGaitCourse", file.toString(), "--substeps", "1", "--integration", "explicit",
        "--json");
    assertEquals(0, cli.status(), cli.err());
    JsonNode expected = new ObjectMapper().readTree(cli.out());
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(org.swim2d.gui.scene.Scene.of("t", "Opened", java.util.List.of(
        new org.swim2d.gui.scene.ScenePart("fishGaitCourse", "default", file, null)),
        org.swim2d.gui.scene.CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().setPaused(true);
    long steps = expected.get("steps").asLong();
    for (long k = 0; k < steps - 1; k++) {
      app.playback().stepOnce();
    }
    assertNull(app.simulation().hud().atEnd(), "not frozen before the last waypoint");
    app.playback().stepOnce();
    HudState hud = app.simulation().hud();
    assertTrue(hud.pristine(), "the course's own path and gains: the evaluator's episode");
    assertNotNull(hud.atEnd(), "frozen at the last waypoint");
    assertEquals(expected.get("cost").asDouble(), hud.atEnd().cost(), 0.0);
    var goals = hud.atEnd().goals().requirements();
    assertEquals(5, goals.size(), "the power bounds and the three waypoints");
    for (var r : goals) {
      JsonNode e = expected.get("requirements").get(r.name());
      assertEquals(e.get("value").asDouble(), r.value(), 0.0, r.name());
      assertEquals(e.get("holds").asBoolean(), r.holds(), r.name());
      assertTrue(r.holds() || r.name().toLowerCase(java.util.Locale.ROOT).contains("power"), r.name());
    }
    assertEquals(expected.get("stroke").get("strouhal").asDouble(), hud.swimmers().get(0).stroke().strouhal(), 0.0);
    // Another path is not the evaluator's episode.
    assertTrue(app.steering().loadPath(TestFiles.root().resolve("paths/zig.json")), app.statusLine().lastError());
    assertFalse(app.simulation().hud().pristine());
  }
}
