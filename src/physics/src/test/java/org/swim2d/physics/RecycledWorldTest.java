package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import org.jbox2d.dynamics.World;
import org.junit.jupiter.api.Test;

/** A released SwimWorld's JBox2D world is reused by the next one on the thread, which runs as on a new world. */
class RecycledWorldTest {
  private static final int STEPS = 300;

  private static long run(Scenes.Busy scene) {
    for (int k = 0; k < STEPS; k++) {
      scene.step();
    }
    return Scenes.stateHash(scene.world());
  }

  /** Hash of the busy scene on a thread that has never released a world: a new World. */
  private static long onNewWorld() throws Exception {
    ExecutorService t = Executors.newSingleThreadExecutor();
    try {
      return t.submit(() -> run(Scenes.Busy.create())).get();
    } finally {
      t.shutdown();
    }
  }

  @Test
  void theNextWorldOnTheThreadIsTheReleasedOneAndStepsAsANewOne() throws Exception {
    long fresh = onNewWorld();
    ExecutorService t = Executors.newSingleThreadExecutor();
    try {
      t.submit(() -> {
        Scenes.Busy first = Scenes.Busy.create();
        World used = first.world().world();
        assertEquals(fresh, run(first));
        first.world().release();
        for (int round = 0; round < 3; round++) {
          Scenes.Busy next = Scenes.Busy.create();
          assertSame(used, next.world().world(), "reused");
          assertEquals(fresh, run(next), "round " + round);
          next.world().release();
        }
        return null;
      }).get();
    } finally {
      t.shutdown();
    }
  }

  @Test
  void aReleasedWorldCannotBeUsedAndAnUnreleasedOneIsNotShared() {
    Scenes.Busy a = Scenes.Busy.create();
    Scenes.Busy b = Scenes.Busy.create();
    assertNotSame(a.world().world(), b.world().world());
    a.world().release();
    a.world().release(); // twice is fine
    assertThrows(IllegalStateException.class, () -> a.world().world());
    assertThrows(IllegalStateException.class, a::step);
    b.step();
    b.world().release();
  }
}
