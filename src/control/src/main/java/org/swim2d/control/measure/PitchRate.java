package org.swim2d.control.measure;

import java.util.Set;
import org.swim2d.control.Episode;
import org.swim2d.control.Swimmer;

/**
 * {@code pitchRate}: the mean rate of the root's unwrapped angle over the counted window,
 * (theta_end - theta_settle) / (t_end - t_settle), rad/s, > 0 nose up (counter-clockwise, x ahead, y up), with
 * t_settle the end of the last step within the settling time (0 without one: the whole episode, from the start
 * angle). JBox2D keeps a body's angle unwrapped, so a full loop counts 2 pi: what a manoeuvre stroke (climb, dive,
 * turn) is asked to rotate (docs/steering.md, "Manoeuvre strokes").
 */
final class PitchRate implements Measure {
  static final Quantity QUANTITY = Quantity.of("pitchRate", "rad/s", 0.1, Set.of(Side.AT_LEAST, Side.AT_MOST),
      false, "mean rate of the root's unwrapped angle over the counted window, (theta_end - theta_settle) / "
          + "(t_end - settle), > 0 nose up", PitchRate::new);

  private final MeasureContext context;
  private boolean started;
  private double angleSettle;
  private double tSettle;
  private double angle;
  private double t;

  PitchRate(MeasureContext context) {
    this.context = context;
  }

  @Override
  public void afterStep(Episode e) {
    Swimmer s = e.swimmer(context.swimmer());
    if (!started) {
      angleSettle = s.startAngle();
      started = true;
    }
    angle = s.root().getAngle();
    t = e.time();
    if (!context.counted(e)) {
      angleSettle = angle;
      tSettle = t;
    }
  }

  @Override
  public double least() {
    return t > tSettle ? (angle - angleSettle) / (t - tSettle) : Double.NaN;
  }
}
