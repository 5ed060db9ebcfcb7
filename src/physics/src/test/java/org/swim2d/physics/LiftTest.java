package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Lift at each end of a leading edge: C_L (1/2) (n.v^)(e^.v^) |e| |v|^p along v^ turned +90 degrees. A sunk
 * L x T plate tilted by a and moving at U along +x gets C_L sin a cos a (L - T) U^p: the bottom face (leading
 * when nose-up) lifts, the front face pushes the other way. With JBox2D's table rotation (c, s), |(c, s)| = k,
 * that is C_L s c (L - T) U^p / k.
 */
class LiftTest {
  private static final double CL = 0.8;
  private static final double L = 2.0;
  private static final double T = 0.1;

  private static double liftY(FluidController f) {
    double sum = 0;
    for (int i = 0; i < f.liftSampleCount(); i++) {
      sum += f.liftForceY(i);
    }
    return sum;
  }

  private static double expectedLift(Body plate, double speed, double p) {
    double c = plate.getTransform().q.c;
    double s = plate.getTransform().q.s;
    return CL * s * c * (L - T) * Math.pow(speed, p) / Math.hypot(c, s);
  }

  @ParameterizedTest(name = "angle {0}, speed {1}, p {2}")
  @CsvSource({"0.2, 1, 1", "-0.2, 1, 1", "0.35, 1.5, 2", "-0.35, 1.5, 2"})
  void noseUpLiftsNoseDownPushesDown(double angle, double speed, double p) {
    SwimWorld w = Scenes.world(FluidParams.water().withDensity(0).withDragExponent(p).withLiftCoefficient(CL));
    Body plate = Scenes.box(w, L, T, 1f, 0, 5, angle);
    plate.setLinearVelocity(new Vec2((float) speed, 0));
    w.fluid().apply();
    double expected = expectedLift(plate, speed, p);
    double lift = liftY(w.fluid());
    assertEquals(Math.signum(angle), Math.signum(lift));
    assertEquals(expected, lift, 1e-6 * Math.abs(expected));
    assertEquals(4, w.fluid().liftSampleCount()); // bottom (or top) face and front face, two ends each
    for (int i = 0; i < w.fluid().liftSampleCount(); i++) {
      assertEquals(0, w.fluid().liftForceX(i), 1e-7); // perpendicular to the motion
    }
  }

  @Test
  void mirroredMotionGivesTheSameLift() {
    // Moving -x with the leading (-x) end raised is the mirror image of moving +x nose-up.
    SwimWorld w = Scenes.world(FluidParams.water().withDensity(0).withLiftCoefficient(CL));
    Body plate = Scenes.box(w, L, T, 1f, 0, 5, -0.2);
    plate.setLinearVelocity(new Vec2(-1, 0));
    w.fluid().apply();
    double expected = -expectedLift(plate, 1, 1); // the formula for +x motion, mirrored
    assertTrue(expected > 0);
    assertEquals(expected, liftY(w.fluid()), 1e-6 * expected);
  }

  @Test
  void noLiftWhenTheCoefficientIsZero() {
    FluidParams noLift = FluidParams.water().withDensity(0);
    SwimWorld off = Scenes.world(noLift);
    SwimWorld zeroAndDrag = Scenes.world(noLift.withLiftCoefficient(0));
    SwimWorld on = Scenes.world(noLift.withLiftCoefficient(CL));
    Body[] plates = {Scenes.box(off, L, T, 1f, 0, 5, 0.3), Scenes.box(zeroAndDrag, L, T, 1f, 0, 5, 0.3),
        Scenes.box(on, L, T, 1f, 0, 5, 0.3)};
    for (Body p : plates) {
      p.setLinearVelocity(new Vec2(1, 0));
    }
    off.fluid().apply();
    zeroAndDrag.fluid().apply();
    on.fluid().apply();
    assertEquals(0, off.fluid().liftSampleCount());
    assertEquals(plates[0].m_force, plates[1].m_force);
    assertTrue(plates[2].m_force.y > plates[0].m_force.y);
  }
}
