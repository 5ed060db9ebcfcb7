package org.swim2d.physics;

import java.util.Arrays;
import org.jbox2d.callbacks.ContactFilter;
import org.jbox2d.callbacks.DebugDraw;
import org.jbox2d.callbacks.TreeCallback;
import org.jbox2d.callbacks.TreeRayCastCallback;
import org.jbox2d.collision.AABB;
import org.jbox2d.collision.RayCastInput;
import org.jbox2d.collision.broadphase.BroadPhaseStrategy;
import org.jbox2d.common.Color3f;
import org.jbox2d.common.Settings;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.Fixture;
import org.jbox2d.dynamics.World;

/**
 * A JBox2D broad phase that does no work for fixtures that can collide with nothing, which is every fixture of a
 * swimmer (group index -1, category and mask bits 0).
 *
 * <p>JBox2D 2.2.1.1's {@code DynamicTree.moveProxy} tests containment the wrong way round, so every moving proxy
 * is taken out of the tree, put back and queried for pairs every step; the pairs are then sorted and each is
 * thrown away by the contact filter. That was about half of an episode (docs/performance.md). Here every proxy
 * keeps its fat AABB in a flat array, updated exactly as the stock tree updates it, and a move reports a new pair
 * candidate only for a fixture that could collide. Queries and ray casts scan the array, so picking bodies,
 * drawing fat AABBs and fixtures that do collide (the GUI's bombs) keep working.
 *
 * <p>The simulation is the same bit for bit: a world of non-colliding fixtures never has a contact either way,
 * and contacts are the only thing the broad phase feeds. Fixtures that can collide still get every pair the
 * stock tree would give, but possibly in another order, so their contacts may be created in another order than
 * in a stock world. A linear scan per query makes this broad phase O(n^2) for many colliding fixtures: it is for
 * worlds of a few dozen bodies.
 *
 * @implNote Not thread-safe; one instance per world, {@link #attach attached} right after the world is built.
 */
public final class QuietBroadPhase implements BroadPhaseStrategy {
  private AABB[] fat = new AABB[16];
  private Object[] userData = new Object[16];
  private Fixture[] fixtures = new Fixture[16];
  private boolean[] live = new boolean[16];
  private int[] free = new int[16];
  private int freeCount;
  private int capacity;
  private int insertions;
  private World world;

  private final AABB segment = new AABB();
  private final RayCastInput subInput = new RayCastInput();
  private final Vec2[] drawCorners = {new Vec2(), new Vec2(), new Vec2(), new Vec2()};
  private final Color3f drawColor = new Color3f(0.9f, 0.3f, 0.9f);

  /** The world whose fixtures and contact filter decide which proxies can collide. */
  public void attach(World w) {
    this.world = w;
  }

  @Override
  public int createProxy(AABB aabb, Object data) {
    int id;
    if (freeCount > 0) {
      id = free[--freeCount];
    } else {
      if (capacity == fat.length) {
        int n = 2 * capacity;
        fat = Arrays.copyOf(fat, n);
        userData = Arrays.copyOf(userData, n);
        fixtures = Arrays.copyOf(fixtures, n);
        live = Arrays.copyOf(live, n);
        free = Arrays.copyOf(free, n);
      }
      id = capacity++;
      fat[id] = new AABB();
    }
    AABB f = fat[id];
    f.lowerBound.x = aabb.lowerBound.x - Settings.aabbExtension;
    f.lowerBound.y = aabb.lowerBound.y - Settings.aabbExtension;
    f.upperBound.x = aabb.upperBound.x + Settings.aabbExtension;
    f.upperBound.y = aabb.upperBound.y + Settings.aabbExtension;
    userData[id] = data;
    fixtures[id] = null; // resolved at the first move: JBox2D links proxy and fixture after createProxy returns
    live[id] = true;
    insertions++;
    return id;
  }

  @Override
  public void destroyProxy(int id) {
    live[id] = false;
    userData[id] = null;
    fixtures[id] = null;
    free[freeCount++] = id;
  }

  /**
   * Updates the fat AABB as {@code DynamicTree.moveProxy} does (its reversed containment test included) and
   * returns whether the broad phase should look for new pairs of this proxy: only if its fixture can collide.
   */
  @Override
  public boolean moveProxy(int id, AABB aabb, Vec2 displacement) {
    AABB f = fat[id];
    if (f.lowerBound.x > aabb.lowerBound.x && f.lowerBound.y > aabb.lowerBound.y
        && aabb.upperBound.x > f.upperBound.x && aabb.upperBound.y > f.upperBound.y) {
      return false;
    }
    f.lowerBound.x = aabb.lowerBound.x - Settings.aabbExtension;
    f.lowerBound.y = aabb.lowerBound.y - Settings.aabbExtension;
    f.upperBound.x = aabb.upperBound.x + Settings.aabbExtension;
    f.upperBound.y = aabb.upperBound.y + Settings.aabbExtension;
    float dx = displacement.x * Settings.aabbMultiplier;
    float dy = displacement.y * Settings.aabbMultiplier;
    if (dx < 0.0f) {
      f.lowerBound.x += dx;
    } else {
      f.upperBound.x += dx;
    }
    if (dy < 0.0f) {
      f.lowerBound.y += dy;
    } else {
      f.upperBound.y += dy;
    }
    insertions++;
    return canCollide(id);
  }

