package org.swim2d.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;

/**
 * Where the drives are evaluated within a control step (docs/physics.md, "Convergence"): held (the original's, at
 * the control step's start t) or at every physics sub-step k, at t + k h with the root's state then. One sub-step is
 * the same arithmetic in both; with more, a sub-stepped drive follows its clock through the control step while the
 * step's totals of energy and work still run over all of its physics steps.
 */
class DriveUpdateTest {
  private static EpisodeSettings at(int substeps, DriveUpdate drive) {
    return EpisodeSettings.defaults().withWorld(WorldSettings.defaults().withSubsteps(substeps)
        .withIntegration(Integration.IMPLICIT).withDrive(drive));
  }

  /** Root x and y, energy and work summed over the control steps, after {@code steps} of them. */
  private static double[] run(CharacterSpec c, double[] x, EpisodeSettings s, long steps) {
    Episode e = Episode.of(c, x, s);
    double energy = 0;
    double work = 0;
    for (long k = 0; k < steps; k++) {
      assertTrue(e.step(), c.id() + " blew up");
      energy += e.swimmer().stepEnergy();
      work += e.swimmer().stepWork();
    }
    double[] r = {e.swimmer().root().getPosition().x, e.swimmer().root().getPosition().y, energy, work};
    e.release();
    return r;
  }

  @Test
  void withOnePhysicsStepBothDrivesAreTheSameArithmetic() {
    for (String id : new String[] {"tadpoleGait", "tadpole"}) { // servos and the balance layer; the paper's PD
      CharacterSpec c = TestCharacters.load(id);
      double[] x = TestCharacters.filled(c, 0.2);
      double[] held = run(c, x, at(1, DriveUpdate.HELD), 300);
      double[] sub = run(c, x, at(1, DriveUpdate.SUBSTEP), 300);
      for (int i = 0; i < held.length; i++) {
        assertEquals(Double.doubleToRawLongBits(held[i]), Double.doubleToRawLongBits(sub[i]), id + " component " + i);
      }
    }
  }

  @Test
  void aSubstepDriveFollowsItsClockThroughTheControlStep() {
    CharacterSpec c = TestCharacters.load("tadpoleGait");
    double[] x = TestCharacters.filled(c, 0.2);
    for (DriveUpdate mode : DriveUpdate.values()) {
      Episode e = Episode.of(c, x, at(4, mode));
      GaitDrive g = (GaitDrive) e.swimmer().drive(e.swimmer().driveCount() - 1);
      double h = 1.0 / 240;
      double[] phase0 = new double[1];
      int[] seen = new int[1];
      e.observePhysics(new PhysicsObserver() {
        @Override
        public void beforePhysicsStep(Episode ep) {
          int k = ep.substep();
          if (k == 0) {
            phase0[0] = g.lastPhase();
          }
          // held: the phase of the control step's start; substep: that of t + k h (s = t / T + phase)
          double expected = phase0[0] + (mode == DriveUpdate.SUBSTEP ? k * h / g.period() : 0);
          assertEquals(expected, g.lastPhase(), 1e-12, mode + " at sub-step " + k);
          seen[0]++;
        }

        @Override
        public boolean afterPhysicsStep(Episode ep) {
          return true;
        }
      });
      assertTrue(e.run(30));
      assertEquals(120, seen[0]);
      e.release();
    }
  }

  @Test
  void theStepsTotalsRunOverAllItsPhysicsStepsWhenTheDriveIsReevaluated() {
    CharacterSpec c = TestCharacters.load("tadpoleGait");
    Episode e = Episode.of(c, TestCharacters.filled(c, 0.2), at(4, DriveUpdate.SUBSTEP));
    double[] sum = new double[1];
    e.observePhysics(new PhysicsObserver() {
      @Override
      public void beforePhysicsStep(Episode ep) {
        if (ep.substep() == 0) {
          sum[0] = 0;
        }
      }

      @Override
      public boolean afterPhysicsStep(Episode ep) {
        sum[0] += ep.swimmer().subStepWork();
        return true;
      }
    });
    double total = 0;
    for (int k = 0; k < 120; k++) {
      assertTrue(e.step());
      assertEquals(sum[0], e.swimmer().stepWork(), 1e-12 * Math.max(1, sum[0]), "step " + k);
      total += sum[0];
    }
    assertTrue(total > 0.1, "the servos work: " + total + " J");
    e.release();
    // ... and it is another controller than the held one, whose servo speeds jump once per control step
    double[] held = run(c, TestCharacters.filled(c, 0.2), at(4, DriveUpdate.HELD), 120);
    double[] sub = run(c, TestCharacters.filled(c, 0.2), at(4, DriveUpdate.SUBSTEP), 120);
    assertNotEquals(held[3], sub[3]);
    assertEquals(held[0], sub[0], 0.05, "but it swims the same way, within a few cm in 2 s");
  }

  @Test
  void aSubstepDriveAllocatesNothingPerStep() {
    com.sun.management.ThreadMXBean threads =
        (com.sun.management.ThreadMXBean) java.lang.management.ManagementFactory.getThreadMXBean();
    org.junit.jupiter.api.Assumptions.assumeTrue(threads.isThreadAllocatedMemorySupported());
    threads.setThreadAllocatedMemoryEnabled(true);
    for (String id : new String[] {"tadpoleGait", "tadpole"}) {
      CharacterSpec c = TestCharacters.load(id);
      Episode e = Episode.of(c, TestCharacters.filled(c, 0.2), at(4, DriveUpdate.SUBSTEP));
      e.run(60);
      long best = Long.MAX_VALUE;
      for (int attempt = 0; attempt < 5; attempt++) {
        long t0 = threads.getCurrentThreadAllocatedBytes();
        long t1 = threads.getCurrentThreadAllocatedBytes();
        e.run(200);
        long t2 = threads.getCurrentThreadAllocatedBytes();
        best = Math.min(best, (t2 - t1) - (t1 - t0));
      }
      assertEquals(0, best, id);
      e.release();
    }
  }
}
