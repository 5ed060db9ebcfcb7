package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Paths;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.spec.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.io.ParameterSet;

/**
 * The curated files in {@code params/} replay to their recorded cost and displacement. The golden numbers are
 * written here, not read from the files: change them on purpose (with the files, when a physics or cost change
 * is meant to move them), never loosen the tolerance.
 */
class RegressionTest {
  private static final double RELATIVE = 1e-9;

  @ParameterizedTest(name = "{0}")
  @CsvSource({
    // file,           character, experiment, cost,                final x (displacement), m
    "tadpole.csv,      tadpole,   default,    9.5367431640625E-6,  5.000009536743164",
    "paddle_speed2.csv, paddle,   speed2,     757.6514415304409,   8.300509452819824"
  })
  void replayGivesTheGoldenCostAndDisplacement(String file, String character, String experiment, double cost,
      double displacement) {
    CharacterSpec c = CharacterLibrary.locate().load(character);
    ParameterSet p = ParameterFile.read(Paths.get(Cli.params(file)), c.layout());
    EpisodeResult r = new Evaluator(c, c.experiment(experiment), EpisodeSettings.defaults()).evaluate(p.toArray());

    assertEquals(cost, r.cost(), RELATIVE * Math.abs(cost), file + " cost");
    assertEquals(displacement, r.finalX(), RELATIVE * Math.abs(displacement), file + " displacement");
    assertEquals(cost, p.cost().orElseThrow(), RELATIVE * Math.abs(cost), file + " records its cost");
    assertEquals(experiment, p.get("experiment").orElseThrow());
  }
}
