package org.swim2d.control;

import java.util.List;

/**
 * Eqs. 3-4: {@code tau(t') = sum_j A_j N(t'; mu_j, sigma_j)}, {@code t' = t mod T}, clipped to
 * [-tauMax, tauMax].
 *
 * <p>As in the original, {@code A_j = tauMax * w_j}, {@code t' = t} while {@code t <= T}, and a Gaussian is not
 * wrapped around the period (a mean outside [0, T] contributes only its tail).
 *
 * @param period T, s (absolute value, floored at 1e-5)
 * @param terms the Gaussians, each (weight w, mean mu in s, standard deviation sigma in s)
 * @param maxTorque tauMax, N·m
 * @param clipBelow false reproduces the original's defect of clipping only from above (legacy {@code motor-clip})
 */
record GaussianTorqueMotor(double period, List<Gaussian> terms, double maxTorque, boolean clipBelow)
    implements TorqueMotor {

  /** One basis function: weight, mean (s), standard deviation (s, floored at 1e-5). */
  public record Gaussian(double weight, double mean, double sigma) {
    public Gaussian {
      sigma = Math.max(Math.abs(sigma), SineTerm.MIN_PERIOD);
    }

    double density(double t) {
      double z = (t - mean) / sigma;
      return StrictMath.exp(-0.5 * z * z) / (sigma * StrictMath.sqrt(2 * Math.PI));
    }
  }

  public GaussianTorqueMotor {
    period = Math.max(Math.abs(period), SineTerm.MIN_PERIOD);
    terms = List.copyOf(terms);
    if (!(maxTorque > 0)) {
      throw new IllegalArgumentException("maxTorque must be > 0, but was " + maxTorque);
    }
  }

  /** Eq. 4. */
  public double cycleTime(double t) {
    return t <= period ? t : t % period;
  }

  @Override
  public double torque(double t) {
    double tp = cycleTime(t);
    double tau = 0;
    for (int j = 0; j < terms.size(); j++) {
      Gaussian g = terms.get(j);
      tau += maxTorque * g.weight() * g.density(tp);
    }
    return Motors.clip(tau, maxTorque, clipBelow);
  }

  /** This motor with every mean moved by {@code fraction} of the period, modulo the period (CRAWL's left limbs). */
  public GaussianTorqueMotor shiftedBy(double fraction) {
    if (fraction == 0) {
      return this;
    }
    List<Gaussian> shifted =
        terms.stream()
            .map(g -> new Gaussian(g.weight(), (g.mean() + fraction * period) % period, g.sigma()))
            .toList();
    return new GaussianTorqueMotor(period, shifted, maxTorque, clipBelow);
  }
}
