package org.swim2d.physics;

/**
 * How the JBox2D world is stepped; the defaults are the original's (docs/original.md section 1): 60 Hz, 8 velocity
 * and 3 position iterations, warm starting, continuous collision and sleeping on, gravity (0, -10).
 *
 * @param hz                 steps per simulated second, > 0 (dt = 1 / hz)
 * @param velocityIterations constraint-solver velocity iterations per step, >= 1
 * @param positionIterations constraint-solver position iterations per step, >= 0
 * @param warmStarting       reuse last step's impulses (JBox2D default on)
 * @param continuousCollision time-of-impact sub-stepping (irrelevant here: nothing collides)
 * @param allowSleep         let resting bodies sleep (a submerged body never rests: the fluid wakes it)
 * @param gravityY           vertical gravity, m/s^2 (negative = down)
 */
public record WorldSettings(double hz, int velocityIterations, int positionIterations, boolean warmStarting,
                            boolean continuousCollision, boolean allowSleep, double gravityY) {

  public WorldSettings {
    if (!Double.isFinite(hz) || hz <= 0) {
      throw new IllegalArgumentException("hz must be finite and > 0, but was " + hz);
    }
    if (velocityIterations < 1) {
      throw new IllegalArgumentException("velocityIterations must be >= 1, but was " + velocityIterations);
    }
    if (positionIterations < 0) {
      throw new IllegalArgumentException("positionIterations must be >= 0, but was " + positionIterations);
    }
    if (!Double.isFinite(gravityY)) {
      throw new IllegalArgumentException("gravityY must be finite, but was " + gravityY);
    }
  }

  public static WorldSettings defaults() {
    return new WorldSettings(60, 8, 3, true, true, true, -10);
  }

  /** Time step in seconds, 1 / hz. */
  public double dt() {
    return 1.0 / hz;
  }

  public WorldSettings withHz(double h) {
    return new WorldSettings(h, velocityIterations, positionIterations, warmStarting, continuousCollision,
        allowSleep, gravityY);
  }

  public WorldSettings withVelocityIterations(int n) {
    return new WorldSettings(hz, n, positionIterations, warmStarting, continuousCollision, allowSleep, gravityY);
  }

  public WorldSettings withPositionIterations(int n) {
    return new WorldSettings(hz, velocityIterations, n, warmStarting, continuousCollision, allowSleep, gravityY);
  }

  public WorldSettings withWarmStarting(boolean on) {
    return new WorldSettings(hz, velocityIterations, positionIterations, on, continuousCollision, allowSleep,
        gravityY);
  }

  public WorldSettings withContinuousCollision(boolean on) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, on, allowSleep, gravityY);
  }

  public WorldSettings withAllowSleep(boolean on) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, continuousCollision, on,
        gravityY);
  }

  public WorldSettings withGravityY(double g) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, continuousCollision,
        allowSleep, g);
  }
}
