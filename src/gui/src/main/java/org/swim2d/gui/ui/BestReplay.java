package org.swim2d.gui.ui;

import java.util.List;
import java.util.Locale;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.LoadedScene;
import org.swim2d.gui.scene.Palette;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.ScenePart;

/**
 * The scene that replays a running optimization's best candidate so far: each new best replaces the replay once
 * the shown one has swum long enough to judge it, however fast improvements come.
 */
final class BestReplay {
  /** Least time between two replays of a new best, ms (early improvements come many a second). */
  static final int EVERY_MS = 1000;
  /** Simulated seconds a replayed candidate swims before a newer best replaces it. */
  static final double SECONDS = 3;

  private final SwimApp app;
  private Scene scene;
  private CharacterSpec character;
  private ExperimentSpec experiment;
  private double[] pending;
  private double pendingCost;
  private double bestCost = Double.NaN;
  private long lastShown;

  BestReplay(SwimApp app) {
    this.app = app;
  }

  /** A new run of {@code c} in {@code e}, called {@code name}: nothing found yet. */
  void begin(CharacterSpec c, ExperimentSpec e, String name) {
    character = c;
    experiment = e;
    bestCost = Double.NaN;
    pending = null;
    lastShown = 0;
    scene = Scene.of("optimizing " + name, "", List.of(new ScenePart(c.id(), e.name(), null, null)),
        CameraHint.DEFAULT);
  }

  /** The replay's scene (null before the first run). */
  Scene scene() {
    return scene;
  }

  /** The best cost told so far (NaN before the first). */
  double bestCost() {
    return bestCost;
  }

  /** A candidate the search found better than what it had; kept if better than the best told so far. */
  void offer(double cost, double[] x) {
    if (Double.isNaN(bestCost) || cost < bestCost) {
      bestCost = cost;
      pending = x;
      pendingCost = cost;
    }
  }

  /** Shows the newest best if there is one and the replay is due at wall time {@code now} (ms). */
  void showIfDue(long now) {
    if (pending != null && now - lastShown >= EVERY_MS && due()) {
      LoadedScene.Part part = new LoadedScene.Part(character, experiment, pending,
          String.format(Locale.ROOT, "best so far, cost %.6g", pendingCost), Palette.character(0));
      app.show(new LoadedScene(scene, List.of(part)), scene);
      pending = null;
      lastShown = now;
    }
  }

  /** Due when another scene is shown, or the shown candidate has swum {@link #SECONDS} (or its whole episode). */
  private boolean due() {
    if (!app.scene().equals(scene)) {
      return true;
    }
    var sim = app.simulation();
    return sim.pastEnd() || sim.episode().time() >= Math.min(SECONDS, sim.episodeSeconds());
  }
}
