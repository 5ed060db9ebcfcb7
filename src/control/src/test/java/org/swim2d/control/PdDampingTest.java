package org.swim2d.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.jbox2d.dynamics.joints.RevoluteJointDef;
import org.junit.jupiter.api.Test;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.SwimWorld;
import org.swim2d.physics.WorldSettings;

/**
 * The PD sign in a real world: two boxes in space (no gravity, no fluid) joined by a hinge, spinning apart; PD
 * with a constant target must take kinetic energy out (correction 1) and the pair's angular momentum must not
 * change (correction 2: equal and opposite torques). The original's sign adds energy.
 */
class PdDampingTest {

  private static double[] spin(boolean legacySign) {
    SwimWorld w = new SwimWorld(WorldSettings.defaults().withGravityY(0), FluidParams.water());
    Body a = box(w, -0.5);
    Body b = box(w, 0.5);
    RevoluteJointDef def = new RevoluteJointDef();
    def.initialize(a, b, new Vec2(0, 0));
    RevoluteJoint joint = (RevoluteJoint) w.world().createJoint(def);
    a.setAngularVelocity(-1);
    b.setAngularVelocity(1);
    JointDrive drive = JointDrive.tracking(0, joint, PhaseSource.time(),
        new PolynomialTrajectory(List.of(0.0)), new PdController(0, 0.05, legacySign), true, false);
    double e0 = kinetic(a) + kinetic(b);
    double l0 = momentum(a) + momentum(b);
    for (int i = 0; i < 120; i++) {
      drive.actuate(i / 60.0, j -> joint.getJointAngle());
      w.stepWorld();
    }
    return new double[] {e0, kinetic(a) + kinetic(b), l0, momentum(a) + momentum(b)};
  }

  private static Body box(SwimWorld w, double x) {
    BodyDef d = new BodyDef();
    d.type = BodyType.DYNAMIC;
    d.position.set((float) x, 0);
    PolygonShape s = new PolygonShape();
    s.setAsBox(0.5f, 0.1f);
    return w.createBody(d, s, 1, false);
  }

  private static double kinetic(Body b) {
    Vec2 v = b.getLinearVelocity();
    return 0.5 * b.getMass() * Vec2.dot(v, v) + 0.5 * b.getInertia() * b.getAngularVelocity() * b.getAngularVelocity();
  }

  private static double momentum(Body b) {
    Vec2 r = b.getWorldCenter();
    Vec2 v = b.getLinearVelocity();
    return b.getInertia() * b.getAngularVelocity() + b.getMass() * Vec2.cross(r, v);
  }

  @Test
  void dampingRemovesEnergyAndKeepsAngularMomentum() {
    double[] r = spin(false);
    assertTrue(r[1] < 0.5 * r[0], "kinetic energy " + r[0] + " -> " + r[1]);
    assertEquals(r[2], r[3], 1e-4, "angular momentum of the pair");
  }

  @Test
  void theOriginalsDampingSignAddsEnergy() {
    double[] r = spin(true);
    assertTrue(r[1] > 1.5 * r[0], "kinetic energy " + r[0] + " -> " + r[1]);
  }
}
