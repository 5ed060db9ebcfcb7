package org.swim2d.physics;

/**
 * How the JBox2D world is stepped; the defaults are the original's (docs/original.md section 1): 60 Hz, one physics
 * step per step, 8 velocity and 3 position iterations, warm starting, continuous collision and sleeping on, gravity
 * (0, -10).
 *
 * <p>A step of {@code dt = 1 / hz} is what the controllers and observers see (the control step); the world
 * integrates it in {@code substeps} physics steps of {@code dt / substeps} each, as dm_control's swimmer (physics at
 * 500 Hz under a 33 Hz control step) and Box2D v3's sub-stepping do, so that the physics converges while the
 * control rate stays what it is.
 *
 * @param hz                 control steps per simulated second, > 0 (dt = 1 / hz)
 * @param velocityIterations constraint-solver velocity iterations per physics step, >= 1
 * @param positionIterations constraint-solver position iterations per physics step, >= 0
 * @param warmStarting       reuse last step's impulses (JBox2D default on)
 * @param continuousCollision time-of-impact sub-stepping (irrelevant here: nothing collides)
 * @param allowSleep         let resting bodies sleep (a submerged body never rests: the fluid wakes it)
 * @param gravityY           vertical gravity, m/s^2 (negative = down)
 * @param substeps           physics steps per control step, 1 to {@link #MAX_SUBSTEPS}, with {@code hz * substeps}
 *     at most {@link #MAX_PHYSICS_HZ}
 * @param integration        how a physics step integrates the paper's drag (the original's: explicit)
 * @param drive              where the swimmers' drives are evaluated: once per control step (the original's: held)
 *     or at every physics sub-step
 */
public record WorldSettings(double hz, int velocityIterations, int positionIterations, boolean warmStarting,
                            boolean continuousCollision, boolean allowSleep, double gravityY, int substeps,
                            Integration integration, DriveUpdate drive) {
  /** Most physics steps per control step. */
  public static final int MAX_SUBSTEPS = 100;
  /** Highest physics rate, steps per second: beyond it an episode of minutes takes hours. */
  public static final double MAX_PHYSICS_HZ = 10_000;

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
    if (substeps < 1 || substeps > MAX_SUBSTEPS) {
      throw new IllegalArgumentException("substeps must be in [1, " + MAX_SUBSTEPS + "], but was " + substeps);
    }
    if (hz * substeps > MAX_PHYSICS_HZ) {
      throw new IllegalArgumentException("the physics rate hz x substeps must be at most " + (int) MAX_PHYSICS_HZ
          + " Hz, but was " + hz + " x " + substeps);
    }
    java.util.Objects.requireNonNull(integration, "integration");
    java.util.Objects.requireNonNull(drive, "drive");
  }

  /** The original's held drive. */
  public WorldSettings(double hz, int velocityIterations, int positionIterations, boolean warmStarting,
      boolean continuousCollision, boolean allowSleep, double gravityY, int substeps, Integration integration) {
    this(hz, velocityIterations, positionIterations, warmStarting, continuousCollision, allowSleep, gravityY, substeps,
        integration, DriveUpdate.HELD);
  }

  /** The original's explicit drag. */
  public WorldSettings(double hz, int velocityIterations, int positionIterations, boolean warmStarting,
      boolean continuousCollision, boolean allowSleep, double gravityY, int substeps) {
    this(hz, velocityIterations, positionIterations, warmStarting, continuousCollision, allowSleep, gravityY, substeps,
        Integration.EXPLICIT);
  }

  /** One physics step per control step. */
  public WorldSettings(double hz, int velocityIterations, int positionIterations, boolean warmStarting,
      boolean continuousCollision, boolean allowSleep, double gravityY) {
    this(hz, velocityIterations, positionIterations, warmStarting, continuousCollision, allowSleep, gravityY, 1);
  }

  public static WorldSettings defaults() {
    return new WorldSettings(60, 8, 3, true, true, true, -10, 1, Integration.EXPLICIT, DriveUpdate.HELD);
  }

  /** Control step in seconds, 1 / hz. */
  public double dt() {
    return 1.0 / hz;
  }

  /** Physics step in seconds, dt / substeps (dt itself for one sub-step, bit for bit). */
  public double physicsDt() {
    return dt() / substeps;
  }

  /** Physics steps per simulated second, hz x substeps. */
  public double physicsHz() {
    return hz * substeps;
  }

  public WorldSettings withHz(double h) {
    return new WorldSettings(h, velocityIterations, positionIterations, warmStarting, continuousCollision,
        allowSleep, gravityY, substeps, integration, drive);
  }

  public WorldSettings withVelocityIterations(int n) {
    return new WorldSettings(hz, n, positionIterations, warmStarting, continuousCollision, allowSleep, gravityY,
        substeps, integration, drive);
  }

  public WorldSettings withPositionIterations(int n) {
    return new WorldSettings(hz, velocityIterations, n, warmStarting, continuousCollision, allowSleep, gravityY,
        substeps, integration, drive);
  }

  public WorldSettings withWarmStarting(boolean on) {
    return new WorldSettings(hz, velocityIterations, positionIterations, on, continuousCollision, allowSleep,
        gravityY, substeps, integration, drive);
  }

  public WorldSettings withContinuousCollision(boolean on) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, on, allowSleep, gravityY,
        substeps, integration, drive);
  }

  public WorldSettings withAllowSleep(boolean on) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, continuousCollision, on,
        gravityY, substeps, integration, drive);
  }

  public WorldSettings withGravityY(double g) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, continuousCollision,
        allowSleep, g, substeps, integration, drive);
  }

  public WorldSettings withSubsteps(int n) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, continuousCollision,
        allowSleep, gravityY, n, integration, drive);
  }

  public WorldSettings withIntegration(Integration i) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, continuousCollision,
        allowSleep, gravityY, substeps, i, drive);
  }

  public WorldSettings withDrive(DriveUpdate d) {
    return new WorldSettings(hz, velocityIterations, positionIterations, warmStarting, continuousCollision,
        allowSleep, gravityY, substeps, integration, d);
  }
}
