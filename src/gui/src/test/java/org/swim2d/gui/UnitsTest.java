package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyType;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.gui.record.Recorder;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.SceneLoader;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.sim.PlaybackClock;
import org.swim2d.gui.sim.Simulation;
import org.swim2d.gui.ui.FloatControlProbe;
import org.swim2d.gui.view.Camera;
import org.swim2d.gui.view.DrawOptions;
import org.swim2d.gui.view.FrameRenderer;
import org.swim2d.gui.view.Overlay;

/** The small parts: camera, playback clock, float control, hands on the world, recorder. All headless. */
class UnitsTest {
  @TempDir Path dir;

  @Test
  void cameraZoomKeepsThePointUnderTheCursor() {
    Camera cam = new Camera(CameraHint.DEFAULT);
    cam.setViewport(700, 500);
    assertEquals(350, cam.screenX(0), 1e-9);
    assertEquals(250, cam.screenY(10), 1e-9);
    double wx = cam.worldX(100);
    double wy = cam.worldY(400);
    cam.zoomAt(100, 400, 1.05);
    assertEquals(wx, cam.worldX(100), 1e-9);
    assertEquals(wy, cam.worldY(400), 1e-9);
    assertEquals(105, cam.scale(), 1e-9);
    cam.pan(50, 0);
    assertEquals(wx, cam.worldX(150), 1e-9, "the world moves with the mouse");
  }

  @Test
  void playbackSpeedScalesStepsNotTheirLength() {
    PlaybackClock clock = new PlaybackClock();
    double dt = 1 / 60.0;
    int total = 0;
    for (int k = 0; k < 60; k++) {
      total += clock.stepsFor(1 / 60.0, dt);
    }
    assertEquals(60, total, 1);
    clock.setSpeed(8);
    clock.clear();
    assertEquals(8, clock.stepsFor(1 / 60.0, dt));
    clock.setSpeed(0.25);
    clock.clear();
    total = 0;
    for (int k = 0; k < 60; k++) {
      total += clock.stepsFor(1 / 60.0, dt);
    }
    assertEquals(15, total, 1);
  }

  @Test
  void floatControlKeepsExactValues() {
    assertEquals(List.of(0.7, 0.7123, 2.0), FloatControlProbe.typed(0, 100, List.of(0.7, 0.7123, 2.0)));
    assertEquals(List.of(5.0), FloatControlProbe.typed(0, 5, List.of(9.0)), "clamped to the range");
  }

  @Test
  void handsGrabToggleAndBomb() {
    var scene = new SceneLoader(TestFiles.paths().library())
        .load(new SceneRegistry(TestFiles.paths()).forCharacter("paddle", null));
    Simulation sim = new Simulation(scene, EpisodeSettings.defaults());
    Body deck = sim.episode().swimmer().root();
    Vec2 p = deck.getPosition().clone();
    assertTrue(sim.interaction().grab(p));
    sim.interaction().drag(new Vec2(p.x, p.y + 3));
    for (int k = 0; k < 30; k++) {
      sim.step();
    }
    assertTrue(deck.getPosition().y > p.y + 1, "pulled up: " + deck.getPosition());
    sim.interaction().release();
    assertNull(sim.interaction().grabbed());
    assertNotNull(sim.interaction().toggleStatic(deck.getPosition()));
    assertEquals(BodyType.STATIC, deck.getType());
    sim.interaction().toggleStatic(deck.getPosition());
    assertEquals(BodyType.DYNAMIC, deck.getType());
    sim.interaction().launchRandomBomb(new Random(1), 0);
    assertEquals(1, sim.interaction().bombs().size());
    for (int k = 0; k < 120; k++) {
      sim.step();
    }
    assertEquals(0, sim.interaction().bombs().size(), "fallen bombs are removed");
  }

  @Test
  void recorderWritesPngFramesAndAGif() throws Exception {
    var scene = new SceneLoader(TestFiles.paths().library())
        .load(new SceneRegistry(TestFiles.paths()).forCharacter("tadpole", null));
    Simulation sim = new Simulation(scene, EpisodeSettings.defaults());
    Camera cam = new Camera(CameraHint.DEFAULT);
    cam.setViewport(200, 120);
    FrameRenderer renderer = new FrameRenderer();
    Path folder = dir.resolve("new/folder");
    Recorder rec = new Recorder(folder, "tadpole run", 2, 3);
    for (int k = 0; k < 5; k++) {
      sim.step();
      rec.capture(renderer.image(sim, cam, new DrawOptions(), Overlay.offline("t")));
    }
    assertEquals(5, rec.stop());
    try (var files = Files.list(folder)) {
      assertEquals(5, files.filter(f -> f.toString().endsWith(".png")).count());
    }
    // A second recording of the same scene into the same folder replaces none of the first's files.
    byte[] firstGif = Files.readAllBytes(folder.resolve("tadpole_run.gif"));
    Recorder again = new Recorder(folder, "tadpole run", 2, 3);
    again.capture(renderer.image(sim, cam, new DrawOptions(), Overlay.offline("t")));
    assertEquals(1, again.stop());
    assertTrue(Files.isRegularFile(folder.resolve("tadpole_run-2_00000.png")));
    assertTrue(Files.isRegularFile(folder.resolve("tadpole_run-2.gif")));
    org.junit.jupiter.api.Assertions.assertArrayEquals(firstGif, Files.readAllBytes(folder.resolve("tadpole_run.gif")));
    BufferedImage first = ImageIO.read(folder.resolve("tadpole_run_00000.png").toFile());
    assertEquals(200, first.getWidth());
    try (ImageInputStream in = ImageIO.createImageInputStream(folder.resolve("tadpole_run.gif").toFile())) {
      ImageReader reader = ImageIO.getImageReaders(in).next();
      reader.setInput(in);
      assertEquals(3, reader.getNumImages(true), "frames 0, 2 and 4");
    }
  }

  @Test
  void windowRecordingWritesIntoANewFolderAndStopsOnPause() throws Exception {
    var app = new org.swim2d.gui.ui.SwimApp(new SceneRegistry(TestFiles.paths()));
    assertTrue(app.load(app.registry().forCharacter("tadpole", null)));
    app.display().camera().setViewport(160, 100);
    Path folder = dir.resolve("rec/a/b");
    assertTrue(app.recording().start(folder));
    for (int k = 0; k < 6; k++) {
      app.playback().tick(1 / 60.0);
    }
    app.playback().setPaused(true);
    assertTrue(!app.recording().active(), "pausing stops the recording, as in the original");
    try (var files = Files.list(folder)) {
      assertEquals(6, files.filter(f -> f.toString().endsWith(".png")).count());
    }
    assertTrue(Files.size(folder.resolve("tadpole.gif")) > 0);
    assertTrue(app.statusLine().text().startsWith("recorded 6 frames"), app.statusLine().text());
  }
}
