package org.swim2d.gui.ui;

import org.swim2d.gui.sim.PlaybackClock;
import org.swim2d.gui.sim.Simulation;

/**
 * Playing the simulation in wall time: pause, single step, the playback speed, looping at the experiment's end,
 * and the camera following the characters. Each frame advances by the steps its wall time is worth
 * ({@link PlaybackClock}), never by a changed step.
 */
public final class Playback {
  private final SwimApp app;
  private final PlaybackClock clock = new PlaybackClock();
  private boolean paused;
  private boolean follow = true;
  private boolean loop;
  private double fps;

  Playback(SwimApp app) {
    this.app = app;
  }

  /** Advances by {@code realSeconds} of wall time unless paused; records a frame if anything moved. */
  public int tick(double realSeconds) {
    if (paused) {
      return 0;
    }
    Simulation sim = app.simulation();
    int n = clock.stepsFor(realSeconds, sim.episode().dt());
    for (int k = 0; k < n; k++) {
      if (loop && sim.pastEnd()) {
        sim.reset();
      }
      if (!sim.step()) {
        break;
      }
    }
    if (n > 0) {
      afterSteps();
    }
    return n;
  }

  /** One control step, paused. */
  public void stepOnce() {
    if (!paused) {
      setPaused(true);
    }
    app.simulation().step();
    afterSteps();
    app.changed();
  }

  private void afterSteps() {
    if (follow) {
      app.display().followCamera();
    }
    app.recording().capture();
  }

  /** Forgets the wall time owed: the episode (or its speed) starts again now. */
  void restartClock() {
    clock.clear();
  }

  public boolean paused() {
    return paused;
  }

  /** Pauses or resumes; pausing also stops a recording, as in the original. */
  public void setPaused(boolean p) {
    paused = p;
    if (p && app.recording().active()) {
      app.recording().stop();
    }
    clock.clear();
    app.changed();
  }

  public void togglePause() {
    setPaused(!paused);
  }

  public double speed() {
    return clock.speed();
  }

  public void setSpeed(double s) {
    clock.setSpeed(s);
    app.changed();
  }

  /** One step up or down the list of speeds. */
  public void changeSpeed(int direction) {
    double[] speeds = PlaybackClock.SPEEDS;
    int i = 0;
    for (int k = 0; k < speeds.length; k++) {
      if (speeds[k] <= clock.speed()) {
        i = k;
      }
    }
    setSpeed(speeds[Math.max(0, Math.min(speeds.length - 1, i + direction))]);
  }

  public boolean follow() {
    return follow;
  }

  public void setFollow(boolean f) {
    follow = f;
    app.changed();
  }

  public boolean loop() {
    return loop;
  }

  /** Start the episode again when it reaches the experiment's length. */
  public void setLoop(boolean l) {
    loop = l;
    app.changed();
  }

  /** The frames per second the window draws, shown in the title. */
  public double fps() {
    return fps;
  }

  public void setFps(double f) {
    fps = f;
  }
}
