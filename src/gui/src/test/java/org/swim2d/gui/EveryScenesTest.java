package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.SceneLoader;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.sim.Simulation;
import org.swim2d.gui.view.Camera;
import org.swim2d.gui.view.DrawOptions;
import org.swim2d.gui.view.FrameRenderer;
import org.swim2d.gui.view.Overlay;

/**
 * Every scene the window lists loads (or says in one line why not), steps, and draws with every layer on,
 * headless: the whole scene list, including characters added later.
 */
class EveryScenesTest {
  @Test
  void everySceneLoadsStepsAndDraws() {
    SceneRegistry registry = new SceneRegistry(TestFiles.paths());
    SceneLoader loader = new SceneLoader(TestFiles.paths().library());
    DrawOptions all = new DrawOptions();
    all.dragVectors = true;
    all.liftVectors = true;
    all.submerged = true;
    all.buoyancy = true;
    all.stats = true;
    all.help = true;
    FrameRenderer renderer = new FrameRenderer();
    int loaded = 0;
    for (Scene scene : registry.scan()) {
      SceneLoader.Outcome o = loader.tryLoad(scene);
      if (!o.ok()) {
        assertEquals(1, o.error().lines().count(), scene.name() + ": " + o.error());
        continue;
      }
      loaded++;
      Simulation sim = new Simulation(o.scene(), EpisodeSettings.defaults());
      sim.setFluid(sim.settings().fluid().withLiftCoefficient(0.5));
      for (int k = 0; k < 30; k++) {
        sim.step();
      }
      Camera cam = new Camera(scene.camera());
      cam.setViewport(240, 160);
      BufferedImage img = renderer.image(sim, cam, all, new Overlay(scene.name(), true, true, 2, 60, "status"));
      assertEquals(240, img.getWidth(), scene.name());
      assertTrue(sim.hud().time() > 0, scene.name());
    }
    assertTrue(loaded >= 10, "scenes loaded: " + loaded);
    assertEquals(CameraHint.DEFAULT, registry.forCharacter("tadpole", null).camera());
  }
}
