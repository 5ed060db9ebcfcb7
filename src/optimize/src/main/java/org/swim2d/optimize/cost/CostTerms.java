package org.swim2d.optimize.cost;

/**
 * The weighted terms of paper eq. 9, {@code E = w1 Espeed + w2 Edisp + w3 Eenergy + w4 Eorientation}, plus the
 * depth term {@code w5 Edepth} that goes beyond the paper (0 unless an experiment weights it) and the body term of
 * an optimized body (the penalty of a total held by a penalty, or the penalty cost of an impossible body; 0 for a
 * fixed body); each value here already includes its weight, so they add up to the cost.
 */
public record CostTerms(double speed, double displacement, double energy, double orientation, double depth,
    double body) {
  /** The paper's four terms, no depth term. */
  public CostTerms(double speed, double displacement, double energy, double orientation) {
    this(speed, displacement, energy, orientation, 0, 0);
  }

  /** The terms of a fixed body. */
  public CostTerms(double speed, double displacement, double energy, double orientation, double depth) {
    this(speed, displacement, energy, orientation, depth, 0);
  }

  public double total() {
    return speed + displacement + energy + orientation + depth + body;
  }

  /** The mean of several episodes' terms, term by term (the cost of a robust experiment). */
  public static CostTerms mean(java.util.List<CostTerms> all) {
    double s = 0, x = 0, e = 0, o = 0, d = 0, b = 0;
    for (CostTerms t : all) {
      s += t.speed;
      x += t.displacement;
      e += t.energy;
      o += t.orientation;
      d += t.depth;
      b += t.body;
    }
    int n = all.size();
    return new CostTerms(s / n, x / n, e / n, o / n, d / n, b / n);
  }
}
