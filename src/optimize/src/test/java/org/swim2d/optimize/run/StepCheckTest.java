package org.swim2d.optimize.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.load.CharacterLoader;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;
import org.swim2d.search.Evaluation;

/**
 * A stroke that meets its requirements only at the run's physics step is not feasible to the search: the step check
 * evaluates it again at half the step and tells the worse values (docs/optimizer.md, "The step check").
 */
class StepCheckTest {
  @TempDir Path dir;

  private static final double[] START = new double[58]; // the eel's layout: every slot at its centre

  @Test
  void theWorseOfTheTwoStepsIsTold() {
    Evaluation a = Evaluation.of(1.0, -0.5, 0.2);
    Evaluation b = Evaluation.of(2.0, -0.7, 0.1);
    assertEquals(Evaluation.of(2.0, -0.5, 0.2), StepCheck.worse(a, b));
    assertTrue(Double.isNaN(StepCheck.worse(a, Evaluation.of(Double.NaN, 0, 0)).value()), "a blow-up stays one");
  }

  @Test
  void aRequirementThatHoldsOnlyAtTheCoarseStepIsNotMet() throws IOException {
    CharacterSpec eel = CharacterLibrary.locate().load("eel");
    ExperimentSpec e = eel.experiment(null);
    EpisodeSettings coarse = EpisodeSettings.of(e);
    int n = coarse.world().substeps();
    double fast = speed(new Evaluator(eel, e, coarse));
    double fine = speed(new Evaluator(eel, e, coarse.withWorld(coarse.world().withSubsteps(2 * n))));
    assertTrue(fast != fine, "the start stroke's speed depends on the step: " + fast + ", " + fine);
    // A speed bound between the two: met at the run's step, missed at half of it (or the other way round).
    double bound = (fast + fine) / 2;
    String side = fast > fine ? "atLeast" : "atMost";
    Path file = dir.resolve("eelBound.json");
    Files.writeString(file, """
        {"id": "eelBound", "base": "%s", "experiments": [{"name": "default", "seconds": 12, "settle": 2,
          "fluid": {"dragExponent": 2}, "setPoint": {"depth": 0.5},
          "requirements": {"speed": {"%s": %s}}, "objective": {"minimize": "work"}}]}"""
        .formatted(eel.source().toAbsolutePath(), side, Double.toString(bound)));
    CharacterSpec c = CharacterLoader.load(file);
    Evaluator nominal = new Evaluator(c, c.experiment(null), EpisodeSettings.of(c.experiment(null)));
    assertTrue(nominal.evaluation(START).feasible(), "holds at the run's step");

    StepCheck check = StepCheck.of(nominal);
    // The default world of requirements (docs/physics.md, "The default"): 60 x 16, the implicit drag, the drives
    // evaluated at every sub-step; checked at 60 x 32 in the same.
    assertEquals(WorldSettings.defaults().withSubsteps(16).withIntegration(Integration.IMPLICIT)
        .withDrive(DriveUpdate.SUBSTEP), coarse.world());
    assertEquals(coarse.world().withSubsteps(32), check.finerWorld());
    assertEquals(2 * n, check.finerWorld().substeps());
    assertEquals(nominal.settings().world().hz(), check.finerWorld().hz(), "the same control rate");
    Evaluation told = check.evaluate(START);
    assertFalse(told.feasible(), "not at half the step: " + told);
    assertEquals(nominal.evaluation(START).constraints().size(), told.constraints().size());

    Map<String, Object> record = check.record(START);
    assertEquals(true, record.get("checked"));
    assertEquals(2 * n, record.get("substeps"));
    assertEquals(false, record.get("holds"));
    @SuppressWarnings("unchecked")
    Map<String, Object> speed = (Map<String, Object>) ((Map<String, Object>) record.get("requirements")).get("speed");
    assertEquals(fine, (Double) speed.get("value"), 1e-12);
    assertEquals(false, speed.get("holds"));
  }

  /** The speed requirement's value for the start stroke. */
  private static double speed(Evaluator ev) {
    return ev.evaluate(START).goals().requirements().stream().filter(r -> r.name().equals("speed")).findFirst()
        .orElseThrow().value();
  }

  @Test
  void aWorldThatCannotBeHalvedIsNotChecked() {
    CharacterSpec eel = CharacterLibrary.locate().load("eel");
    ExperimentSpec e = eel.experiment(null);
    Evaluator nominal = new Evaluator(eel, e, EpisodeSettings.of(e).withWorld(WorldSettings.defaults()
        .withSubsteps(WorldSettings.MAX_SUBSTEPS)));
    StepCheck check = StepCheck.of(nominal);
    assertNull(check.finerWorld());
    assertEquals(Map.of("checked", false), check.record(START));
  }
}
