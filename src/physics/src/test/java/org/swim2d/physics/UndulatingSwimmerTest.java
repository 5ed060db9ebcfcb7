package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/**
 * One self-propelled undulating swimmer against a published two-dimensional Navier-Stokes result (docs/physics.md
 * section 13): the body wave of Carling, Williams and Bowtell (1998, J. Exp. Biol. 201, 3143-3166), whose
 * self-propelled eel settles at a mean speed 0.77 times the wave's (their abstract), here lambda = L = 1 m and
 * T = 1 s, so 0.77 L/s. The model's swimmer ({@link Anguilliform}: ten servo-driven boxes, neutrally buoyant,
 * Re = L^2 / (T nu) = 7142 as in Kern and Koumoutsakos 2006 and Gazzola et al. 2011, who took this wave from Carling
 * et al.) swims at 0.653 L/s, 15 % slower, and about as fast cut into 16 boxes: the fluid sees the chain as one limb
 * (section 12, "Limbs"). This test pins that error, so a change to the model that moves it shows here.
 */
class UndulatingSwimmerTest {
  static final double PUBLISHED = 0.77; // U / V with V = lambda / T = 1 m/s

  static double cruise(int segments) {
    Anguilliform a = new Anguilliform(WorldSettings.defaults().withSubsteps(16), JointedAddedMassTest.WATER,
        segments, 1f);
    return a.cruise(8, 3);
  }

  @Test
  void theCarlingSwimmerCruisesWithinAFifthOfThePublishedSpeed() {
    // Measured 0.6529 L/s at 60 x 16 (0.6512 at 60 x 32): -15 % against 0.77. Before the limbs (each box a
    // separate plate, its joint faces blunt): 0.286 L/s, -63 %.
    double u = cruise(10);
    double error = (u - PUBLISHED) / PUBLISHED;
    assertEquals(-0.15, error, 0.02, "speed " + u + " L/s");
  }

  @Test
  void cutIntoSixteenBoxesItSwimsAboutAsFast() {
    // Measured 0.6743 L/s with 16 boxes, 3.3 % above the ten boxes' 0.6529 (20 boxes: 0.683); before the limbs
    // 0.182 against 0.286 L/s.
    assertEquals(cruise(10), cruise(16), 0.05 * 0.6529);
  }
}
