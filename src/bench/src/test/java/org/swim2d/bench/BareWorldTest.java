package org.swim2d.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.joints.Joint;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.swim2d.control.Episode;
import org.swim2d.control.Swimmer;

/**
 * The bench's lower bounds are the episode's own world: the bare world has the same bodies, joints and settings
 * (same bits when stepped without forces), and a replay of an episode's forces retraces it exactly.
 */
class BareWorldTest {

  private static long hash(long h, Body b) {
    for (float v : new float[] {b.getPosition().x, b.getPosition().y, b.getAngle(), b.getLinearVelocity().x,
        b.getLinearVelocity().y, b.getAngularVelocity(), b.getMass(), b.getInertia()}) {
      h = h * 1_000_003L + Float.floatToRawIntBits(v);
    }
    return h;
  }

  @ParameterizedTest
  @EnumSource(BenchCase.class)
  void bareWorldIsTheEpisodesWorldWithoutFluidAndControllers(BenchCase c) {
    BenchCase.Fixture f = c.load();
    Episode e = f.evaluator().newEpisode(f.params());
    Swimmer s = e.swimmer();
    for (int i = 0; i < s.bodyCount(); i++) {
      e.world().fluid().remove(s.body(i));
    }
    BareWorld bare = f.bare();
    assertEquals(e.world().world().getBodyCount(), bare.world().getBodyCount());
    assertEquals(e.world().world().getJointCount(), bare.world().getJointCount());
    for (Joint a = e.world().world().getJointList(), b = bare.world().getJointList(); a != null;
        a = a.getNext(), b = b.getNext()) {
      assertEquals(a.getType(), b.getType());
      assertEquals(a.getCollideConnected(), b.getCollideConnected());
    }
    for (int k = 0; k < f.steps(); k++) {
      e.world().stepWorld(); // no fluid (no bodies registered), no actuate
      bare.step();
    }
    long episodeHash = 1;
    long bareHash = 1;
    for (int i = 0; i < s.bodyCount(); i++) {
      episodeHash = hash(episodeHash, s.body(i));
      bareHash = hash(bareHash, bare.body(i));
    }
    assertEquals(episodeHash, bareHash);
    e.release();
  }

  @ParameterizedTest
  @EnumSource(BenchCase.class)
  void replayRetracesTheEpisode(BenchCase c) {
    BenchCase.Fixture f = c.load();
    assertTrue(Replay.record(f, false).matches(), "stock broad phase");
    assertTrue(Replay.record(f, true).matches(), "quiet broad phase");
  }
}
