package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** Paper eq. 2 as the original implements it: |F| = C_d l_n |v_n|^p on each leading edge, along its normal. */
class DragTest {
  private static final double CD = 0.7;
  private static final double L = 2.0;
  private static final double T = 0.1;

  /** Still fluid without buoyancy, so the body's force is all drag. */
  private static SwimWorld dragOnly(double p) {
    return Scenes.world(FluidParams.water().withDensity(0).withDragExponent(p));
  }

  /** A sunk L x T plate at the given angle, moving at (vx, vy). */
  private static Body plate(SwimWorld w, double angle, double vx, double vy) {
    Body b = Scenes.box(w, L, T, 1f, 0, 5, angle);
    b.setLinearVelocity(new Vec2((float) vx, (float) vy));
    return b;
  }

  @ParameterizedTest(name = "p = {0}")
  @ValueSource(doubles = {1, 1.5, 2})
  void plateMovingFaceOnGetsCdLVToThePOpposite(double p) {
    SwimWorld w = dragOnly(p);
    double v = 1.3;
    Body b = plate(w, 0, 0, -v); // moving down: the bottom face L leads
    w.fluid().apply();
    double expected = CD * L * Math.pow(v, p);
    assertEquals(0, b.m_force.x, 1e-7);
    assertEquals(expected, b.m_force.y, 1e-6 * expected);
    assertEquals(0, b.m_torque, 1e-6 * expected);
    // Only the leading face's two ends carry drag: the trailing face and the sides (parallel to v) get nothing.
    FluidController f = w.fluid();
    assertEquals(2, f.dragSampleCount());
    for (int i = 0; i < 2; i++) {
      assertEquals(5 - T / 2, f.dragPointY(i), 1e-6);
      assertEquals(expected / 2, f.dragForceY(i), 1e-6 * expected);
    }
  }

  @ParameterizedTest(name = "p = {0}")
  @ValueSource(doubles = {1, 2})
  void plateMovingEdgeOnGetsOnlyCdTVToThePOpposite(double p) {
    SwimWorld w = dragOnly(p);
    double v = 0.8;
    Body b = plate(w, 0, v, 0);
    w.fluid().apply();
    double expected = CD * T * Math.pow(v, p);
    assertEquals(-expected, b.m_force.x, 1e-6 * expected);
    assertEquals(0, b.m_force.y, 1e-7);
    assertEquals(2, w.fluid().dragSampleCount());
  }

  @ParameterizedTest(name = "p = {0}")
  @ValueSource(doubles = {1, 2})
  void tiltedPlateMovingAlongItsNormalGetsTheSameDrag(double p) {
    SwimWorld w = dragOnly(p);
    double v = 1.1;
    Body b = plate(w, 0.6, 0, 0);
    // The bottom face's outward unit normal from the body's actual rotation (JBox2D's sine table), whose
    // world outline is the body's scaled by k = |(c, s)|.
    double c = b.getTransform().q.c;
    double s = b.getTransform().q.s;
    double k = Math.hypot(c, s);
    double nx = s / k;
    double ny = -c / k;
    b.setLinearVelocity(new Vec2((float) (v * nx), (float) (v * ny)));
    w.fluid().apply();
    double expected = CD * L * k * Math.pow(v, p);
    assertEquals(-expected * nx, b.m_force.x, 1e-6 * expected);
    assertEquals(-expected * ny, b.m_force.y, 1e-6 * expected);
  }

  @ParameterizedTest(name = "p = {0}")
  @ValueSource(doubles = {1, 2})
  void doublingTheSpeedMultipliesDragByTwoToThePower(double p) {
    double[] speed = {0.37, 0.74};
    double[] fx = new double[2];
    double[] fy = new double[2];
    for (int k = 0; k < 2; k++) {
      SwimWorld w = dragOnly(p);
      // An oblique motion, so both the bottom and the front face lead.
      Body b = plate(w, 0.3, speed[k] * 0.8, -speed[k] * 0.6);
      w.fluid().apply();
      fx[k] = b.m_force.x;
      fy[k] = b.m_force.y;
    }
    assertEquals(Math.pow(2, p), fx[1] / fx[0], 1e-6);
    assertEquals(Math.pow(2, p), fy[1] / fy[0], 1e-6);
  }

