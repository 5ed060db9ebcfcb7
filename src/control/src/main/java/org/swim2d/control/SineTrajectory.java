package org.swim2d.control;

import java.util.List;

/** Eq. 7: {@code q_r(Phi) = sum_j A_j sin(2 pi Phi / T_j + phi_j)}. */
record SineTrajectory(List<SineTerm> terms) implements Trajectory {
  public SineTrajectory {
    terms = List.copyOf(terms);
  }

  @Override
  public double target(double phi) {
    double q = 0;
    for (int j = 0; j < terms.size(); j++) {
      q += terms.get(j).value(phi);
    }
    return q;
  }
}
