package org.swim2d.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RunGroupTest {
  @Test
  void namesSeedsAndTheBestRun(@TempDir Path root) throws Exception {
    SyntheticRuns.seed(root, "humanFlyRefTraj_default.legacy-reaction-torque", 2, 5.0, 1);
    SyntheticRuns.seed(root, "humanFlyRefTraj_default.legacy-reaction-torque", 1, 5.0, 2);
    SyntheticRuns.seed(root, "humanFlyRefTraj_default.legacy-reaction-torque", 3, 7.0, 3);
    RunGroup g = RunGroup.read(root.resolve("humanFlyRefTraj_default.legacy-reaction-torque"));
    assertEquals("humanFlyRefTraj", g.character());
    assertEquals("default", g.experiment());
    assertEquals("reaction-torque", g.legacy());
    assertEquals(List.of(1, 2, 3), g.seeds());
    assertEquals(1, g.best().seed(), "equal costs: the lower seed wins");
    assertEquals(2, g.summary(Evaluation::finalX).median());
    assertEquals("humanFlyRefTraj_default.legacy-reaction-torque", g.key());
  }

  @Test
  void experimentNamesAfterTheLastUnderscore(@TempDir Path root) throws Exception {
    SyntheticRuns.seed(root, "paddle_speed2", 1, 700, 8);
    RunGroup g = RunGroup.readAll(root).get(0);
    assertEquals("paddle", g.character());
    assertEquals("speed2", g.experiment());
    assertEquals("", g.legacy());
    assertEquals(8, g.best().trace().x()[1]);
  }

  @Test
  void aSeedWithoutItsEvaluationIsAnError(@TempDir Path root) throws Exception {
    Path s = SyntheticRuns.seed(root, "tadpole_default", 1, 1, 5);
    Files.delete(s.resolve("eval.json"));
    assertThrows(IOException.class, () -> RunGroup.read(root.resolve("tadpole_default")));
  }
}
