package org.swim2d.control.steer;

/**
 * Lookahead-based line-of-sight guidance in the vertical plane (Fossen, Breivik and Skjetne 2003; Breivik and
 * Fossen 2004), on one straight leg from A to B, ending in pure pursuit of B (Coulter 1992).
 *
 * <p>In the start frame (x forward, h = -depth up), with the leg's angle alpha = atan2(B_h - A_h, B_x - A_x), the
 * swimmer's along-track distance s and cross-track error e = -(x - A_x) sin alpha + (h - A_h) cos alpha (> 0:
 * above the leg, for a leg swum towards +x), the desired heading is
 * {@code chi_d = alpha + atan(-e / Delta)}: the direction to the point Delta ahead of the swimmer's projection on
 * the leg. Once that point would lie beyond B (s + Delta > L), the point is B itself and
 * {@code chi_d = atan2(B - P)}: the swimmer chases the waypoint, so one that overshoots turns back to it instead of
 * swimming on along the leg's line. The two agree at s + Delta = L. A heading is a pitch: rad from the start
 * attitude, > 0 nose up, +-pi turned back.
 *
 * <p>A mutable result holder, so a follower computes it every step without allocating.
 */
public final class LineOfSight {
  private double heading;
  private double crossTrack;
  private double alongTrack;
  private double pathDepth;
  private double x;
  private double h;
  private double bx;
  private double bdepth;
  // The leg of the last update and what depends on it alone (its length, direction and angle alpha): a leg is the
  // same for many steps, so these are computed once per leg, with the same arithmetic, the same bits.
  private double legAx = Double.NaN;
  private double legAdepth;
  private double legBx;
  private double legBdepth;
  private double length;
  private double cos;
  private double sin;
  private double alpha;

  /**
   * Guidance for a swimmer at {@code (x, depth)} on the leg from {@code (ax, adepth)} to {@code (bx, bdepth)}
   * (all in the start frame, m) with lookahead {@code lookahead} (m, > 0).
   */
  public LineOfSight update(double x, double depth, double ax, double adepth, double bx, double bdepth,
      double lookahead) {
    double h = -depth;
    this.x = x;
    this.h = h;
    this.bx = bx;
    this.bdepth = bdepth;
    double dx = bx - ax;
    double dh = adepth - bdepth; // (-bdepth) - (-adepth)
    if (Double.compare(ax, legAx) != 0 || Double.compare(adepth, legAdepth) != 0 || Double.compare(bx, legBx) != 0
        || Double.compare(bdepth, legBdepth) != 0) { // bit for bit, so -0.0 is not 0.0
      legAx = ax;
      legAdepth = adepth;
      legBx = bx;
      legBdepth = bdepth;
      length = Math.sqrt(dx * dx + dh * dh);
      cos = dx / length;
      sin = dh / length;
      alpha = StrictMath.atan2(dh, dx);
    }
    if (length == 0) {
      // A leg of no length (a waypoint on its predecessor): chase the waypoint.
      crossTrack = 0;
      alongTrack = 0;
      pathDepth = bdepth;
      heading = distance() == 0 ? 0 : StrictMath.atan2(-bdepth - h, bx - x);
      return this;
    }
    double rx = x - ax;
    double rh = h + adepth;
    alongTrack = rx * cos + rh * sin;
    crossTrack = -rx * sin + rh * cos;
    double s = Math.max(0, Math.min(length, alongTrack));
    pathDepth = adepth + (bdepth - adepth) * (s / length);
    if (alongTrack + lookahead <= length) {
      heading = alpha + StrictMath.atan(-crossTrack / lookahead);
    } else {
      heading = StrictMath.atan2(-bdepth - h, bx - x);
    }
    return this;
  }

  /** chi_d, rad from the start attitude, in [-pi - pi/2, pi + pi/2] (wrap it before comparing). */
  public double heading() {
    return heading;
  }

  /** e, m: the signed distance from the leg's line (> 0 above it for a leg towards +x; left of its direction). */
  public double crossTrack() {
    return crossTrack;
  }

  /** s, m: how far along the leg the swimmer's projection is (0 at A, L at B). */
  public double alongTrack() {
    return alongTrack;
  }

  /** The leg's depth at the swimmer's projection, clamped to the leg, m. */
  public double pathDepth() {
    return pathDepth;
  }

  /** The swimmer's distance to B at the last update, m (computed when asked: a follower's tracker has its own). */
  public double distance() {
    return Math.hypot(bx - x, -bdepth - h);
  }
}
