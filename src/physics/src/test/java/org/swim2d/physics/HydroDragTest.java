package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The hydrodynamic model's drag, skin friction and lift on bodies held in a stream, against published tables:
 * Hoerner (1965), Fluid-Dynamic Drag, ch. 3 (a two-dimensional plate normal to the flow, C_D = 1.98); White,
 * Fluid Mechanics, table 7.2 (two-dimensional bodies at Re >= 1e4: plate 2.0, circular cylinder 1.2 laminar,
 * ellipse 2:1 0.6 laminar, C_D on the frontal thickness); the flat-plate friction laws of Blasius (1908) and
 * Prandtl-Schlichting; thin-aerofoil theory's C_L = 2 pi alpha. Gravity off, so no buoyancy.
 */
class HydroDragTest {
  private static final double RHO = 1.1;

  static SwimWorld world(FluidParams f) {
    return new SwimWorld(WorldSettings.defaults().withGravityY(0), f);
  }

  /** The force on {@code b} moving at (vx, vy) through still water, from one apply(). */
  static Vec2 force(SwimWorld w, Body b, double vx, double vy) {
    b.setLinearVelocity(new Vec2((float) vx, (float) vy));
    w.fluid().apply();
    return new Vec2(b.m_force);
  }

  static float[][] ellipse(double a, double b) {
    float[] x = new float[8];
    float[] y = new float[8];
    for (int k = 0; k < 8; k++) {
      x[k] = (float) (a * Math.cos(k * Math.PI / 4));
      y[k] = (float) (b * Math.sin(k * Math.PI / 4));
    }
    return new float[][] {x, y};
  }

  @Test
  void aPlateNormalToTheFlowHasHoernersDragCoefficient() {
    SwimWorld w = world(FluidParams.hydrodynamic().withLiftSlope(0));
    double c = 1.0;
    double u = 1.5;
    Body plate = Scenes.box(w, c, 0.02, 1f, 0, 5, 0);
    Vec2 f = force(w, plate, 0, -u);
    double cd = f.y / (0.5 * RHO * u * u * c);
    assertEquals(1.98, cd, 0.01 * 1.98); // Hoerner
    assertEquals(2.0, cd, 0.02 * 2.0); // White table 7.2
    assertEquals(0, f.x, 1e-6);
  }

  @Test
  void aCircularCylinderIsWithinTenPercentOfWhitesLaminarValue() {
    // The (v.n)^2 law over a circle gives 2/3 of the plate's C_D, 1.32, plus friction: White's 1.2 (laminar
    // separation, 1e4 < Re < 2e5) is about 10 % lower.
    SwimWorld w = world(FluidParams.hydrodynamic());
    double r = 0.25;
    double u = 0.2; // Re = 0.2 * 0.5 / 1e-6 = 1e5
    Body disc = Scenes.disc(w, r, 1f, 0, 5);
    Vec2 f = force(w, disc, -u, 0);
    double cd = f.x / (0.5 * RHO * u * u * 2 * r);
    assertEquals(1.2, cd, 0.12 * 1.2, "C_D " + cd);
    assertEquals(0, f.y, 1e-6);
  }

  @Test
  void aTwoToOneEllipseAlongItsAxisIsFortyFourPercentAboveWhitesTable() {
    // An 8-gon inscribed in the ellipse: the (v.n)^2 law on its four front faces gives C_D 0.86 with friction,
    // against White's 0.6 (laminar): the model has no pressure recovery over a streamlined afterbody.
    SwimWorld w = world(FluidParams.hydrodynamic());
    double a = 0.5;
    double b = 0.25;
    double u = 0.2;
    float[][] e = ellipse(a, b);
    Body body = Scenes.polygon(w, e[0], e[1], 1f, 0, 5, 0);
    Vec2 f = force(w, body, -u, 0);
    double cd = f.x / (0.5 * RHO * u * u * 2 * b);
    assertEquals(0.6 * 1.44, cd, 0.02, "C_D " + cd);
  }

  @ParameterizedTest(name = "Re = {0}")
  @CsvSource({"1e4", "1e5", "3e5", "2e6", "1e7"})
  void aPlateEdgeOnFeelsTheFlatPlateFrictionLaw(double re) {
    double c = 1.0;
    double u = 0.5;
    double nu = u * c / re;
    SwimWorld w = world(FluidParams.hydrodynamic().withPressureDrag(0).withLiftSlope(0).withViscosity(nu));
    Body plate = Scenes.box(w, c, 0.01, 1f, 0, 5, 0);
    Vec2 f = force(w, plate, -u, 0);
    double cf = f.x / (RHO * u * u * c); // both sides: D = 2 * 1/2 rho U^2 c C_f
    double law = re <= 5e5 ? 1.328 / Math.sqrt(re)
        : Math.max(1.328 / Math.sqrt(re), 0.455 / Math.pow(Math.log10(re), 2.58) - 1700 / re);
    assertEquals(law, cf, 0.01 * law);
    assertEquals(0, f.y, 1e-7);
  }

  @Test
  void theTabulatedTurbulentLawIsTheLaw() {
    // Hydrodynamics reads 0.455 (log10 Re)^-2.58 from a table; 4001 Reynolds numbers from 5e5 to 1e15.
    double worst = 0;
    for (int k = 0; k <= 4000; k++) {
      double re = 5e5 * Math.pow(2e9, k / 4000.0);
      double law = 0.455 * StrictMath.pow(StrictMath.log10(re), -2.58);
      worst = Math.max(worst, Math.abs(Hydrodynamics.turbulentPowerLaw(re) - law) / law);
    }
    assertEquals(0, worst, 2e-6, "largest relative error");
  }

  @Test
  void aPlateAtFiveDegreesHasTheThinAerofoilLift() {
    SwimWorld w = world(FluidParams.hydrodynamic().withPressureDrag(0).withViscosity(0));
    double c = 1.0;
    double u = 1.0;
    double alpha = Math.toRadians(5);
    // Turned +5 degrees and moving +x: the leading (right) end is up, the stream meets it from below.
    Body plate = Scenes.box(w, c, 0.01, 1f, 0, 5, alpha);
    Vec2 f = force(w, plate, u, 0);
    double cl = f.y / (0.5 * RHO * u * u * c);
    assertEquals(2 * Math.PI * Math.sin(alpha), cl, 0.02 * 2 * Math.PI * alpha);
  }
}
