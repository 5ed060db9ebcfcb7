package org.swim2d.gui.ui;

import java.util.Random;
import org.jbox2d.common.Vec2;

/**
 * The mouse's hands in the water, as in the original testbed: grab and drag a body, pin one in place, and bombs
 * (a random one from above, or one aimed by a drag).
 */
public final class Hands {
  private final SwimApp app;
  /** Seeded: the same bombs in the same order every session. */
  private final Random random = new Random(1);

  Hands(SwimApp app) {
    this.app = app;
  }

  /** The world point under screen pixel (sx, sy). */
  public Vec2 toWorld(double sx, double sy) {
    var camera = app.display().camera();
    return new Vec2((float) camera.worldX(sx), (float) camera.worldY(sy));
  }

  public boolean grab(Vec2 p) {
    boolean grabbed = app.simulation().interaction().grab(p);
    if (grabbed) {
      app.simulation().touched();
    }
    return grabbed;
  }

  public void drag(Vec2 p) {
    app.simulation().interaction().drag(p);
  }

  public void release() {
    app.simulation().interaction().release();
  }

  /** Pins the body under {@code p} in place, or frees it. */
  public void toggleStatic(Vec2 p) {
    if (app.simulation().interaction().toggleStatic(p) != null) {
      app.simulation().touched();
    }
  }

  public void launchBomb() {
    app.simulation().interaction().launchRandomBomb(random, (float) app.display().camera().centerX());
  }

  /** A bomb from {@code from}, flying away from {@code to} (the drag's end) at 30 times the drag's length. */
  public void fireBomb(Vec2 from, Vec2 to) {
    app.simulation().interaction().bomb(from, new Vec2(30 * (from.x - to.x), 30 * (from.y - to.y)));
  }
}
