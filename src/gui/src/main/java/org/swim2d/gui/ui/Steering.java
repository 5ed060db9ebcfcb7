package org.swim2d.gui.ui;

import java.nio.file.Path;
import org.jbox2d.common.Vec2;
import org.swim2d.control.base.InputException;
import org.swim2d.control.load.PathReader;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.gui.sim.Simulation;

/**
 * Steering the first character (docs/steering.md): to a clicked target, along a loaded path, or along it with
 * switched manoeuvre strokes. A path (and its strokes) is kept across resets and reloads until steering stops.
 */
public final class Steering {
  private static final String NO_BALANCE = ": this character has no balance layer to steer (docs/steering.md)";

  private final SwimApp app;
  private PathSpec path;
  /** The switched strokes the loaded path is swum with, or null for set-points. */
  private ManoeuvreStrokes strokes;

  Steering(SwimApp app) {
    this.app = app;
  }

  /** {@code s} following the loaded path, if one is loaded and its first character can be steered. */
  Simulation steered(Simulation s) {
    if (path != null && !follow(s, path, strokes)) {
      path = null;
      strokes = null;
    }
    return s;
  }

  private static boolean follow(Simulation s, PathSpec p, ManoeuvreStrokes with) {
    return with != null ? s.followSwitched(p, with.vectors()) : s.followPath(p);
  }

  /**
   * A click in the water: the first character swims to {@code p} (a drag moves the target). Says why in the
   * status line if it cannot be steered.
   */
  public boolean steerTo(Vec2 p) {
    Simulation sim = app.simulation();
    if (!sim.scene().parts().isEmpty() && !sim.inWater(p.y)) {
      return false; // a click in the air (to focus the view, say) sets nothing
    }
    if (!sim.steerTo(p.x, p.y)) {
      app.statusLine().set(sim.scene().parts().isEmpty() ? "nothing to steer"
          : "this character has no balance layer to steer (docs/steering.md)");
      return false;
    }
    path = null;
    strokes = null;
    app.statusLine().set(null);
    return true;
  }

  /** Reads a path file and follows it from the start (kept across resets and reloads, until steering stops). */
  public boolean loadPath(Path file) {
    PathSpec p;
    try {
      p = PathReader.read(file);
    } catch (InputException e) {
      app.statusLine().error(e.getMessage());
      return false;
    }
    Simulation sim = app.simulation();
    if (!follow(sim, p, strokes)) {
      app.statusLine().error(sim.scene().scene().name() + NO_BALANCE);
      return false;
    }
    path = p;
    started();
    return true;
  }

  /**
   * Steers with switched manoeuvre strokes: {@code cruise} is the cruise stroke's parameter file and the others
   * are its siblings ({@link ManoeuvreStrokes#read}); along the loaded path, else the course experiment's own,
   * from the start, as {@code swim-optimize follow --strokes} swims it. A bad file is one line in the status.
   */
  public boolean loadStrokes(Path cruise) {
    Simulation sim = app.simulation();
    if (sim.scene().parts().isEmpty()) {
      app.statusLine().error("nothing to steer");
      return false;
    }
    ManoeuvreStrokes read;
    try {
      read = ManoeuvreStrokes.read(cruise, sim.scene().parts().get(0).spec().layout());
    } catch (InputException e) {
      app.statusLine().error(e.getMessage());
      return false;
    }
    ExperimentSpec own = sim.scene().parts().get(0).experiment();
    PathSpec p = path != null ? path : own.isCourse() ? own.path() : null;
    if (p == null) {
      app.statusLine().error("load a path first (L): switched strokes follow a path");
      return false;
    }
    if (!follow(sim, p, read)) {
      app.statusLine().error(sim.scene().scene().name() + NO_BALANCE);
      return false;
    }
    path = p;
    strokes = read;
    app.statusLine().set("switched strokes " + read.prefix() + "_cruise/climb/dive/turn");
    started();
    return true;
  }

  /** The episode started again at the path's start: show it there now, paused or not. */
  private void started() {
    app.playback().restartClock();
    app.display().followCamera();
    app.changed();
  }

  /** Stops steering: the first character goes back to its experiment's set-point. */
  public void stopSteering() {
    path = null;
    strokes = null;
    app.simulation().stopSteering();
    app.changed();
  }

  /** The path followed across resets, or null. */
  public PathSpec path() {
    return path;
  }
}
