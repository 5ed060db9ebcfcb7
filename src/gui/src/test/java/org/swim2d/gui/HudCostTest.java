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

  @ParameterizedTest
  @CsvSource({"tadpole, default, 3", "paddle, speed2, 5", "humanFlyRefTraj, default, 7"})
  void hudCostAtTheEpisodesEndEqualsEvaluate(String character, String experiment, long seed) throws Exception {
    Path file = TestFiles.params(dir, character, experiment, seed);
    TestFiles.Run cli = TestFiles.swimOptimize("evaluate", character, experiment, file.toString(), "--json");
    assertEquals(0, cli.status(), cli.err());
    JsonNode json = new ObjectMapper().readTree(cli.out());
    double expected = json.get("cost").asDouble();

    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.openParameters(file), app.lastError());
    app.setPaused(true);
    long steps = Episode.stepsFor(json.get("seconds").asDouble(), app.simulation().episode().dt());
    for (long k = 0; k < steps - 1; k++) {
      app.stepOnce();
    }
    assertNull(app.simulation().hud().atEnd(), "not frozen one step early");
    app.stepOnce();
    HudState hud = app.simulation().hud();
    assertNotNull(hud.atEnd());
    assertTrue(hud.pristine());
    assertEquals(expected, hud.atEnd().cost(), 0.0, "HUD cost at the end vs swim-optimize evaluate");
    assertEquals(expected, hud.cost(), 0.0, "cost so far at the end");
    assertEquals(json.get("terms").get("displacement").asDouble(), hud.terms().displacement(), 0.0);
    assertEquals(json.get("mean_speed").asDouble(), hud.swimmers().get(0).meanSpeed(), 0.0);
    assertEquals(json.get("energy").asDouble(), hud.swimmers().get(0).energy(), 0.0);

    // Stepping on keeps the frozen end result; touching the fluid marks the episode as changed.
    app.stepOnce();
    assertEquals(expected, app.simulation().hud().atEnd().cost(), 0.0);
    app.setFluid(app.fluid().withDensity(1.2));
    assertFalse(app.simulation().hud().pristine());
    app.setFluid(app.fluid().withDensity(1.1));
    app.reset();
    assertTrue(app.simulation().hud().pristine(), "a reset with the default fluid is the evaluator's again");
    assertEquals(0, app.simulation().episode().steps());
  }
}
