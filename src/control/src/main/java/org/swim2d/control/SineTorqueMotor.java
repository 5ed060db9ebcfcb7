package org.swim2d.control;

import java.util.List;

/**
 * Eq. 5: {@code tau(t) = sum_j A_j sin(2 pi t / T_j + phi_j)}, clipped to [-tauMax, tauMax].
 *
 * @param terms amplitude in N·m, period in s, phase in rad
 * @param maxTorque tauMax, N·m
 * @param clipBelow false clips only from above, as the original did (legacy {@code motor-clip})
 */
record SineTorqueMotor(List<SineTerm> terms, double maxTorque, boolean clipBelow)
    implements TorqueMotor {
  public SineTorqueMotor {
    terms = List.copyOf(terms);
    if (!(maxTorque > 0)) {
      throw new IllegalArgumentException("maxTorque must be > 0, but was " + maxTorque);
    }
  }

  @Override
  public double torque(double t) {
    double tau = 0;
    for (int j = 0; j < terms.size(); j++) {
      tau += terms.get(j).value(t);
    }
    return Motors.clip(tau, maxTorque, clipBelow);
  }
}
