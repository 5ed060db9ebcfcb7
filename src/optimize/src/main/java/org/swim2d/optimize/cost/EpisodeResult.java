package org.swim2d.optimize.cost;

/**
 * What one evaluation of a parameter vector gives: the cost (paper eq. 9) with its terms, and the statistics of
 * the root body. A simulation that blew up has {@code blownUp} set and the penalty cost.
 *
 * @param seconds simulated time actually run
 * @param meanSpeed sum of v_x dt divided by the episode length, m/s
 * @param maxAbsAngleDeviation max over steps of the unwrapped |theta - theta_0|, rad
 * @param minWindowSpeed2s lowest mean forward speed over the 2-s windows after the first, m/s (NaN if under 4 s)
 * @param maxDepth deepest the root centre went below the surface, m
 * @param energy sum over steps and joints of |tau_j|, N·m (unweighted)
 */
public record EpisodeResult(
    double cost,
    CostTerms terms,
    double seconds,
    long steps,
    double meanSpeed,
    double finalX,
    double finalY,
    double finalAngle,
    double maxAbsAngleDeviation,
    double minWindowSpeed2s,
    double maxDepth,
    double energy,
    boolean blownUp) {}
