package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.lang.management.ManagementFactory;
import org.junit.jupiter.api.Test;

/** FluidController.apply() allocates nothing, measured with the JVM's per-thread allocation counter. */
class AllocationTest {
  private static final com.sun.management.ThreadMXBean THREADS =
      (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();

  /** Bytes this thread allocates while running {@code task}, minus the counter's own cost; best of 5 tries. */
  private static long allocatedBy(Runnable task) {
    long best = Long.MAX_VALUE;
    for (int attempt = 0; attempt < 5; attempt++) {
      long t0 = THREADS.getCurrentThreadAllocatedBytes();
      long t1 = THREADS.getCurrentThreadAllocatedBytes();
      task.run();
      long t2 = THREADS.getCurrentThreadAllocatedBytes();
      best = Math.min(best, (t2 - t1) - (t1 - t0));
    }
    return best;
  }

  @Test
  void applyAllocatesNothing() {
    assumeTrue(THREADS.isThreadAllocatedMemorySupported(), "no per-thread allocation counter on this JVM");
    THREADS.setThreadAllocatedMemoryEnabled(true);
    // Every path: partly and wholly wet polygons, a circle, drag, lift, a current, a jointed pair.
    Scenes.Busy scene = Scenes.Busy.create();
    for (int k = 0; k < 90; k++) {
      scene.step();
    }
    FluidController fluid = scene.world().fluid();
    Runnable thousandSteps = () -> {
      for (int i = 0; i < 1000; i++) {
        fluid.apply();
      }
    };
    for (int warm = 0; warm < 20; warm++) { // interpreter and JIT tiers alike must not allocate
      thousandSteps.run();
    }
    assertTrue(fluid.pieceCount() >= 4 && fluid.dragSampleCount() > 0 && fluid.liftSampleCount() > 0,
        "the scene exercises buoyancy, drag and lift");

    // The probe sees allocation at all: 1000 small arrays register.
    Object[] sink = new Object[1];
    long control = allocatedBy(() -> {
      for (int i = 0; i < 1000; i++) {
        sink[0] = new byte[16];
      }
    });
    assertTrue(control >= 16_000, "allocation counter works: " + control);

    assertEquals(0, allocatedBy(thousandSteps));
  }

  @Test
  void theHydrodynamicModelsStepAllocatesNothing() {
    assumeTrue(THREADS.isThreadAllocatedMemorySupported(), "no per-thread allocation counter on this JVM");
    THREADS.setThreadAllocatedMemoryEnabled(true);
    Scenes.Busy scene = Scenes.Busy.create();
    SwimWorld w = scene.world();
    w.fluid().setParams(FluidParams.hydrodynamic().withFlowVelocity(0.3));
    for (int k = 0; k < 90; k++) {
      scene.step();
    }
    // The forces, the added mass lent for the step and the implicit step over the hinged paddle (the world step
    // between them is JBox2D's).
    FluidController f = w.fluid();
    Runnable thousandSteps = () -> {
      for (int i = 0; i < 1000; i++) {
        f.apply();
        f.lendAddedMass(1 / 60.0);
        f.integrateAddedMass(1 / 60.0);
      }
    };
    // Until the JIT has compiled it (before that about 1.5 kB a call go to the lower tiers' temporaries).
    for (int warm = 0; warm < 200 && allocatedBy(thousandSteps) > 0; warm++) {
      thousandSteps.run();
    }
    FluidController fluid = w.fluid();
    assertTrue(fluid.pieceCount() >= 4 && fluid.dragSampleCount() > 0 && fluid.frictionSampleCount() > 0
        && fluid.liftSampleCount() > 0 && fluid.addedMass(0, 2) > 0, "the scene exercises every hydrodynamic force");
    assertEquals(0, allocatedBy(thousandSteps));
  }

  @Test
  void theImplicitDragAllocatesNothing() {
    assumeTrue(THREADS.isThreadAllocatedMemorySupported(), "no per-thread allocation counter on this JVM");
    THREADS.setThreadAllocatedMemoryEnabled(true);
    Scenes.Busy scene = Scenes.Busy.create();
    SwimWorld w = scene.world();
    w.setSettings(w.settings().withIntegration(Integration.IMPLICIT));
    for (int k = 0; k < 90; k++) {
      scene.step();
    }
    FluidController f = w.fluid();
    Runnable thousandSteps = () -> {
      for (int i = 0; i < 1000; i++) {
        f.apply(); // the paper's forces, each body's drag replaced by its linearised backward Euler step
      }
    };
    for (int warm = 0; warm < 200 && allocatedBy(thousandSteps) > 0; warm++) {
      thousandSteps.run();
    }
    assertTrue(f.dragSampleCount() > 0, "the scene exercises the drag");
    assertEquals(0, allocatedBy(thousandSteps));
  }
}
