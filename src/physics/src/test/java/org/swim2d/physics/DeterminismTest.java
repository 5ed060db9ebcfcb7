package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;

/** The same scene gives bit-identical states, in sequence and on parallel threads (fresh world each run). */
class DeterminismTest {
  private static final int STEPS = 600;

  private static long run() {
    Scenes.Busy scene = Scenes.Busy.create();
    for (int k = 0; k < STEPS; k++) {
      scene.step();
    }
    return Scenes.stateHash(scene.world());
  }

  @Test
  void sameSceneTwiceGivesTheSameBits() {
    long first = run();
    assertEquals(first, run());
    // The scene really moves: the hash differs from the start state.
    assertNotEquals(Scenes.stateHash(Scenes.Busy.create().world()), first);
  }

  @Test
  void parallelRunsMatchTheSerialOne() throws Exception {
    long serial = run();
    ExecutorService pool = Executors.newFixedThreadPool(4);
    try {
      List<Future<Long>> runs = new ArrayList<>();
      for (int i = 0; i < 8; i++) {
        runs.add(pool.submit(DeterminismTest::run));
      }
      for (Future<Long> r : runs) {
        assertEquals(serial, r.get());
      }
    } finally {
      pool.shutdownNow();
    }
  }
}
