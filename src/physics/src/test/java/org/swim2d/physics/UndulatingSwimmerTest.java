package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/**
 * One self-propelled undulating swimmer against a published two-dimensional Navier-Stokes result (docs/physics.md
 * section 13): the body wave of Carling, Williams and Bowtell (1998, J. Exp. Biol. 201, 3143-3166), whose
 * self-propelled eel settles at a mean speed 0.77 times the wave's (their abstract), here lambda = L = 1 m and
 * T = 1 s, so 0.77 L/s. The model's swimmer ({@link Anguilliform}: ten servo-driven boxes, neutrally buoyant,
 * Re = L^2 / (T nu) = 7142 as in Kern and Koumoutsakos 2006 and Gazzola et al. 2011, who took this wave from Carling
 * et al.) swims at 0.286 L/s, 63 % slower: a stateless model without a wake. This test pins that error, so a change
 * to the model that moves it shows here.
 */
class UndulatingSwimmerTest {
  static final double PUBLISHED = 0.77; // U / V with V = lambda / T = 1 m/s

  @Test
  void theCarlingSwimmerCruisesAtAThirdOfThePublishedSpeed() {
    Anguilliform a = new Anguilliform(WorldSettings.defaults().withSubsteps(16), JointedAddedMassTest.WATER, 10, 1f);
    double u = a.cruise(8, 3);
    // Measured 0.2860 L/s at 60 x 16 (0.2853 at 60 x 32): -63 % against 0.77.
    double error = (u - PUBLISHED) / PUBLISHED;
    assertEquals(-0.63, error, 0.02, "speed " + u + " L/s");
  }
}
