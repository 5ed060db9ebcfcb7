package org.swim2d.control.spec;

/**
 * A named optimization setting of a character (facts section 7): the cost of paper eq. 9 and the CMA-ES budget.
 *
 * @param name e.g. {@code speed1}; {@code default} is the one run when none is named
 * @param seconds episode length, s
 * @param goalSpeed v_goal of E_speed, m/s
 * @param goalDisplacement x_goal of E_disp, m
 * @param speedWeight w1
 * @param displacementWeight w2
 * @param energyWeight w3
 * @param orientationWeight w4
 * @param orientationThreshold deviation below which E_orientation adds nothing, rad (0.1 pi)
 * @param iterations CMA-ES generation cap
 * @param stopCost stop once the best cost is at most this
 * @param printEvery progress line every this many generations
 * @param population lambda, or 0 for the default 4 + floor(3 ln n)
 * @param sigma initial step size
 * @param initialValue every coordinate of the start vector
 */
public record ExperimentSpec(
    String name,
    String description,
    double seconds,
    double goalSpeed,
    double goalDisplacement,
    double speedWeight,
    double displacementWeight,
    double energyWeight,
    double orientationWeight,
    double orientationThreshold,
    int iterations,
    double stopCost,
    int printEvery,
    int population,
    double sigma,
    double initialValue) {
  public static final String DEFAULT = "default";

  public boolean isDefault() {
    return DEFAULT.equals(name);
  }
}
