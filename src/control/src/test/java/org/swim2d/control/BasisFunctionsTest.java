package org.swim2d.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** Eqs. 3-8 against hand-computed values, periodicity and clipping. */
class BasisFunctionsTest {
  private static final double EPS = 1e-12;

  @Test
  void gaussianMotorIsEq3AtTheMeanAndRepeatsWithThePeriod() {
    // One Gaussian, w = 0.1, mu = 0.5 s, sigma = 0.2 s, tauMax = 50: tau(mu) = 50 * 0.1 / (0.2 sqrt(2 pi)).
    var m = new GaussianTorqueMotor(2.0, List.of(new GaussianTorqueMotor.Gaussian(0.1, 0.5, 0.2)), 50, true);
    assertEquals(5 / (0.2 * Math.sqrt(2 * Math.PI)), m.torque(0.5), EPS);
    // One sigma away: times exp(-1/2).
    assertEquals(m.torque(0.5) * Math.exp(-0.5), m.torque(0.7), EPS);
    // Eq. 4: t' = t mod T.
    assertEquals(m.torque(0.5), m.torque(2.5), EPS);
    assertEquals(m.torque(0.3), m.torque(6.3), 1e-9);
  }

  @Test
  void gaussianMotorAtTheCmaStartVectorPeaksNearFortyNewtonMetres() {
    // docs/original.md section 5: paddle at all 0.05 -> T = mu = sigma = 0.25 s, w = 0.05: each Gaussian peaks
    // at ~40 N·m.
    var g = new GaussianTorqueMotor.Gaussian(0.05, 0.25, 0.25);
    assertEquals(39.89, new GaussianTorqueMotor(0.25, List.of(g), 500, true).torque(0.25), 0.01);
    var m = new GaussianTorqueMotor(0.25, List.of(g, g), 500, true);
    assertEquals(2 * 500 * 0.05 / (0.25 * Math.sqrt(2 * Math.PI)), m.torque(0.25), EPS);
  }

  @Test
  void motorsClipToBothLimitsUnlessLegacy() {
    var big = new GaussianTorqueMotor.Gaussian(-10, 0, 0.01);
    var corrected = new GaussianTorqueMotor(1, List.of(big), 50, true);
    var legacy = new GaussianTorqueMotor(1, List.of(big), 50, false);
    assertEquals(-50, corrected.torque(0), EPS);
    assertTrue(legacy.torque(0) < -1000, "legacy motor-clip leaves negative torque unbounded");
    var sine = new SineTorqueMotor(List.of(new SineTerm(80, 1, 0)), 50, true);
    assertEquals(50, sine.torque(0.25), EPS);
    assertEquals(-50, sine.torque(0.75), EPS);
  }

  @Test
  void sineMotorIsEq5() {
    var m = new SineTorqueMotor(List.of(new SineTerm(2, 0.5, 0.3), new SineTerm(1, 2, -1)), 100, true);
    double t = 0.37;
    double expected = 2 * Math.sin(2 * Math.PI * t / 0.5 + 0.3) + Math.sin(2 * Math.PI * t / 2 - 1);
    assertEquals(expected, m.torque(t), EPS);
  }

  @Test
  void sineTrajectoryIsEq7AndPeriodic() {
    var q = new SineTrajectory(List.of(new SineTerm(0.5, 0.25, 0.05), new SineTerm(0.2, 1.0, 1.0)));
    assertEquals(0.5 * Math.sin(2 * Math.PI * 0.1 / 0.25 + 0.05) + 0.2 * Math.sin(2 * Math.PI * 0.1 + 1), q.target(0.1),
        EPS);
    assertEquals(q.target(0.1), q.target(1.1), 1e-12);
  }

  @Test
  void sinePeriodIsFlooredSoZeroCannotDivide() {
    assertEquals(SineTerm.MIN_PERIOD, new SineTerm(1, 0, 0).period());
    assertTrue(Double.isFinite(new SineTerm(1, 0, 0).value(0.3)));
  }

  @Test
  void polynomialTrajectoryIsEq6() {
    // q_r = 1 - 2 Phi + 0.5 Phi^3
    var q = new PolynomialTrajectory(List.of(1.0, -2.0, 0.0, 0.5));
    assertEquals(1 - 2 * 0.4 + 0.5 * 0.064, q.target(0.4), EPS);
    // The human's right shoulder: -2 pi t.
    assertEquals(-2 * Math.PI * 0.75, new PolynomialTrajectory(List.of(0.0, -2 * Math.PI)).target(0.75), EPS);
  }

  @Test
  void pdIsEq8WithTheAngleErrorWrapped() {
    var pd = new PdController(0.4, 0.01, false);
    assertEquals(-0.4 * (0.3 - 0.1) - 0.01 * 2.0, pd.torque(0.3, 0.1, 2.0), EPS);
    // A target one turn away is no error at all; 350 degrees away is -10 degrees.
    assertEquals(0, pd.torque(0.2, 0.2 + 2 * Math.PI, 0), 1e-12);
    assertEquals(0.4 * Math.toRadians(-10), pd.torque(0, Math.toRadians(350), 0), 1e-12);
    // Legacy pd-sign: the damping pushes with the motion.
    assertEquals(0.01 * 2.0, new PdController(0.4, 0.01, true).torque(0, 0, 2.0), EPS);
  }

  @Test
  void jointAnglePhaseRunsFromOneDownAsTheShoulderTurnsForward() {
    PhaseSource.JointAngles angles = j -> -Math.PI / 2; // a quarter turn in the commanded (negative) direction
    assertEquals(0.25, PhaseSource.jointAngle(0).phase(0, angles), EPS);
    assertEquals(1.0, PhaseSource.jointAngle(0).phase(0, j -> 0), EPS);
    assertEquals(0.5, PhaseSource.jointAngle(0).phase(0, j -> -3 * Math.PI), 1e-12);
    assertEquals(3.5, PhaseSource.time().phase(3.5, j -> 0), EPS);
  }

  @Test
  void crawlMeanShiftMovesTheGaussiansHalfAPeriod() {
    var m = new GaussianTorqueMotor(2, List.of(new GaussianTorqueMotor.Gaussian(0.1, 1.5, 0.2)), 50, true);
    var shifted = m.shiftedBy(0.5);
    assertEquals(0.5, shifted.terms().get(0).mean(), EPS);
    assertEquals(m.torque(1.5), shifted.torque(0.5), EPS);
  }
}
