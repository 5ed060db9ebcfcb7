package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * The hydrodynamic model on a jointed body (docs/physics.md section 12, "On a jointed body"): a servo-driven chain
 * of ten boxes, the anguilliform swimmer of {@link Anguilliform}, stays joined and swims the same at half the step
 * however light it is against the water it carries.
 */
class JointedAddedMassTest {
  static final FluidParams WATER = FluidParams.hydrodynamic().withDensity(1.0).withViscosity(1.4e-4);

  static double cruise(int substeps, float density, int periods, int measured) {
    Anguilliform a = new Anguilliform(WorldSettings.defaults().withSubsteps(substeps), WATER, 10, density);
    return a.cruise(periods, measured);
  }

  @Test
  void aChainAHundredTimesLighterThanWaterSwimsTheSameAtHalfTheStep() {
    // Measured before the limbs (docs/physics.md section 12): 0.2681 and 0.2649 L/s (1.2 %); without the joint projection (the lent mass alone) 0.2669 and
    // 0.2756 (3.3 %); without the lent mass it tears apart at either step; with neither (each body's implicit step
    // alone, the model before) 0.249 and 0.161 L/s. With the limbs over 8 periods: 0.650 and 0.642 L/s (1.3 %).
    double u16 = cruise(16, 0.01f, 6, 2);
    double u32 = cruise(32, 0.01f, 6, 2);
    assertTrue(u16 > 0.2 && u32 > 0.2, "it swims: " + u16 + ", " + u32);
    assertEquals(u32, u16, 0.03 * u32, "60 x 16 against 60 x 32");
  }

  @Test
  void theJointsHoldUnderTheImplicitStep() {
    // A chain ten times lighter than water at 60 x 4 (240 Hz): the widest joint gap over four periods is
    // 1.9e-4 m (3.6e-5 with 24 sweeps); without the joint projection 2.4e-3 m, and without the lent mass the chain
    // tears.
    Anguilliform a = new Anguilliform(WorldSettings.defaults().withSubsteps(4), WATER, 10, 0.1f);
    double widest = 0;
    for (int k = 0; k < 4 * 60; k++) {
      a.step();
      widest = Math.max(widest, a.widestGap());
    }
    assertTrue(widest < 5e-4, "widest gap " + widest + " m");
  }
}
