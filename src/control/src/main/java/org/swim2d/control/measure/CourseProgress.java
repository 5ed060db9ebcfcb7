package org.swim2d.control.measure;

import org.swim2d.control.Episode;
import org.swim2d.control.Swimmer;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.control.steer.PathTracker;

/**
 * A course's waypoints as the path follower reaches them ({@link org.swim2d.control.steer.PathTracker}'s rule:
 * the root centre within the waypoint's radius, in order, at the time interpolated within the step,
 * {@link PathTracker#entered}; the start, (0, 0) of the start frame, counts at t = 0),
 * with each waypoint's closest approach before its time limit while it was the one steered to. What the
 * {@code waypoint} requirements and the {@code finish} objective read. Allocates nothing per step.
 */
final class CourseProgress {
  private final int swimmer;
  private final double[] wx;
  private final double[] wd;
  private final double[] radius;
  private final double[] limit;
  private final double[] reachedAt;
  private final double[] closest;
  private int next;
  private double time;
  /** The distance from waypoint {@code next} after the step before (NaN before one) and that step's time. */
  private double lastDistance = Double.NaN;
  private double lastTime;

  CourseProgress(MeasureContext c) {
    PathSpec path = c.path();
    if (path == null) {
      throw new IllegalArgumentException("a course quantity needs the experiment's path");
    }
    swimmer = c.swimmer();
    int n = path.size();
    wx = new double[n];
    wd = new double[n];
    radius = new double[n];
    limit = new double[n];
    reachedAt = new double[n];
    closest = new double[n];
    for (int k = 0; k < n; k++) {
      wx[k] = path.get(k).x();
      wd[k] = path.get(k).depth();
      radius[k] = path.get(k).radius();
      limit[k] = path.get(k).within();
    }
    java.util.Arrays.fill(reachedAt, Double.NaN);
    java.util.Arrays.fill(closest, Double.POSITIVE_INFINITY);
    advance(0, 0, 0);
  }

  void afterStep(Episode e) {
    Swimmer s = e.swimmer(swimmer);
    time = e.time();
    advance(s.root().getPosition().x - s.startX(), s.surface() - s.root().getPosition().y, time);
  }

  private void advance(double x, double depth, double t) {
    while (next < wx.length) {
      double d = Math.hypot(x - wx[next], depth - wd[next]);
      if (t <= limit[next] + 1e-9) {
        closest[next] = Math.min(closest[next], d);
      }
      if (d > radius[next]) {
        lastDistance = d;
        lastTime = t;
        break;
      }
      reachedAt[next] = PathTracker.entered(lastTime, lastDistance, t, d, radius[next]);
      lastDistance = Double.NaN;
      next++;
    }
  }

  int size() {
    return wx.length;
  }

  /** When waypoint k was reached, s, or NaN. */
  double reachedAt(int k) {
    return reachedAt[k];
  }

  /** The time of the last step observed, s. */
  double time() {
    return time;
  }

  /**
   * Waypoint k's requirement value, <= 0 iff it was reached by its time limit: (t_k - limit) / limit once
   * reached in time; else (miss_k - r_k) / r_k, with miss_k the closest approach before the limit, or for a
   * waypoint never steered to by then its predecessor's miss plus the leg between them (the distance still to
   * swim, so a search is led on from a waypoint it reaches to the next). Both are 0 at t_k = limit.
   */
  double value(int k) {
    if (!Double.isNaN(reachedAt[k]) && reachedAt[k] <= limit[k] + 1e-9) {
      return (reachedAt[k] - limit[k]) / limit[k];
    }
    return (miss(k) - radius[k]) / radius[k];
  }

  private double miss(int k) {
    if (closest[k] != Double.POSITIVE_INFINITY) {
      return closest[k];
    }
    double px = k == 0 ? 0 : wx[k - 1];
    double pd = k == 0 ? 0 : wd[k - 1];
    double before = k == 0 ? 0 : miss(k - 1);
    return before + Math.hypot(wx[k] - px, wd[k] - pd);
  }
}
