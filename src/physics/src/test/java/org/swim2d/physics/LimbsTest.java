package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.RevoluteJointDef;
import org.junit.jupiter.api.Test;

/**
 * The hydrodynamic model's limbs (docs/physics.md section 12, "Limbs"): bodies joined end to end are one slender
 * body to the fluid, however many pieces it is cut into; a fin on a torso's flank is not.
 */
class LimbsTest {
  static final FluidParams FLUID = FluidParams.hydrodynamic().withViscosity(1e-4);

  static void join(SwimWorld w, Body a, Body b, double x, double y) {
    RevoluteJointDef def = new RevoluteJointDef();
    def.initialize(a, b, new Vec2((float) x, (float) y));
    w.world().createJoint(def);
  }

  /**
   * The fluid's force (fx, fy) on a 1 m rod of this thickness centred at (0, 5), turned by angle, moving at vx:
   * one box, or four joined end to end.
   */
  static double[] rod(FluidParams fluid, double thickness, double angle, double vx, boolean cut) {
    SwimWorld w = HydroDragTest.world(fluid);
    if (!cut) {
      return force(w, vx, 0, Scenes.box(w, 1.0, thickness, 1f, 0, 5, angle));
    }
    Body[] pieces = new Body[4];
    double c = Math.cos(angle);
    double s = Math.sin(angle);
    for (int i = 0; i < 4; i++) {
      double r = -0.375 + 0.25 * i;
      pieces[i] = Scenes.box(w, 0.25, thickness, 1f, r * c, 5 + r * s, angle);
    }
    for (int i = 0; i < 3; i++) {
      double r = -0.25 + 0.25 * i;
      join(w, pieces[i], pieces[i + 1], r * c, 5 + r * s);
    }
    return force(w, vx, 0, pieces);
  }

  /** The fluid's force on the bodies, all moving at (vx, vy), from one apply(): fx, fy, summed. */
  static double[] force(SwimWorld w, double vx, double vy, Body... bodies) {
    for (Body b : bodies) {
      b.setLinearVelocity(new Vec2((float) vx, (float) vy));
    }
    w.fluid().apply();
    double[] f = new double[2];
    for (Body b : bodies) {
      f[0] += b.m_force.x;
      f[1] += b.m_force.y;
    }
    return f;
  }

  @Test
  void aRodCutIntoFourFeelsTheDragOfTheWholeRod() {
    // Edge-on at 0.5 m/s (Re 5000 on the rod's metre): the front face's pressure drag and the friction on both
    // sides with Re on the whole length. Four separate plates would each meet the stream with a blunt face and
    // a boundary layer of their own quarter metre.
    double[] whole = rod(FLUID, 0.05, 0, -0.5, false);
    double[] cut = rod(FLUID, 0.05, 0, -0.5, true);
    assertEquals(whole[0], cut[0], 1e-3 * Math.abs(whole[0]));
    assertEquals(0, cut[1], 1e-7);
  }

  @Test
  void aRodCutIntoFourAtAnAngleFeelsTheLiftOfTheWholeRod() {
    // At 5 degrees, the thin-aerofoil lift of the whole chord (pressure drag and friction off).
    FluidParams lift = FluidParams.hydrodynamic().withPressureDrag(0).withViscosity(0);
    double alpha = Math.toRadians(5);
    double[] whole = rod(lift, 0.01, alpha, 1, false);
    double[] cut = rod(lift, 0.01, alpha, 1, true);
    assertEquals(whole[1], cut[1], 0.01 * Math.abs(whole[1]));
  }

  @Test
  void aFinOnATorsosFlankLeavesTheTorsoAsItWas() {
    SwimWorld alone = HydroDragTest.world(FLUID);
    Body torso = Scenes.box(alone, 1.0, 0.2, 1f, 0, 5, 0);
    double[] bare = force(alone, -0.5, 0.3, torso);
    SwimWorld finned = HydroDragTest.world(FLUID);
    Body body = Scenes.box(finned, 1.0, 0.2, 1f, 0, 5, 0);
    Body fin = Scenes.box(finned, 0.3, 0.02, 1f, 0, 5.25, Math.PI / 2); // its end on the flank at (0, 5.1)
    join(finned, body, fin, 0, 5.1);
    force(finned, -0.5, 0.3, body, fin);
    assertEquals(bare[0], body.m_force.x, 0);
    assertEquals(bare[1], body.m_force.y, 0);
    // while two boxes end to end do change each other: the covered faces
    SwimWorld chained = HydroDragTest.world(FLUID);
    Body front = Scenes.box(chained, 1.0, 0.2, 1f, 0, 5, 0);
    Body back = Scenes.box(chained, 0.3, 0.2, 1f, 0.65, 5, 0);
    join(chained, front, back, 0.5, 5);
    force(chained, -0.5, 0.3, front, back);
    assertNotEquals(bare[0], front.m_force.x);
  }
}
