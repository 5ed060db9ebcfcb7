package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.SceneLoader;
import org.swim2d.gui.scene.ScenePart;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.ui.SwimApp;

/**
 * A bad parameter or character file gives the one line the error dialog shows (headless: no dialog parent), and
 * the current scene keeps running.
 */
class BadFileTest {
  @TempDir Path dir;

  private SwimApp tadpoleApp() {
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(app.registry().forCharacter("tadpole", null)), app.statusLine().lastError());
    return app;
  }

  @Test
  void badParameterFileShowsOneLineAndKeepsTheScene() throws Exception {
    SwimApp app = tadpoleApp();
    Scene before = app.scene();
    for (int k = 0; k < 30; k++) {
      app.playback().tick(1 / 60.0);
    }
    long steps = app.simulation().episode().steps();
    Path bad = dir.resolve("tadpole_bad.csv");
    Files.writeString(bad, "0.1,\n0.2,\nnot-a-number,\n");
    assertFalse(app.openParameters(bad));
    String message = app.statusLine().lastError();
    assertEquals(1, message.lines().count(), message);
    assertTrue(message.contains("tadpole_bad.csv"), message);
    assertTrue(message.contains(":3:"), "names the line: " + message);
    assertTrue(message.contains("not-a-number"), message);
    assertEquals(before, app.scene(), "the old scene stays");
    assertEquals(steps, app.simulation().episode().steps(), "and is not reset");
    app.playback().tick(1 / 60.0);
    assertTrue(app.simulation().episode().steps() > steps, "and keeps running");
  }

  @Test
  void wrongLengthAndMissingFilesAreOneLineToo() throws Exception {
    SceneLoader loader = new SceneLoader(TestFiles.paths().library());
    Path shortFile = dir.resolve("short.csv");
    Files.writeString(shortFile, "0.1,\n0.2,\n");
    for (Path p : List.of(shortFile, dir.resolve("missing.csv"), dir)) {
      SceneLoader.Outcome o = loader.tryLoad(scene("tadpole", p));
      assertFalse(o.ok());
      assertEquals(1, o.error().lines().count(), o.error());
      assertTrue(o.error().startsWith(p.toString()), o.error());
    }
  }

  @Test
  void badCharacterFileShowsOneLine() throws Exception {
    Path character = dir.resolve("broken.json");
    Files.writeString(character, "{ \"id\": \"broken\", \"root\": \"head\",\n  \"bodies\": [ { \"name\": \"head\" ]\n}\n");
    SwimApp app = tadpoleApp();
    assertFalse(app.load(scene(character.toString(), null)));
    String message = app.statusLine().lastError();
    assertEquals(1, message.lines().count(), message);
    assertTrue(message.contains("broken.json"), message);
    assertFalse(app.load(scene("noSuchCharacter", null)));
    String error = app.statusLine().lastError();
    assertTrue(error.contains("unknown character 'noSuchCharacter'"), error);
    assertEquals("tadpole", app.simulation().scene().parts().get(0).spec().id());
  }

  private static Scene scene(String character, Path params) {
    return Scene.of("test", SceneRegistry.OPENED, List.of(new ScenePart(character, "default", params, null)),
        CameraHint.DEFAULT);
  }
}
