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
    // the best of seeds 1..5 of each experiment (scripts/reproduce-paper.sh, docs/results.md)
    "humanCrawl.csv, humanCrawl, default, 367.24419812433575, 0.4972832500934601",
    "humanCrawlRefTraj.csv, humanCrawlRefTraj, default, 120727.78320310658, 3.7880725860595703",
    "humanFly.csv, humanFly, default, 224.16548833123807, 0.7077550292015076",
    "humanFlyPolyTraj.csv, humanFlyPolyTraj, default, 46722.014292578315, 2.243006467819214",
    "humanFlyRefTraj.csv, humanFlyRefTraj, default, 83186.46613273684, 2.678722620010376",
    "humanFlyTimePhase.csv, humanFlyTimePhase, default, 98906.83924137929, 3.0132622718811035",
    "paddle.csv, paddle, default, 1243.829787249256, -0.035039886832237244",
    "paddle_energy1.csv, paddle, energy1, 195.2026505157927, 3.2125589847564697",
    "paddle_energy2.csv, paddle, energy2, 776.9800208418192, 9.237462997436523",
    "paddle_energy3.csv, paddle, energy3, 1989.6147795955337, 22.581647872924805",
    "paddle_orientation1.csv, paddle, orientation1, 168.8419197149342, 3.484748125076294",
    "paddle_orientation2.csv, paddle, orientation2, 823.2725846316316, 6.3335418701171875",
    "paddle_orientation3.csv, paddle, orientation3, 2507.0797714528926, 10.018630981445312",
    "paddle_speed1.csv, paddle, speed1, 170.56929939653492, 3.0877633094787598",
    "paddle_speed2.csv, paddle, speed2, 709.614969866816, 8.505326271057129",
    "paddle_speed3.csv, paddle, speed3, 1422.912874047226, 32.73770523071289",
    "tadpole.csv, tadpole, default, 9.5367431640625e-07, 4.999999046325684",
    "tadpoleGaussMotor.csv, tadpoleGaussMotor, default, 2.8522770404815674, 2.1477229595184326",
    "tadpoleSineMotor.csv, tadpoleSineMotor, default, 0.0058574676513671875, 4.994142532348633",
    "tadpole_highIters.csv, tadpole, highIters, 0.0005879402160644531, 5.0005879402160645",
    "tadpole_lowIters.csv, tadpole, lowIters, 4.264817178249359, 0.7351828217506409",
    "tadpole_medIters.csv, tadpole, medIters, 1.9618189334869385, 3.0381810665130615",
    // the swimming humans (scripts/human-swim.sh, docs/human.md): robust costs over four fluids
    "humanFlySwim.csv, humanFlySwim, default, 227.28161716245467, 7.514127731323242",
    "humanCrawlSwim.csv, humanCrawlSwim, default, 422.61658920082675, 8.893110275268555"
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
