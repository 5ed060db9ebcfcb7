package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.jbox2d.collision.shapes.PolygonShape;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.Swimmer;
import org.swim2d.control.spec.BodyPlan;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ShapeSpec;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.ScenePart;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.sim.Simulation;
import org.swim2d.gui.ui.SwimApp;
import org.swim2d.optimize.io.ParameterFile;

/**
 * The window follows a character file edited on disk: the scene rebuilds; a broken file shows its one-line error
 * and the last good scene keeps running; an edited base file counts too. An optimized body from a parameter file
 * is the body the window builds, and an impossible one is a one-line error.
 */
class ReloadTest {
  @TempDir Path dir;

  private static Scene scene(Path character, Path params) {
    return Scene.of(character.getFileName().toString(), SceneRegistry.OPENED,
        List.of(new ScenePart(character.toString(), "default", params, null)), CameraHint.DEFAULT);
  }

  private static double headDensity(SwimApp app) {
    return app.simulation().scene().parts().get(0).spec().bodies().get(0).density();
  }

  @Test
  void anEditedCharacterFileRebuildsTheSceneAndABrokenOneKeepsTheLastGood() throws Exception {
    Path pond = dir.resolve("pond.json");
    String fish = Files.readString(TestFiles.root().resolve("characters/fish.json")).replace("\"id\": \"fish\"",
        "\"id\": \"pond\"");
    Files.writeString(pond, fish);
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(scene(pond, null)), app.statusLine().lastError());
    assertFalse(app.checkFiles(), "nothing changed yet");
    assertEquals(1.0, headDensity(app));
    app.display().camera().pan(40, 0);
    double cameraX = app.display().camera().centerX();

    // Edited in an editor: the head is denser now.
    Files.writeString(pond, fish.replace("\"density\": 1.0,", "\"density\": 1.3,"));
    Simulation before = app.simulation();
    assertTrue(app.checkFiles());
    assertNull(app.fileError());
    assertNotSame(before, app.simulation(), "the scene was rebuilt");
    assertEquals(1.3, headDensity(app));
    assertEquals(0, app.simulation().episode().steps(), "from t = 0");
    assertEquals(cameraX, app.display().camera().centerX(), 0, "the camera stays");
    for (int k = 0; k < 20; k++) {
      app.playback().tick(1 / 60.0);
    }
    long steps = app.simulation().episode().steps();

    // Saved half-way through an edit: invalid JSON.
    Files.writeString(pond, fish.replace("\"density\": 1.0,", "\"density\": ,"));
    Simulation good = app.simulation();
    assertTrue(app.checkFiles());
    String error = app.fileError();
    assertTrue(error != null && error.startsWith("pond.json:") && error.contains("invalid JSON"), error);
    assertEquals(1, error.lines().count());
    assertEquals(error, app.display().overlay(true).fileError(), "shown over the scene");
    assertSame(good, app.simulation(), "the last good scene stays");
    assertEquals(steps, app.simulation().episode().steps(), "and is not reset");
    app.playback().tick(1 / 60.0);
    assertTrue(app.simulation().episode().steps() > steps, "and keeps running");
    assertFalse(app.checkFiles(), "the same broken file is reported once");

    // A valid JSON that is a bad character: the error names the field.
    Files.writeString(pond, fish.replace("\"density\": 1.0,", "\"density\": -1,"));
    assertTrue(app.checkFiles());
    assertEquals("pond.json: bodies[0].density: must be > 0, was -1.0", app.fileError());
    assertSame(good, app.simulation());

    // Fixed: the scene rebuilds and the error is gone.
    Files.writeString(pond, fish.replace("\"density\": 1.0,", "\"density\": 1.2,"));
    assertTrue(app.checkFiles());
    assertNull(app.fileError());
    assertNull(app.display().overlay(true).fileError());
    assertEquals(1.2, headDensity(app));
  }

  @Test
  void anEditedBaseFileCountsToo() throws Exception {
    Path base = dir.resolve("b.json");
    String tadpole = Files.readString(TestFiles.root().resolve("characters/tadpole.json"));
    Files.writeString(base, tadpole);
    Path derived = dir.resolve("d.json");
    Files.writeString(derived, "{\"id\": \"d\", \"base\": \"b.json\", \"morphology\": {\"bodies\": {\"tail4\": "
        + "{\"length\": {\"bounds\": [0.1, 2]}}}}}");
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(scene(derived, null)), app.statusLine().lastError());
    Files.writeString(base, tadpole.replace("\"box\": [0.5, 0.25]", "\"box\": [0.6, 0.25]"));
    assertTrue(app.checkFiles());
    assertNull(app.fileError());
    assertEquals(0.6, ((ShapeSpec.Box) app.simulation().scene().parts().get(0).spec().bodies().get(0).shape())
        .width(), 0);
  }

  @Test
  void anOptimizedBodyFromAParameterFileIsTheBodyTheWindowBuilds() throws Exception {
    CharacterSpec c = TestFiles.character("tadpoleBody");
    double[] x = new double[c.layout().size()];
    x[c.layout().indexOf("body.tail4.length")] = 1.5; // a long last segment, the others shrink to hold the area
    x[c.layout().indexOf("body.tail4.width")] = 0.5;
    Path params = dir.resolve("long.csv");
    ParameterFile.write(params, c.layout(), x, Map.of("character", "tadpoleBody"));
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(app.registry().forFile(params, "tadpole", "default")), app.statusLine().lastError());
    Swimmer s = app.simulation().episode().swimmer();
    BodyPlan plan = c.bodyPlan(x);
    assertEquals(plan.area(), s.plan().area(), 0);
    double length = ((ShapeSpec.Box) plan.body("tail4").shape()).width();
    assertTrue(length > 0.9, "tail4 is longer than the file's 0.5: " + length);
    PolygonShape built = (PolygonShape) s.body(4).getFixtureList().getShape();
    assertEquals((float) (length / 2), Math.abs(built.getVertex(0).x), 1e-6, "the world has the optimized tail");

    // An impossible body in the file: one line naming the file, the line and the slot; the scene stays.
    x[c.layout().indexOf("body.tail4.width")] = 8; // 0.9 m wide: still 0.36 m once the area is held
    Path bad = dir.resolve("wide.csv");
    ParameterFile.write(bad, c.layout(), x, Map.of("character", "tadpoleBody"));
    int line = Files.readAllLines(bad).indexOf("31,body.tail4.width,8.0") + 1;
    assertFalse(app.openParameters(bad));
    String error = app.statusLine().lastError();
    assertTrue(error.startsWith(bad + ":" + line + ": body.tail4.width: "), error);
    assertEquals(1, app.statusLine().lastError().lines().count());
    assertSame(s, app.simulation().episode().swimmer(), "the old scene stays");
  }
}
