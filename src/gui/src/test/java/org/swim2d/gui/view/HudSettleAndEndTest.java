package org.swim2d.gui.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.Episode;
import org.swim2d.gui.TestFiles;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.scene.ScenePart;
import org.swim2d.gui.sim.HudState;
import org.swim2d.gui.ui.SwimApp;

/**
 * The HUD of an experiment of requirements (the eel: 2 s of settling, 12 s in all) before its settle time and past
 * its episode's end, through the window's own classes, headless.
 */
class HudSettleAndEndTest {
  @TempDir Path dir;

  private static String text(HudState h) {
    List<HudRenderer.Line> lines = new ArrayList<>();
    HudRenderer.scoreLines(h, lines);
    return String.join("\n", lines.stream().map(HudRenderer.Line::text).toList());
  }

  @Test
  void hudDuringSettleShowsNoNanSpeedNorAViolationOf400() {
    SwimApp app = eel();
    for (int k = 0; k < 60; k++) { // 1 s of the 2 s settle
      app.playback().stepOnce();
    }
    String shown = text(app.simulation().hud());
    assertEquals("settling until 2 s: nothing scored yet  (default)", shown);
    assertFalse(shown.contains("NaN") || shown.contains("400"), shown);
  }

  @Test
  void pastTheEpisodesEndTheHudShowsTheEndsRequirementsNotACountSoFar() {
    SwimApp app = eel();
    long steps = Episode.stepsFor(12, app.simulation().episode().dt());
    for (long k = 0; k < steps + 300; k++) { // 5 s past the end, as a window left running
      app.playback().stepOnce();
    }
    HudState h = app.simulation().hud();
    assertNotNull(h.atEnd());
    String shown = text(h);
    assertFalse(shown.contains("so far"), shown);
    assertTrue(shown.startsWith("requirements: "), shown);
    assertTrue(shown.lines().findFirst().orElseThrow().endsWith(" held at the end (12 s)"), shown);
    List<HudRenderer.Line> end = new ArrayList<>();
    HudRenderer.goalLines(h.atEnd().goals(), "at the end (12 s)", end);
    assertEquals(String.join("\n", end.stream().map(HudRenderer.Line::text).toList()), shown,
        "the end's own requirements and objective, what swim-optimize evaluate prints");
  }

  private SwimApp eel() {
    Path file = TestFiles.params(dir, "eel", "default", 4);
    SwimApp app = new SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(Scene.of("t", "Opened", List.of(new ScenePart("eel", "default", file, null)),
        CameraHint.DEFAULT)), app.statusLine().lastError());
    app.playback().setPaused(true);
    return app;
  }
}
