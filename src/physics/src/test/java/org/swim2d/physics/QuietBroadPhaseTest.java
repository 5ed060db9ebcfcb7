package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.jbox2d.callbacks.RayCastCallback;
import org.jbox2d.collision.AABB;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.Fixture;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.joints.RevoluteJointDef;
import org.jbox2d.pooling.normal.DefaultWorldPool;
import org.junit.jupiter.api.Test;

/** The quiet broad phase changes nothing but the work: same bits, same queries, colliding fixtures collide. */
class QuietBroadPhaseTest {

  private static World world(boolean quiet) {
    if (!quiet) {
      return new World(new Vec2(0, -10));
    }
    QuietBroadPhase bp = new QuietBroadPhase();
    World w = new World(new Vec2(0, -10),
        new DefaultWorldPool(World.WORLD_POOL_SIZE, World.WORLD_POOL_CONTAINER_SIZE), bp);
    bp.attach(w);
    return w;
  }

  private static Body box(World w, float x, float y, float hw, float hh, boolean silent, BodyType type) {
    BodyDef def = new BodyDef();
    def.type = type;
    def.position.set(x, y);
    Body b = w.createBody(def);
    PolygonShape s = new PolygonShape();
    s.setAsBox(hw, hh);
    FixtureDef f = new FixtureDef();
    f.shape = s;
    f.density = 1;
    if (silent) {
      f.filter.groupIndex = -1;
      f.filter.categoryBits = 0;
      f.filter.maskBits = 0;
    }
    b.createFixture(f);
    return b;
  }

  /** A five-link chain of overlapping, non-colliding boxes whipped by sine torques: it folds onto itself. */
  private static List<Body> chain(World w) {
    List<Body> links = new ArrayList<>();
    for (int i = 0; i < 5; i++) {
      links.add(box(w, -0.5f * i, 10, 0.3f, 0.1f, true, BodyType.DYNAMIC));
    }
    for (int i = 1; i < 5; i++) {
      RevoluteJointDef j = new RevoluteJointDef();
      j.initialize(links.get(i - 1), links.get(i), new Vec2(-0.5f * i + 0.25f, 10));
      w.createJoint(j);
    }
    return links;
  }

  private static long hash(List<Body> bodies) {
    long h = 1;
    for (Body b : bodies) {
      for (float v : new float[] {b.getPosition().x, b.getPosition().y, b.getAngle(), b.getLinearVelocity().x,
          b.getLinearVelocity().y, b.getAngularVelocity()}) {
        h = h * 1_000_003L + Float.floatToRawIntBits(v);
      }
    }
    return h;
  }

  private static long whip(boolean quiet) {
    World w = world(quiet);
    List<Body> links = chain(w);
    for (int k = 0; k < 600; k++) {
      for (int i = 1; i < links.size(); i++) {
        float tau = (float) (3 * StrictMath.sin(0.2 * k + i));
        links.get(i).applyTorque(tau);
        links.get(i - 1).applyTorque(-tau);
      }
      links.get(0).applyForce(new Vec2(2, 9), links.get(0).getWorldCenter());
      w.step(1 / 60f, 8, 3);
    }
    assertEquals(0, w.getContactCount());
    return hash(links);
  }

  @Test
  void nonCollidingWorldStepsBitIdenticallyToTheStockTree() {
    long stock = whip(false);
    assertEquals(stock, whip(true));
    assertEquals(stock, whip(true));
  }

  @Test
  void collidingFixturesStillCollide() {
    long[] hashes = new long[2];
    for (int q = 0; q < 2; q++) {
      World w = world(q == 1);
      Body ground = box(w, 0, 0, 5, 0.5f, false, BodyType.STATIC);
      Body falling = box(w, 0.3f, 3, 0.5f, 0.5f, false, BodyType.DYNAMIC);
      Body ghost = box(w, 0, 2, 0.5f, 0.5f, true, BodyType.DYNAMIC); // falls through both
      for (int k = 0; k < 180; k++) {
        w.step(1 / 60f, 8, 3);
      }
      assertEquals(1.0, falling.getPosition().y, 0.05, "rests on the ground");
      assertTrue(ghost.getPosition().y < -5, "the non-colliding box falls through");
      hashes[q] = hash(List.of(ground, falling, ghost));
    }
    assertEquals(hashes[0], hashes[1]);
  }

  @Test
  void queriesAndRayCastsFindSilentFixtures() {
    World w = world(true);
    List<Body> links = chain(w);
    for (int k = 0; k < 30; k++) {
      w.step(1 / 60f, 8, 3);
    }
    Body target = links.get(2);
    Vec2 p = target.getWorldCenter().clone();
    List<Body> found = new ArrayList<>();
    w.queryAABB(f -> {
      if (f.testPoint(p)) {
        found.add(f.getBody());
      }
      return true;
    }, new AABB(p.sub(new Vec2(0.001f, 0.001f)), p.add(new Vec2(0.001f, 0.001f))));
    assertTrue(found.contains(target), "query finds the body under its centre");

    Fixture[] hit = new Fixture[1];
    RayCastCallback nearest = (fixture, point, normal, fraction) -> {
      hit[0] = fixture;
      return fraction;
    };
    Vec2 from = p.add(new Vec2(0, 5));
    w.raycast(nearest, from, p);
    assertNotEquals(null, hit[0]);
    assertSame(target, hit[0].getBody(), "the ray from above ends in the body under it");

    // A circle created later is found too, and destroyed bodies are gone.
    BodyDef def = new BodyDef();
    def.position.set(20, 20);
    Body disc = w.createBody(def);
    CircleShape c = new CircleShape();
    c.m_radius = 1;
    disc.createFixture(c, 1);
    w.step(1 / 60f, 8, 3);
    int[] count = {0};
    AABB around = new AABB(new Vec2(19, 19), new Vec2(21, 21));
    w.queryAABB(f -> ++count[0] > 0, around);
    assertEquals(1, count[0]);
    w.destroyBody(disc);
    count[0] = 0;
    w.queryAABB(f -> ++count[0] > 0, around);
    assertEquals(0, count[0]);
  }
}
