package org.swim2d.physics;

import java.lang.reflect.Field;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.ContactManager;
import org.jbox2d.dynamics.World;
import org.jbox2d.pooling.normal.DefaultWorldPool;

/**
 * A JBox2D {@link World} on the {@link QuietBroadPhase} that can be emptied and handed to the next
 * {@link SwimWorld} built on the same thread, in the state of a new one.
 *
 * <p>Why: a new {@code World} builds two islands whose contact solvers preallocate 256 position and 256 velocity
 * constraints each, about 0.8 MB and a sixth of a paddle episode (docs/performance.md), for contacts swim2d never
 * has. What a used world keeps after its bodies are destroyed is scratch (the islands, the contact solvers, the
 * pool's stacks: always written before they are read), plus a few fields that {@link #renew} puts back as the
 * constructor sets them: a new contact manager and broad phase (so proxy ids start again at 0), the flags,
 * the previous step's inverse time step (0: the first step of a new world does not scale warm-start impulses),
 * no listeners and no debug draw. The bit-for-bit equality with a new world is tested ({@code SwimWorldTest}) and
 * checked by the bench's fingerprint.
 */
final class RecycledWorld extends World {
  private static final ThreadLocal<RecycledWorld> PARKED = new ThreadLocal<>();
  private static final Field INV_DT0 = invDt0();

  private RecycledWorld(Vec2 gravity, QuietBroadPhase broadPhase) {
    super(gravity, new DefaultWorldPool(WORLD_POOL_SIZE, WORLD_POOL_CONTAINER_SIZE), broadPhase);
    broadPhase.attach(this);
  }

  /** The world this thread parked last, renewed, or a new one. */
  static World obtain(Vec2 gravity) {
    RecycledWorld w = PARKED.get();
    if (w == null) {
      return new RecycledWorld(gravity, new QuietBroadPhase());
    }
    PARKED.remove();
    w.renew(gravity);
    return w;
  }

  /**
   * Destroys every body (and so every joint and fixture) of {@code world} and parks it for the next
   * {@link #obtain} on this thread; the caller must not touch it again. Does nothing for other worlds, a locked
   * one, or if the JVM does not allow resetting the last time step.
   */
  static void park(World world) {
    if (!(world instanceof RecycledWorld w) || INV_DT0 == null || w.isLocked()) {
      return;
    }
    for (Body b = w.getBodyList(); b != null; ) {
      Body next = b.getNext();
      w.destroyBody(b);
      b = next;
    }
    if (w.getBodyCount() == 0 && w.getJointCount() == 0 && w.getContactCount() == 0) {
      PARKED.set(w);
    }
  }

  private void renew(Vec2 gravity) {
    QuietBroadPhase broadPhase = new QuietBroadPhase();
    m_contactManager = new ContactManager(this, broadPhase);
    broadPhase.attach(this);
    m_flags = CLEAR_FORCES;
    try {
      INV_DT0.setFloat(this, 0f);
    } catch (IllegalAccessException e) {
      throw new IllegalStateException(e); // cannot happen: park() checked the field is accessible
    }
    setGravity(gravity);
    setAllowSleep(true);
    setWarmStarting(true);
    setContinuousPhysics(true);
    setSubStepping(false);
    setDestructionListener(null);
    setDebugDraw(null);
  }

  private static Field invDt0() {
    try {
      Field f = World.class.getDeclaredField("m_inv_dt0");
      f.setAccessible(true);
      return f;
    } catch (ReflectiveOperationException | RuntimeException e) {
      return null; // no recycling: every SwimWorld gets a new World
    }
  }
}
