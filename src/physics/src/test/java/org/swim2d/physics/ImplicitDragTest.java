package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.junit.jupiter.api.Test;

/**
 * The paper's drag integrated implicitly ({@link Integration#IMPLICIT}) against the closed form: a plate of length L
 * moving face-on in quadratic drag (p = 2, F = C_d L v^2, no gravity so no buoyancy) decelerates as
 * {@code v(t) = v0 / (1 + c v0 t / m)}, c = C_d L. Linearised backward Euler converges to it at first order in the
 * step and never reverses the plate however long the step; the explicit step does at a step of order m / (c v0).
 */
class ImplicitDragTest {
  private static final double DRAG = 0.7;
  private static final double LENGTH = 1.0;
  private static final double V0 = 1.0;

  /** The plate's speed after {@code seconds} at {@code hz} steps per second. */
  private static double speedAfter(double seconds, double hz, float density, Integration integration) {
    FluidParams fluid = FluidParams.water().withDragCoefficient(DRAG).withDragExponent(2);
    SwimWorld w = new SwimWorld(WorldSettings.defaults().withHz(hz).withGravityY(0).withAllowSleep(false)
        .withIntegration(integration),
        fluid);
    Body plate = Scenes.box(w, 0.1, LENGTH, density, 0, 5, 0);
    plate.setLinearVelocity(new Vec2((float) V0, 0));
    long steps = Math.round(seconds * hz);
    for (long k = 0; k < steps; k++) {
      w.step();
      assertEquals(0, plate.getAngularVelocity(), 1e-6, "face-on: no torque");
      assertEquals(0, plate.getLinearVelocity().y, 1e-6);
    }
    return plate.getLinearVelocity().x;
  }

  private static double closedForm(double t, double mass) {
    return V0 / (1 + DRAG * LENGTH * V0 * t / mass);
  }

  @Test
  void convergesToTheClosedFormAtFirstOrder() {
    float density = 1f; // m = 0.1 kg, c v0 / m = 7 /s: the 60-Hz step's h c v0 / m is 0.12
    double mass = 0.1 * LENGTH * density;
    double exact = closedForm(1.0, mass); // 0.125 m/s
    double previous = Double.NaN;
    for (double hz : new double[] {60, 120, 240, 480}) {
      double error = Math.abs(speedAfter(1.0, hz, density, Integration.IMPLICIT) - exact);
      assertTrue(error < 0.05 * exact, hz + " Hz: " + error);
      if (!Double.isNaN(previous)) {
        double ratio = previous / error;
        assertTrue(ratio > 1.7 && ratio < 2.3, "halving the step at " + hz + " Hz divides the error by " + ratio);
      }
      previous = error;
    }
  }

  @Test
  void isStableAtAnyStepWhereTheExplicitStepReverses() {
    float density = 0.1f; // m = 0.01 kg, c v0 / m = 70 /s
    double mass = 0.1 * LENGTH * density;
    for (double hz : new double[] {60, 10, 1}) { // h c v0 / m = 1.2, 7, 70
      double implicit = speedAfter(1 / hz, hz, density, Integration.IMPLICIT);
      double firstStep = V0 * (mass + DRAG * LENGTH * V0 / hz) / (mass + 2 * DRAG * LENGTH * V0 / hz);
      assertEquals(firstStep, implicit, 1e-5 * V0, hz + " Hz: (m + h D) dv = h F for D = 2 c v0");
      assertTrue(implicit > 0 && implicit < V0, hz + " Hz: " + implicit);
      double later = speedAfter(10 / hz, hz, density, Integration.IMPLICIT);
      assertTrue(later > 0 && later < implicit, hz + " Hz, 10 steps: " + later);
      double explicit = speedAfter(1 / hz, hz, density, Integration.EXPLICIT);
      assertTrue(explicit < 0, hz + " Hz: the explicit step reverses the plate, " + explicit);
    }
  }

  @Test
  void explicitIsTheOriginalsStepBitForBit() {
    assertEquals(speedAfter(0.5, 60, 1f, Integration.EXPLICIT),
        speedAfter(0.5, 60, 1f, WorldSettings.defaults().integration()), 0.0);
  }
}