  /** False only if the proxy's fixture cannot pass the world's (stock) contact filter with any fixture. */
  private boolean canCollide(int id) {
    if (world == null) {
      return true;
    }
    ContactFilter filter = world.getContactManager().m_contactFilter;
    if (filter == null || filter.getClass() != ContactFilter.class) {
      return true; // no filter lets everything collide; a custom one may ignore the bits
    }
    Fixture fixture = fixtures[id];
    if (fixture == null) {
      fixture = findFixture(userData[id]);
      if (fixture == null) {
        return true;
      }
      fixtures[id] = fixture;
    }
    org.jbox2d.dynamics.Filter bits = fixture.m_filter;
    // ContactFilter.shouldCollide: a shared positive group always collides, else both bit tests must pass.
    return bits.groupIndex > 0 || (bits.categoryBits != 0 && bits.maskBits != 0);
  }

  private Fixture findFixture(Object proxy) {
    for (Body b = world.getBodyList(); b != null; b = b.getNext()) {
      for (Fixture f = b.getFixtureList(); f != null; f = f.getNext()) {
        for (int k = 0; k < f.m_proxyCount; k++) {
          if (f.m_proxies[k] == proxy) {
            return f;
          }
        }
      }
    }
    return null;
  }

  @Override
  public Object getUserData(int id) {
    return userData[id];
  }

  @Override
  public AABB getFatAABB(int id) {
    return fat[id];
  }

  @Override
  public void query(TreeCallback callback, AABB aabb) {
    for (int id = 0; id < capacity; id++) {
      if (live[id] && AABB.testOverlap(fat[id], aabb) && !callback.treeCallback(id)) {
        return;
      }
    }
  }

  /** As {@code DynamicTree.raycast}, over the flat array (the nearest hit is the same; the visiting order is not). */
  @Override
  public void raycast(TreeRayCastCallback callback, RayCastInput input) {
    float p1x = input.p1.x;
    float p1y = input.p1.y;
    float p2x = input.p2.x;
    float p2y = input.p2.y;
    float rx = p2x - p1x;
    float ry = p2y - p1y;
    float len = (float) Math.sqrt(rx * rx + ry * ry);
    if (len == 0) {
      return;
    }
    rx /= len;
    ry /= len;
    float vx = -ry;
    float vy = rx;
    float absVx = Math.abs(vx);
    float absVy = Math.abs(vy);
    float maxFraction = input.maxFraction;
    setSegment(p1x, p1y, p2x, p2y, maxFraction);
    for (int id = 0; id < capacity; id++) {
      if (!live[id]) {
        continue;
      }
      AABB box = fat[id];
      if (!AABB.testOverlap(box, segment)) {
        continue;
      }
      float cx = (box.lowerBound.x + box.upperBound.x) * .5f;
      float cy = (box.lowerBound.y + box.upperBound.y) * .5f;
      float hx = (box.upperBound.x - box.lowerBound.x) * .5f;
      float hy = (box.upperBound.y - box.lowerBound.y) * .5f;
      float separation = Math.abs(vx * (p1x - cx) + vy * (p1y - cy)) - (absVx * hx + absVy * hy);
      if (separation > 0.0f) {
        continue;
      }
      subInput.p1.set(p1x, p1y);
      subInput.p2.set(p2x, p2y);
      subInput.maxFraction = maxFraction;
      float value = callback.raycastCallback(subInput, id);
      if (value == 0.0f) {
        return;
      }
      if (value > 0.0f) {
        maxFraction = value;
        setSegment(p1x, p1y, p2x, p2y, maxFraction);
      }
    }
  }

  private void setSegment(float p1x, float p1y, float p2x, float p2y, float maxFraction) {
    float tx = (p2x - p1x) * maxFraction + p1x;
    float ty = (p2y - p1y) * maxFraction + p1y;
    segment.lowerBound.set(Math.min(p1x, tx), Math.min(p1y, ty));
    segment.upperBound.set(Math.max(p1x, tx), Math.max(p1y, ty));
  }

  /** There is no tree: height 0 while empty, else 1 (all proxies are leaves of one level). */
  @Override
  public int computeHeight() {
    return capacity - freeCount > 0 ? 1 : 0;
  }

  @Override
  public int getHeight() {
    return computeHeight();
  }

  @Override
  public int getMaxBalance() {
    return 0;
  }

  @Override
  public float getAreaRatio() {
    return 1;
  }

  /** Fat-AABB updates so far (the stock tree counts its re-insertions). */
  @Override
  public int getInsertionCount() {
    return insertions;
  }

  /** Draws every proxy's fat AABB. */
  @Override
  public void drawTree(DebugDraw draw) {
    for (int id = 0; id < capacity; id++) {
      if (live[id]) {
        fat[id].getVertices(drawCorners);
        draw.drawPolygon(drawCorners, 4, drawColor);
      }
    }
  }
}
