package org.swim2d.gui.sim;

/**
 * Turns real time into a whole number of fixed simulation steps at a playback speed (0.25x to 8x real time).
 * The steps themselves never change: only how many are taken per displayed frame, so what is shown is the same
 * episode the optimizer evaluated at any speed.
 */
public final class PlaybackClock {
  /** The speeds offered, times real time. */
  public static final double[] SPEEDS = {0.25, 0.5, 1, 2, 4, 8};
  /** Real time per frame counted at most, s: a stalled frame does not make the simulation jump ahead. */
  public static final double MAX_FRAME_SECONDS = 0.1;
  /** Steps per frame at most, whatever the Hz and speed. */
  public static final int MAX_STEPS_PER_FRAME = 200;

  private double speed = 1;
  private double pending;

  public double speed() {
    return speed;
  }

  public void setSpeed(double s) {
    if (!(s > 0) || Double.isInfinite(s)) {
      throw new IllegalArgumentException("speed must be > 0, was " + s);
    }
    speed = s;
  }

  /** Forgets the fraction of a step carried over (after a reset or a pause). */
  public void clear() {
    pending = 0;
  }

  /** Steps to take for {@code realSeconds} of wall time at step length {@code dt}. */
  public int stepsFor(double realSeconds, double dt) {
    pending += Math.min(Math.max(realSeconds, 0), MAX_FRAME_SECONDS) * speed;
    int n = (int) Math.floor(pending / dt + 1e-9);
    pending -= n * dt;
    if (pending < 0) {
      pending = 0;
    }
    if (n > MAX_STEPS_PER_FRAME) {
      n = MAX_STEPS_PER_FRAME;
      pending = 0;
    }
    return n;
  }
}
