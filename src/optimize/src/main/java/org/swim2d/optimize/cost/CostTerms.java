package org.swim2d.optimize.cost;

/**
 * The four weighted terms of paper eq. 9, {@code E = w1 Espeed + w2 Edisp + w3 Eenergy + w4 Eorientation}; each
 * value here already includes its weight, so they add up to the cost.
 */
public record CostTerms(double speed, double displacement, double energy, double orientation) {
  public double total() {
    return speed + displacement + energy + orientation;
  }
}