  @Test
  void dragIsPerpendicularExtentTimesNormalSpeed() {
    // Oblique motion at 45 degrees onto a level plate: the bottom face leads with v_n = v / sqrt 2 and
    // L_perp = L / sqrt 2, so F = C_d L v / 2 straight up; the front face likewise gives C_d T v / 2 to the left.
    SwimWorld w = dragOnly(1);
    double v = 2;
    Body b = plate(w, 0, v / Math.sqrt(2), -v / Math.sqrt(2));
    w.fluid().apply();
    assertEquals(CD * L * v / 2, b.m_force.y, 1e-6);
    assertEquals(-CD * T * v / 2, b.m_force.x, 1e-6);
  }

  @Test
  void waterLineChordGetsNoDrag() {
    // A half-sunk box rising: its wet leading face would be the water line, which is not an edge; the sides are
    // parallel to the motion and the bottom trails, so there is no drag at all.
    SwimWorld w = dragOnly(1);
    Body b = Scenes.box(w, 1, 1, 1f, 0, 10, 0);
    b.setLinearVelocity(new Vec2(0, 1));
    w.fluid().apply();
    assertEquals(0, w.fluid().dragSampleCount());
    assertEquals(0, b.m_force.x);
    assertEquals(0, b.m_force.y);
  }

  @Test
  void onlyTheWetPartOfALeadingFaceDrags() {
    // A standing plate (0.2 wide, 2 tall) half sunk, moving right: 1 m of its front face is wet.
    SwimWorld w = dragOnly(1);
    Body b = Scenes.box(w, 0.2, 2, 1f, 0, 10, 0);
    b.setLinearVelocity(new Vec2(0.5f, 0));
    w.fluid().apply();
    assertEquals(-CD * 1 * 0.5, b.m_force.x, 1e-6);
  }

  @Test
  void spinningBodyFeelsTorqueAgainstItsSpin() {
    SwimWorld w = dragOnly(1);
    Body b = Scenes.box(w, 2, 0.4, 1f, 0, 5, 0);
    b.setAngularVelocity(1.5f);
    w.fluid().apply();
    assertTrue(b.m_torque < 0, "torque " + b.m_torque);
    assertEquals(0, b.m_force.x, 1e-6);
    assertEquals(0, b.m_force.y, 1e-6);
  }

  @Test
  void discInACurrentIsPushedDownstream() {
    SwimWorld w = Scenes.world(FluidParams.water().withDensity(0).withFlowVelocity(1));
    Body disc = Scenes.disc(w, 0.5, 1f, 0, 5);
    w.fluid().apply();
    assertTrue(disc.m_force.x > 0, "force " + disc.m_force);
    assertEquals(0, disc.m_force.y, 1e-6);
    // 16 chords, the 8 facing upstream lead (the two edge-on ones at the poles do not).
    assertEquals(16, w.fluid().dragSampleCount());
  }

  @ParameterizedTest(name = "flow speed {0}")
  @ValueSource(doubles = {0.375, -1.75}) // float-exact, so both worlds see the same relative velocity
  void bodyAtRestInACurrentFeelsWhatItFeelsMovingTheOtherWayInStillWater(double v) {
    float[] x = {0.9f, 0.2f, -0.7f, -0.5f, 0.4f};
    float[] y = {0.1f, 0.8f, 0.3f, -0.6f, -0.7f};
    for (double p : new double[] {1, 2}) {
      FluidParams fluid = FluidParams.water().withDragExponent(p).withLiftCoefficient(0.5);
      SwimWorld inCurrent = Scenes.world(fluid.withFlowVelocity(v));
      Body resting = Scenes.polygon(inCurrent, x, y, 1f, 0, 10.2, 0.4);
      SwimWorld still = Scenes.world(fluid);
      Body moving = Scenes.polygon(still, x, y, 1f, 0, 10.2, 0.4);
      moving.setLinearVelocity(new Vec2((float) -v, 0));
      inCurrent.fluid().apply();
      still.fluid().apply();
      assertTrue(inCurrent.fluid().dragSampleCount() > 0);
      assertEquals(moving.m_force.x, resting.m_force.x);
      assertEquals(moving.m_force.y, resting.m_force.y);
      assertEquals(moving.m_torque, resting.m_torque);
    }
  }
}
