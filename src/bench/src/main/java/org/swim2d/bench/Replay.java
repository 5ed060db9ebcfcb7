package org.swim2d.bench;

import org.jbox2d.dynamics.Body;
import org.swim2d.control.Episode;
import org.swim2d.control.StepObserver;
import org.swim2d.control.Swimmer;

/**
 * JBox2D alone on an episode's own trajectory: the force and torque sums each body had before each world step of
 * a real episode (fluid and controllers applied), recorded once and written straight into a bare world's bodies.
 * Since JBox2D is deterministic, the bare world then moves exactly as the episode did ({@link #matches} checks
 * it), so its time is what JBox2D needs for this motion, joint limits and all; the episode's time minus it is
 * what swim2d adds.
 */
public final class Replay {
  private final BenchCase.Fixture fixture;
  private final boolean quiet;
  private final float[] forces; // per step, per body: fx, fy, torque
  private final boolean[] awake;
  private final int bodies;
  private final int steps;
  private final long episodeHash;

  private Replay(BenchCase.Fixture fixture, boolean quiet, float[] forces, boolean[] awake, int bodies,
      int steps, long episodeHash) {
    this.fixture = fixture;
    this.quiet = quiet;
    this.forces = forces;
    this.awake = awake;
    this.bodies = bodies;
    this.steps = steps;
    this.episodeHash = episodeHash;
  }

  /** Records the forces of one episode of {@code f}; the replay world uses the quiet or the stock broad phase. */
  public static Replay record(BenchCase.Fixture f, boolean quiet) {
    return record(f, quiet, f.steps());
  }

  /** As {@link #record(BenchCase.Fixture, boolean)} for an episode of {@code steps} steps. */
  public static Replay record(BenchCase.Fixture f, boolean quiet, int steps) {
    Episode e = f.evaluator().newEpisode(f.params());
    Swimmer s = e.swimmer();
    int n = s.bodyCount();
    float[] forces = new float[steps * n * 3];
    boolean[] awake = new boolean[steps * n];
    int[] k = {0};
    e.observe(new StepObserver() {
      @Override
      public void beforeStep(Episode ep) {
        int step = k[0]++;
        for (int i = 0; i < n; i++) {
          Body b = s.body(i);
          int at = (step * n + i) * 3;
          forces[at] = b.m_force.x;
          forces[at + 1] = b.m_force.y;
          forces[at + 2] = b.m_torque;
          awake[step * n + i] = b.isAwake();
        }
      }

      @Override
      public void afterStep(Episode ep) {}
    });
    if (!e.run(steps)) {
      throw new IllegalStateException(f.spec().id() + ": the recorded episode blew up");
    }
    long h = 1;
    for (int i = 0; i < n; i++) {
      h = hash(h, s.body(i));
    }
    e.release();
    return new Replay(f, quiet, forces, awake, n, steps, h);
  }

  /** Builds the bare world and steps it through the recorded forces; returns a hash of the final state. */
  public long run() {
    BareWorld w = BareWorld.build(fixture.spec(), fixture.settings(), fixture.settings().world(), quiet);
    for (int step = 0; step < steps; step++) {
      for (int i = 0; i < bodies; i++) {
        Body b = w.body(i);
        int at = (step * bodies + i) * 3;
        if (awake[step * bodies + i] && !b.isAwake()) {
          b.setAwake(true);
        }
        b.m_force.x = forces[at];
        b.m_force.y = forces[at + 1];
        b.m_torque = forces[at + 2];
      }
      w.step();
    }
    long h = 1;
    for (int i = 0; i < bodies; i++) {
      h = hash(h, w.body(i));
    }
    return h;
  }

  /** True if a replay ends in the episode's final state, bit for bit. */
  public boolean matches() {
    return run() == episodeHash;
  }

  private static long hash(long h, Body b) {
    for (float v : new float[] {b.getPosition().x, b.getPosition().y, b.getAngle(), b.getLinearVelocity().x,
        b.getLinearVelocity().y, b.getAngularVelocity()}) {
      h = h * 1_000_003L + Float.floatToRawIntBits(v);
    }
    return h;
  }
}
