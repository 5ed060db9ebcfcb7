package org.swim2d.physics;

import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.joints.RevoluteJointDef;

/** Small scenes shared by the physics tests. */
final class Scenes {
  private Scenes() {}

  static SwimWorld world(FluidParams fluid) {
    return new SwimWorld(WorldSettings.defaults(), fluid);
  }

  static BodyDef dynamicAt(double x, double y, double angle) {
    BodyDef def = new BodyDef();
    def.type = BodyType.DYNAMIC;
    def.position.set((float) x, (float) y);
    def.angle = (float) angle;
    return def;
  }

  /** A dynamic box of full size w x h centred on its origin. */
  static Body box(SwimWorld w, double width, double height, float density, double x, double y, double angle) {
    PolygonShape shape = new PolygonShape();
    shape.setAsBox((float) (width / 2), (float) (height / 2));
    return w.createBody(dynamicAt(x, y, angle), shape, density, true);
  }

  /** A dynamic convex polygon with the given local vertices. */
  static Body polygon(SwimWorld w, float[] localX, float[] localY, float density, double x, double y, double angle) {
    Vec2[] v = new Vec2[localX.length];
    for (int i = 0; i < v.length; i++) {
      v[i] = new Vec2(localX[i], localY[i]);
    }
    PolygonShape shape = new PolygonShape();
    shape.set(v, v.length);
    return w.createBody(dynamicAt(x, y, angle), shape, density, true);
  }

  static Body disc(SwimWorld w, double radius, float density, double x, double y) {
    CircleShape shape = new CircleShape();
    shape.m_radius = (float) radius;
    return w.createBody(dynamicAt(x, y, 0), shape, density, true);
  }

  /**
   * A busy scene touching every code path: a paddle (deck + hinged prop, driven by a sine torque), a falling disc,
   * a spinning triangle at the surface and a sunk pentagon, in a current with lift on.
   */
  record Busy(SwimWorld world, Body prop) {
    static Busy create() {
      SwimWorld w = Scenes.world(FluidParams.water().withFlowVelocity(0.3).withLiftCoefficient(0.4));
      Body deck = box(w, 3.0, 0.5, 0.5f, 0, 10, 0);
      Body prop = box(w, 1.5, 0.2, 1.1f, -2.25, 10, 0);
      RevoluteJointDef hinge = new RevoluteJointDef();
      hinge.initialize(deck, prop, new Vec2(-1.5f, 10f));
      w.world().createJoint(hinge);
      disc(w, 0.3, 0.9f, 1.0, 10.8).setLinearVelocity(new Vec2(0.5f, -1f));
      polygon(w, new float[] {-0.4f, 0.5f, 0.1f}, new float[] {-0.3f, -0.2f, 0.45f}, 0.7f, 3, 10.1, 0.3)
          .setAngularVelocity(2f);
      polygon(w, new float[] {0.5f, 0.15f, -0.4f, -0.4f, 0.15f}, new float[] {0f, 0.48f, 0.29f, -0.29f, -0.48f},
          1.3f, -4, 8, 0.1);
      return new Busy(w, prop);
    }

    /** One step in the original's order: fluid, controller torque, world step. */
    void step() {
      world.applyFluidForces();
      float tau = (float) (0.5 * StrictMath.sin(2 * Math.PI * world.time()));
      prop.applyTorque(tau);
      world.stepWorld();
    }
  }

  /** Hash of the exact bits of every body's position, angle and velocities. */
  static long stateHash(SwimWorld w) {
    long h = 1125899906842597L;
    for (Body b = w.world().getBodyList(); b != null; b = b.getNext()) {
      float[] values = {b.getPosition().x, b.getPosition().y, b.getAngle(), b.getLinearVelocity().x,
          b.getLinearVelocity().y, b.getAngularVelocity()};
      for (float v : values) {
        h = 31 * h + Float.floatToIntBits(v);
      }
    }
    return h;
  }
}
