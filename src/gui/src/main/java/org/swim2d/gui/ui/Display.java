package org.swim2d.gui.ui;

import java.awt.image.BufferedImage;
import org.swim2d.control.base.Legacy;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.sim.Simulation;
import org.swim2d.gui.view.Camera;
import org.swim2d.gui.view.DrawOptions;
import org.swim2d.gui.view.FrameRenderer;
import org.swim2d.gui.view.Overlay;

/**
 * What the window shows of the simulation: the camera, the drawing options, and the frame with its title and
 * state marks (paused, recording, speed, the status line and a scene file's error).
 */
public final class Display {
  private final SwimApp app;
  private final Camera camera = new Camera(CameraHint.DEFAULT);
  private final DrawOptions draw = new DrawOptions();
  private final FrameRenderer renderer = new FrameRenderer();

  Display(SwimApp app) {
    this.app = app;
  }

  public Camera camera() {
    return camera;
  }

  public DrawOptions draw() {
    return draw;
  }

  public FrameRenderer renderer() {
    return renderer;
  }

  /** Tells the panels that a drawing option changed (the help key). */
  public void drawingChanged() {
    app.changed();
  }

  /** Back to the scene's own view. */
  public void resetCamera() {
    camera.set(app.scene().camera());
    app.changed();
  }

  /** Centres the camera on the characters' mean root x. */
  public void followCamera() {
    var e = app.simulation().episode();
    if (e.swimmerCount() == 0) {
      return;
    }
    double x = 0;
    for (int i = 0; i < e.swimmerCount(); i++) {
      x += e.swimmer(i).root().getPosition().x;
    }
    camera.followX(x / e.swimmerCount());
  }

  /** The current frame as an image of the camera's size, with or without the window's state marks. */
  public BufferedImage frame(boolean marks) {
    return renderer.image(app.simulation(), camera, draw, overlay(marks));
  }

  /** The title (the scene, its parameter file unless the name says it, the legacy switches) and the marks. */
  public Overlay overlay(boolean marks) {
    Simulation sim = app.simulation();
    String name = app.scene().name();
    String source = sim.scene().parts().isEmpty() ? name : sim.scene().parts().get(0).paramsSource();
    String title = name.startsWith(source) || sim.scene().parts().size() > 1 ? name : name + "   [" + source + "]";
    if (!app.legacy().isEmpty()) {
      title += "   legacy: " + Legacy.format(app.legacy());
    }
    Playback playback = app.playback();
    return new Overlay(title, marks && playback.paused(), marks && app.recording().active(), playback.speed(),
        playback.fps(), app.statusLine().text(), app.fileError());
  }
}
