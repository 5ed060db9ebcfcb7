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
  void paddleSpeedComparesThirtySeedsWithTheOriginalsSameSeedsAndShowsCommons(@TempDir Path root) throws Exception {
    // The original's speed2 over randomSeed 1..30: median 780.9 (docs/original.md section 14).
    double[] original = OriginalFacts.load().paddleSeeds(2);
    assertEquals(30, original.length);
    assertEquals(798.4, original[0]);
    for (int s = 1; s <= 30; s++) {
      // Ours: seeds 1..5 just below the original's same seed, the others at 788.7 (below 8 more of its seeds);
      // the median 1 % above the original's.
      SyntheticRuns.seed(root, "paddle_speed2", s, s <= 5 ? original[s - 1] - 1 : 788.7, 8);
      SyntheticRuns.seed(root, "paddle_speed2.strategy-commons", s, 700 + s, 8);
    }
    Claims.Claim c = claims(root).paddleSpeed(2);
    assertEquals(Boolean.FALSE, c.met(), c.evidence());
    assertTrue(c.evidence().startsWith("median 788.7 (quartiles "), c.evidence());
    // Quartiles of type 7 on both sides (docs/original.md section 14 quotes the original's of type 6: 701.7 / 792.6).
    assertTrue(c.evidence().contains("against the original's 781.0 (quartiles 708.3 / 792.5, 595.6 to 804.9)"),
        c.evidence());
    assertTrue(c.evidence().contains("lower than the original's same seed on 13 of 30"), c.evidence());
    assertTrue(c.evidence().contains("Commons Math: 715.5"), c.evidence());
    assertTrue(c.claim().endsWith("at most the original's over the same seeds (781.0)"), c.claim());

    for (int s = 1; s <= 30; s++) {
      SyntheticRuns.seed(root, "paddle_speed2", s, 700, 8);
    }
    assertEquals(Boolean.TRUE, claims(root).paddleSpeed(2).met());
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
    return new Claims(ResultsDocument.byKey(RunGroup.readAll(root)), OriginalFacts.load());
  }
}
