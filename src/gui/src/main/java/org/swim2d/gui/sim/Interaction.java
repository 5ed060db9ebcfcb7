package org.swim2d.gui.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.jbox2d.callbacks.QueryCallback;
import org.jbox2d.collision.AABB;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.Fixture;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.joints.MouseJoint;
import org.jbox2d.dynamics.joints.MouseJointDef;

/**
 * What the user's hands do to a world, as in the JBox2D testbed (docs/original.md section 10): grab a body with a
 * mouse joint, launch bombs, toggle a body between dynamic and static. Bombs feel no fluid and hit no character.
 */
public final class Interaction {
  /** Bomb radius, m, and areal density, kg/m^2 (the original's). */
  public static final float BOMB_RADIUS = 0.3f;
  public static final float BOMB_DENSITY = 20;
  /** Bombs that fall below this are removed, m. */
  public static final float BOMB_FLOOR = -200;

  private final World world;
  private final List<Body> bombs = new ArrayList<>();
  private Body ground;
  private MouseJoint grab;

  public Interaction(World world) {
    this.world = world;
  }

  /** The dynamic or static body under a world point, or null. */
  public Body bodyAt(Vec2 p) {
    Body[] found = new Body[1];
    AABB box = new AABB(new Vec2(p.x - 0.001f, p.y - 0.001f), new Vec2(p.x + 0.001f, p.y + 0.001f));
    QueryCallback callback = (Fixture f) -> {
      if (f.testPoint(p)) {
        found[0] = f.getBody();
        return false;
      }
      return true;
    };
    world.queryAABB(callback, box);
    return found[0];
  }

  /** Starts a mouse-joint grab of the dynamic body under {@code p}; returns whether one was grabbed. */
  public boolean grab(Vec2 p) {
    release();
    Body body = bodyAt(p);
    if (body == null || body.getType() != BodyType.DYNAMIC) {
      return false;
    }
    if (ground == null) {
      ground = world.createBody(new BodyDef()); // static, no fixtures: created only when first needed
    }
    MouseJointDef def = new MouseJointDef();
    def.bodyA = ground;
    def.bodyB = body;
    def.target.set(p);
    def.maxForce = 1000f * body.getMass();
    grab = (MouseJoint) world.createJoint(def);
    body.setAwake(true);
    return true;
  }

  public void drag(Vec2 p) {
    if (grab != null) {
      grab.setTarget(p);
    }
  }

  public void release() {
    if (grab != null) {
      world.destroyJoint(grab);
      grab = null;
    }
  }

  /** The current grab, or null. */
  public MouseJoint grabbed() {
    return grab;
  }

  /** Toggles the body under {@code p} between dynamic and static; returns it, or null if there is none. */
  public Body toggleStatic(Vec2 p) {
    Body body = bodyAt(p);
    if (body != null) {
      if (grab != null && grab.getBodyB() == body) {
        release();
      }
      body.setType(body.getType() == BodyType.STATIC ? BodyType.DYNAMIC : BodyType.STATIC);
      body.setAwake(true);
    }
    return body;
  }

  /** The original's space-bar bomb: from a random x in [-15, 15] around {@code centerX}, y = 30, aimed down. */
  public Body launchRandomBomb(Random random, float centerX) {
    float rx = -15 + 30 * random.nextFloat();
    Vec2 position = new Vec2(centerX + rx, 30);
    return bomb(position, new Vec2(-5 * rx, -5 * 30));
  }

  /** A bomb at {@code position} with {@code velocity} (shift-drag: 30 x the drag vector). */
  public Body bomb(Vec2 position, Vec2 velocity) {
    BodyDef def = new BodyDef();
    def.type = BodyType.DYNAMIC;
    def.position.set(position);
    def.bullet = true;
    Body b = world.createBody(def);
    CircleShape circle = new CircleShape();
    circle.m_radius = BOMB_RADIUS;
    FixtureDef fd = new FixtureDef();
    fd.shape = circle;
    fd.density = BOMB_DENSITY;
    fd.restitution = 0;
    b.createFixture(fd);
    b.setLinearVelocity(velocity);
    bombs.add(b);
    return b;
  }

  public List<Body> bombs() {
    return List.copyOf(bombs);
  }

  /** Removes bombs that fell out of sight (call between steps). */
  public void removeFallenBombs() {
    bombs.removeIf(b -> {
      if (b.getPosition().y < BOMB_FLOOR) {
        world.destroyBody(b);
        return true;
      }
      return false;
    });
  }
}
