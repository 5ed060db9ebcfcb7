package org.swim2d.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ClaimsTest {
  @Test
  void tadpoleNeedsFourOfFiveSeedsWithinOneCentimetre(@TempDir Path root) throws Exception {
    double[] x = {5.001, 4.995, 5.02, 5.0, 4.989};
    for (int s = 1; s <= 5; s++) {
      SyntheticRuns.seed(root, "tadpole_highIters", s, Math.abs(5 - x[s - 1]), x[s - 1]);
    }
    Claims.Claim c = claims(root).tadpoleGoal();
    assertEquals(Boolean.FALSE, c.met());
    assertTrue(c.evidence().startsWith("3 of 5 seeds"), c.evidence());

    SyntheticRuns.seed(root, "tadpole_highIters", 3, 0.002, 5.002);
    assertEquals(Boolean.TRUE, claims(root).tadpoleGoal().met());
  }

  @Test
  void paddleSpeedComparesTheMedianWithTheOriginals(@TempDir Path root) throws Exception {
    double[] costs = {600, 700, 650, 640, 800};
    for (int s = 1; s <= 5; s++) {
      SyntheticRuns.seed(root, "paddle_speed2", s, costs[s - 1], 8);
    }
    Claims.Claim c = claims(root).paddleSpeed(2);
    assertEquals(Boolean.TRUE, c.met(), c.evidence());
    assertTrue(c.evidence().startsWith("median 650.0"), c.evidence());
    assertNull(claims(root).paddleSpeed(1).met(), "no runs: not checked, never met");
  }

  @Test
  void shoulderPhaseComparesTheRoll(@TempDir Path root) throws Exception {
    SyntheticRuns.seed(root, "humanFlyRefTraj_default", 1, 10, 1);
    SyntheticRuns.seed(root, "humanFlyTimePhase_default", 3, 10, 1);
    assertEquals(Boolean.TRUE, claims(root).shoulderPhase("").met());
    assertNull(claims(root).shoulderPhase("reaction-torque").met());
  }

  private static Claims claims(Path root) throws Exception {
    return new Claims(ResultsDocument.byKey(RunGroup.readAll(root)));
  }
}
