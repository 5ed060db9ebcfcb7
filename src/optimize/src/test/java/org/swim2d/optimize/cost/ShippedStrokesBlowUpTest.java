package org.swim2d.optimize.cost;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.swim2d.control.BlowUp;
import org.swim2d.control.BlowUpDetector;
import org.swim2d.control.Episode;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.StepObserver;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.io.ParameterSet;
import org.swim2d.physics.FluidParams;

/**
 * Every shipped stroke (params/*.csv) replays at its experiment's settings with no blow-up of any cause, and
 * prints how close it came to each tolerance (docs/physics.md, "Blow-ups").
 */
class ShippedStrokesBlowUpTest {
  /**
   * The shipped strokes that blow up today, to be optimized again under a converged step: both course strokes hit
   * JBox2D's rotation cap with their smallest body (the eel's 12-g tail tip within 0.3 s, the tadpole's 55-g fin at
   * 9.6 s, near its last waypoint); the turtle's and the manta's steering strokes, made at 60 x 1 before the
   * detector, tear a joint apart (turtle) and hit the cap (manta) there and swim clean at their experiment's default
   * step and at half of it (ShippedSteerStrokeTest, docs/steering.md); the eel's steering stroke, made at the
   * default (60 x 16, implicit drag), hits the cap at the 60 x 1 of this replay within 2 s; a stroke taken off
   * this list must replay clean.
   */
  private static final Map<String, BlowUp> BLOWN = Map.of("eelCourse.csv", BlowUp.CAP,
      "tadpoleGaitCourse.csv", BlowUp.CAP, "turtle_steer.csv", BlowUp.JOINT, "manta_steer.csv", BlowUp.CAP,
      "eelCourse_steer.csv", BlowUp.CAP);
  /**
   * The paper's strokes that reach a blow-up their experiment of eq.-9 weights tolerates (the original's rules):
   * the fastest paddle turns at the rotation cap, pi/2 per step, from its eighth step on.
   */
  private static final Map<String, BlowUp> TOLERATED = Map.of("paddle_speed3.csv", BlowUp.CAP);

  static Stream<String> files() throws IOException {
    try (Stream<Path> s = Files.list(root().resolve("params"))) {
      return s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".csv")).sorted().toList().stream();
    }
  }

  static Path root() {
    return Paths.get(System.getProperty("swim2d.root", "../..")).toAbsolutePath().normalize();
  }

  @ParameterizedTest(name = "{0}")
  @MethodSource("files")
  void replaysWithoutBlowingUp(String file) {
    String id = file.substring(0, file.length() - 4).split("_")[0];
    CharacterSpec c = CharacterLibrary.locate().load(id);
    ParameterSet p = ParameterFile.read(root().resolve("params").resolve(file), c.layout());
    ExperimentSpec x = c.experiment(p.get("experiment").filter(n -> c.findExperiment(n).isPresent()).orElse(null));
    EpisodeSettings settings = EpisodeSettings.defaults().withFluid(x.fluidOver(FluidParams.water()));
    Margins m = new Margins();
    EpisodeResult r = new Evaluator(c, x, settings).evaluate(p.toArray(), x.seconds(), List.of(m));
    BlowUpDetector d = m.detector;
    System.out.printf(Locale.ROOT, "margins %-36s %-8s gap %.4f cap %.4f energy %.4f (excess/flow %.3f at "
        + "flow %.3g J, excess %.3g J/kg) steps %d%n", file, r.blowUp() == null ? (r.tolerated() == null ? "-" : "(" + r.tolerated().id() + ")") : r.blowUp().id(),
        d.maxGapRatio(), d.maxCapFraction(), d.maxEnergyRatio(), m.worstRelative, m.worstFlow, m.worstExcess,
        r.steps());
    assertEquals(BLOWN.get(file), r.blowUp(), file + " blew up");
    assertEquals(TOLERATED.get(file), r.tolerated(), file + " reached a blow-up its experiment tolerates");
  }

  /** Reads the detector after every step: the worst excess relative to the flow. */
  static final class Margins implements StepObserver {
    BlowUpDetector detector;
    double worstRelative = Double.NEGATIVE_INFINITY;
    double worstFlow;
    double worstExcess = Double.NEGATIVE_INFINITY;
    double mass;

    @Override
    public void afterStep(Episode e) {
      detector = e.swimmer().blowUps();
      if (mass == 0) {
        for (int i = 0; i < e.swimmer().bodyCount(); i++) {
          mass += e.swimmer().body(i).getMass();
        }
      }
      double rel = detector.lastExcess() / Math.max(detector.lastFlow(), 1e-300);
      if (rel > worstRelative) {
        worstRelative = rel;
        worstFlow = detector.lastFlow();
      }
      worstExcess = Math.max(worstExcess, detector.lastExcess() / mass);
    }
  }
}
