package org.swim2d.physics;

import java.util.Objects;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;

/**
 * A JBox2D world with the fluid and a fixed-step clock, stepped in the original's order (docs/original.md
 * section 1): {@link #applyFluidForces()}, then the controllers' torques (done by the caller), then
 * {@link #stepWorld()}, which also clears the forces; a control step of {@code substeps} physics steps repeats the
 * three once per physics step.
 *
 * <pre>{@code
 * SwimWorld w = new SwimWorld(WorldSettings.defaults(), FluidParams.water());
 * Body box = w.createBody(def, shape, 0.5f, true);
 * for (int k = 0; k < 600; k++) {
 *   w.applyFluidForces();
 *   // controller torques here
 *   w.stepWorld();
 * }
 * }</pre>
 *
 * @implNote Not thread-safe; separate instances may be stepped on separate threads (no edge or chain shapes take
 *     part in contacts, because nothing collides).
 */
public final class SwimWorld {
  private final World world;
  private final FluidController fluid;
  private final Vec2 gravity = new Vec2();
  private WorldSettings settings;
  private long steps;
  private double time;
  private boolean released;
  private double dt; // settings.dt(), kept: the episode asks for it several times a step
  private double physicsDt; // settings.physicsDt(), what one stepWorld() integrates

  public SwimWorld(WorldSettings settings, FluidParams fluid) {
    this.settings = Objects.requireNonNull(settings, "settings");
    // The stock DynamicTree would re-insert, query and sort every fixture every step only to have the contact
    // filter discard each pair; nothing here collides, so the quiet broad phase skips that (same simulation).
    // The World is the one this thread released last, if any, renewed to the state of a new one (RecycledWorld).
    this.world = RecycledWorld.obtain(new Vec2(0, (float) settings.gravityY()));
    this.fluid = new FluidController(Objects.requireNonNull(fluid, "fluid"));
    setSettings(settings);
  }

  public World world() {
    checkLive();
    return world;
  }

  /**
   * Ends this world: destroys its bodies and joints and lets the next SwimWorld built on this thread reuse the
   * JBox2D World (it starts exactly as a new one would). Call it when done with every body, joint and result
   * of this world; afterwards this object may not be used. Optional: a world never released is simply
   * collected.
   */
  public void release() {
    if (!released) {
      released = true;
      RecycledWorld.park(world);
    }
  }

  private void checkLive() {
    if (released) {
      throw new IllegalStateException("this SwimWorld was released");
    }
  }

  public FluidController fluid() {
    return fluid;
  }

  public WorldSettings settings() {
    return settings;
  }

  /** Replaces the settings; gravity and sleeping change now, the rest at the next {@link #stepWorld()}. */
  public void setSettings(WorldSettings s) {
    settings = Objects.requireNonNull(s, "settings");
    dt = s.dt();
    physicsDt = s.physicsDt();
    world.setGravity(gravity.set(0, (float) s.gravityY()));
    world.setAllowSleep(s.allowSleep());
    world.setWarmStarting(s.warmStarting());
    world.setContinuousPhysics(s.continuousCollision());
    fluid.setIntegration(s.integration(), physicsDt);
  }

  /** The control step, s: what a controller and an observer see (dt of the settings). */
  public double dt() {
    return dt;
  }

  /** The physics step, s: what one {@link #stepWorld()} integrates, dt / substeps. */
  public double physicsDt() {
    return physicsDt;
  }

  /** Physics steps per control step. */
  public int substeps() {
    return settings.substeps();
  }

  /** Physics steps taken so far. */
  public long stepCount() {
    return steps;
  }

  /** Simulated time so far: the sum of the physics steps taken, s. */
  public double time() {
    return time;
  }

  /**
   * Creates a body with one fixture that collides with nothing (group index -1, category and mask bits 0, as
   * every fixture of the original; friction 0.2, restitution 0) and registers it with the fluid if
   * {@code inFluid}. The body's type (dynamic or static) comes from {@code def}; the shape is copied.
   *
   * @param density areal density, kg/m^2 (mass = area x density)
   */
  public Body createBody(BodyDef def, Shape shape, float density, boolean inFluid) {
    checkLive();
    Body body = world.createBody(Objects.requireNonNull(def, "def"));
    FixtureDef fixture = new FixtureDef();
    fixture.shape = Objects.requireNonNull(shape, "shape");
    fixture.density = density;
    fixture.friction = 0.2f;
    fixture.restitution = 0;
    fixture.filter.groupIndex = -1;
    fixture.filter.categoryBits = 0;
    fixture.filter.maskBits = 0;
    body.createFixture(fixture);
    if (inFluid) {
      fluid.add(body);
    }
    return body;
  }

  /** Step 1 of a step: buoyancy, drag and lift on every body in the fluid. */
  public void applyFluidForces() {
    checkLive();
    fluid.apply();
  }

  /**
   * Step 3 of a step: re-applies sleeping, warm starting and continuous collision from the settings (as the
   * original's GUI does every frame) and advances the world by one physics step, dt / substeps, with the settings'
   * iterations. JBox2D clears forces and torques at its end, so each physics step needs its own.
   */
  public void stepWorld() {
    checkLive();
    WorldSettings s = settings;
    world.setAllowSleep(s.allowSleep());
    world.setWarmStarting(s.warmStarting());
    world.setContinuousPhysics(s.continuousCollision());
    fluid.lendAddedMass(physicsDt); // the hydrodynamic model's added mass, seen by the joint solver; not the paper's
    world.step((float) physicsDt, s.velocityIterations(), s.positionIterations());
    fluid.integrateAddedMass(physicsDt); // the hydrodynamic model's implicit added mass; nothing in the paper's
    steps++;
    time += physicsDt;
  }

  /**
   * One control step of a scene without controllers: {@link #applyFluidForces()} then {@link #stepWorld()}, once per
   * physics sub-step.
   */
  public void step() {
    for (int k = settings.substeps(); k > 0; k--) {
      applyFluidForces();
      stepWorld();
    }
  }
}
