package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.swim2d.optimize.run.CheckpointSlots;
import org.swim2d.optimize.run.RunDirectory;
import org.swim2d.search.CmaOptions;
import org.swim2d.search.CmaParameters;
import org.swim2d.search.HansenCma;
import org.swim2d.search.JavaRandom;
import org.swim2d.search.RestartState;

/**
 * Every kind of bad input gives one line on stderr that says what is wrong, exit status 2, no stack trace, and
 * writes nothing: no run folder, no trace file, no {@code runs/} in the working directory.
 */
class BadInputTest {
  @TempDir static Path inputs;

  /** Must stay empty: every case that could write points here. */
  @TempDir Path out;

  @BeforeAll
  static void files() throws IOException {
    Files.writeString(inputs.resolve("short.csv"), "0.05,\n".repeat(23));
    Files.writeString(inputs.resolve("nan.csv"), "0.05,\n".repeat(5) + "NaN,\n" + "0.05,\n".repeat(18));
    Files.writeString(inputs.resolve("inf.csv"), "0.05,\n".repeat(2) + "Infinity,\n" + "0.05,\n".repeat(21));
    Files.writeString(inputs.resolve("word.csv"), "0.05,\n".repeat(2) + "zero point five,\n" + "0.05,\n".repeat(21));
    List<String> swim2d = new ArrayList<>(List.of("# swim2d parameters", "# character: paddle", "index,name,value"));
    for (int i = 0; i < 7; i++) {
      swim2d.add(i + ",x" + i + "," + (i == 4 ? "1.2.3" : "0.05"));
    }
    Files.write(inputs.resolve("badline.csv"), swim2d);
    Files.write(inputs.resolve("binary.csv"), new byte[] {(byte) 0xff, (byte) 0xfe, 0, 1, 2, (byte) 0xc3});
    // A fin vertex slot whose start value (the file's value moved by 5 %) leaves an area the hold cannot reach.
    Files.writeString(inputs.resolve("badFin.json"), """
        {"id": "badFin", "base": "%s",
         "morphology": {"bodies": {"fin": {"mirror": true,
                                            "vertex1.x": {"bounds": [-0.6, 0.6], "offset": 0.55, "scale": 1}}},
                        "hold": {"total": "area", "by": "normalise"}}}""".formatted(
        Cli.root().resolve("characters/fishCruise.json")));
    // Experiments whose own stepping cannot work: no physics step, a fraction of one, a physics rate too high.
    String paddle = Cli.root().resolve("characters/paddle.json").toString();
    for (String[] w : new String[][] {{"noSubsteps", "{\"substeps\": 0}"}, {"halfSubstep", "{\"substeps\": 0.5}"},
        {"manySubsteps", "{\"substeps\": 1000}"}, {"fastWorld", "{\"hz\": 5000, \"substeps\": 4}"},
        {"negativeHz", "{\"hz\": -60}"}, {"semiImplicit", "{\"integration\": \"semi\"}"},
        {"fastDrive", "{\"drive\": \"fast\"}"}}) {
      Files.writeString(inputs.resolve(w[0] + ".json"), """
          {"id": "%s", "base": "%s", "experiments": [{"name": "default", "seconds": 1, "world": %s}]}"""
          .formatted(w[0], paddle, w[1]));
    }
    Files.createDirectories(inputs.resolve("folder.csv"));
    Files.createDirectories(inputs.resolve("oldrun"));
    Files.writeString(inputs.resolve("oldrun/run.json"), "{}", StandardCharsets.UTF_8);
    Files.createDirectories(inputs.resolve("notarun"));
    Files.writeString(inputs.resolve("afile"), "x");
    // Two interrupted runs of paddle speed2, seed 3: one with a torn-up checkpoint, one with another search's.
    for (String name : List.of("damaged", "foreign")) {
      Path run = inputs.resolve(name);
      assertEquals(0, Cli.run("paddle", "speed2", "--iterations", "2", "--seed", "3", "--quiet", "--out",
          run.toString()).status());
      Path json = run.resolve("run.json");
      var mapper = new com.fasterxml.jackson.databind.ObjectMapper();
      var tree = (com.fasterxml.jackson.databind.node.ObjectNode) mapper.readTree(json.toFile());
      var outcome = (com.fasterxml.jackson.databind.node.ObjectNode) tree.get("outcome");
      outcome.put("interrupted", true).put("status", "interrupted").putArray("restarts");
      tree.remove(List.of("digest", "historyDigest")); // edited by hand: no sum to hold it to
      Files.writeString(json, mapper.writeValueAsString(tree));
    }
    Files.createDirectories(inputs.resolve("damaged/state"));
    Files.writeString(inputs.resolve("damaged/state/restart-0.1.json"),
        "{\"format\" : \"swim2d-checkpoint/1\", \"restart\" : \"seventeen\"}");
    HansenCma other = new HansenCma(CmaParameters.of(7, 5, 2), CmaOptions.original(2, 1e-10), new double[7], 0.2,
        true, new JavaRandom(3));
    other.tell(new double[] {other.ask().length, 1, 2, 3, 4});
    CheckpointSlots.write(RunDirectory.create(inputs.resolve("foreign")).folder(),
        new RestartState(0, 3, 5, other.snapshot(), 0));
  }

  static Stream<Arguments> cases() {
    String good = Cli.original("tadpole.csv");
    String paddle = Cli.original("paddle_speed2.csv");
    return Stream.of(
        // what to run, what stderr must say
        Arguments.of("nosuchcreature --out {out}/r", "unknown character 'nosuchcreature' (valid: "),
        Arguments.of("nosuchcreature --out {out}/r", "paddle, tadpole"),
        Arguments.of("paddle speed9 --out {out}/r",
            "unknown experiment 'speed9' for character paddle (valid: default, speed1, speed2, speed3,"),
        Arguments.of("tadpole highIters veryHighIters --out {out}/r", "unknown experiment 'veryHighIters'"),
        Arguments.of("paddle speed1 speed1 --out {out}/r", "paddle speed1 is named twice"),
        Arguments.of("evaluate nosuchcreature " + good + " --trace {out}/t.csv", "unknown character 'nosuchcreature'"),
        Arguments.of("evaluate tadpole fastest " + good + " --trace {out}/t.csv",
            "unknown experiment 'fastest' for character tadpole (valid: default, lowIters, medIters, highIters)"),
        Arguments.of("evaluate tadpole {in}/missing.csv --trace {out}/t.csv", "missing.csv: file not found"),
        Arguments.of("evaluate tadpole {in}/folder.csv --trace {out}/t.csv", "folder.csv: is a folder"),
        Arguments.of("evaluate tadpole {in}/binary.csv --trace {out}/t.csv", "binary.csv: not a text file"),
        Arguments.of("evaluate tadpole {in}/word.csv --trace {out}/t.csv",
            "word.csv:3: value 'zero point five' is not a number"),
        Arguments.of("evaluate paddle {in}/badline.csv --trace {out}/t.csv", "badline.csv:4: name 'x0' does not match"),
        Arguments.of("evaluate tadpole {in}/short.csv --trace {out}/t.csv", "short.csv: expected 24 values, got 23"),
        Arguments.of("evaluate paddle " + good + " --trace {out}/t.csv", "expected 7 values, got 24"),
        Arguments.of("evaluate tadpole {in}/nan.csv --trace {out}/t.csv", "nan.csv:6: value 'NaN' is not finite"),
        Arguments.of("evaluate tadpole {in}/inf.csv --trace {out}/t.csv", "inf.csv:3: value 'Infinity' is not finite"),
        Arguments.of("evaluate tadpole " + good + " --drag-exponent 3 --trace {out}/t.csv",
            "--drag-exponent must be in [1, 2], was 3"),
        Arguments.of("evaluate tadpole " + good + " --density -1 --trace {out}/t.csv", "--density must be >= 0, was -1"),
        Arguments.of("evaluate tadpole " + good + " --drag NaN --trace {out}/t.csv", "--drag must be a finite number, was NaN"),
        Arguments.of("evaluate tadpole " + good + " --flow Infinity --trace {out}/t.csv",
            "--flow must be a finite number, was Infinity"),
        Arguments.of("evaluate tadpole " + good + " --hz 0 --trace {out}/t.csv", "--hz must be in (0, 10000], was 0"),
        // the hydrodynamic model's settings
        Arguments.of("evaluate tadpole " + good + " --model honey --trace {out}/t.csv", "unknown fluid model 'honey'"),
        Arguments.of("evaluate tadpole " + good + " --integration semi --trace {out}/t.csv",
            "integration must be explicit or implicit, but was \"semi\""),
        Arguments.of("evaluate tadpole " + good + " --drive fast --trace {out}/t.csv",
            "drive must be held or substep, but was \"fast\""),
        Arguments.of("evaluate tadpole " + good + " --viscosity -1e-6 --trace {out}/t.csv",
            "--viscosity must be in [0, 1], was -1.0E-6"),
        Arguments.of("evaluate tadpole " + good + " --added-mass 11 --trace {out}/t.csv",
            "--added-mass must be in [0, 10], was 11"),
        Arguments.of("paddle speed2 --pressure-drag 20 --out {out}/r", "--pressure-drag must be in [0, 10], was 20"),
        Arguments.of("evaluate tadpole " + good + " --seconds 0 --trace {out}/t.csv", "--seconds must be in (0, 86400], was 0"),
        // physics sub-steps that cannot work: none, fewer than one per control step, absurdly many, too fast
        Arguments.of("evaluate tadpole " + good + " --substeps 0 --trace {out}/t.csv",
            "--substeps must be in [1, 100], was 0"),
        Arguments.of("evaluate tadpole " + good + " --substeps -4 --trace {out}/t.csv",
            "--substeps must be in [1, 100], was -4"),
        Arguments.of("evaluate tadpole " + good + " --substeps 1000000 --trace {out}/t.csv",
            "--substeps must be in [1, 100], was 1000000"),
        Arguments.of("evaluate tadpole " + good + " --substeps NaN --trace {out}/t.csv",
            "Invalid value for option '--substeps': 'NaN' is not an int"),
        Arguments.of("evaluate tadpole " + good + " --substeps 0.5 --trace {out}/t.csv",
            "Invalid value for option '--substeps': '0.5' is not an int"),
        Arguments.of("evaluate tadpole " + good + " --hz 5000 --substeps 4 --trace {out}/t.csv",
            "--hz 5000 with --substeps 4 gives a physics rate of 20000 Hz, above 10000"),
        Arguments.of("eel --substeps 0 --out {out}/r", "--substeps must be in [1, 100], was 0"),
        Arguments.of("eel --hz 2000 --substeps 8 --out {out}/r",
            "--hz 2000 with --substeps 8 gives a physics rate of 16000 Hz, above 10000"),
        Arguments.of("follow eelCourse " + Cli.root().resolve("params/eelCourse.csv") + " --substeps 0", "--substeps must be in [1, 100], was 0"),
        Arguments.of("{in}/noSubsteps.json --out {out}/r",
            "noSubsteps.json: experiments[0].world.substeps: must be >= 1, was 0"),
        Arguments.of("{in}/halfSubstep.json --out {out}/r",
            "halfSubstep.json: experiments[0].world.substeps: must be a whole number, was 0.5"),
        Arguments.of("{in}/manySubsteps.json --out {out}/r",
            "manySubsteps.json: experiments[0].world.substeps: must be in [1, 100] (physics steps per control step), "
                + "was 1000"),
        Arguments.of("{in}/fastWorld.json --out {out}/r",
            "fastWorld.json: experiments[0].world: gives a physics rate of 5000.0 x 4 Hz, above 10000 Hz"),
        Arguments.of("{in}/negativeHz.json --out {out}/r", "negativeHz.json: experiments[0].world.hz: must be > 0, was -60"),
        Arguments.of("{in}/semiImplicit.json --out {out}/r",
            "semiImplicit.json: experiments[0].world.integration: must be \"explicit\" or \"implicit\", was semi"),
        Arguments.of("{in}/fastDrive.json --out {out}/r",
            "fastDrive.json: experiments[0].world.drive: must be \"held\" or \"substep\", was fast"),
        Arguments.of("evaluate tadpole " + good + " --seconds 1e9 --trace {out}/t.csv", "--seconds must be in (0, 86400]"),
        Arguments.of("evaluate tadpole " + good + " --legacy pd-sign,bogus --trace {out}/t.csv",
            "unknown legacy switch 'bogus' (valid: all, pd-sign, reaction-torque,"),
        Arguments.of("evaluate tadpole " + good + " --trace {out}", "is a folder, expected a file name"),
        Arguments.of("evaluate tadpole " + good + " --trace {in}/afile/t.csv", "afile is a file, not a folder"),
        Arguments.of("evaluate tadpole", "expected <character> [<experiment>] <params.csv>, got 1 word: tadpole (see swim-optimize evaluate --help)"),
        Arguments.of("evaluate a b c d", "got 4 words: a b c d"),
        Arguments.of("paddle speed2 --threads 0 --out {out}/r", "--threads must be in [1, 1024], was 0"),
        Arguments.of("paddle speed2 --iterations 0 --out {out}/r", "--iterations must be in [1, 10000000], was 0"),
        Arguments.of("paddle speed2 --population 1 --out {out}/r", "--population must be in [2, "),
        Arguments.of("paddle speed2 --sigma -0.1 --out {out}/r", "--sigma must be > 0, was -0.1"),
        Arguments.of("paddle speed2 --sigma NaN --out {out}/r", "--sigma must be a finite number, was NaN"),
        Arguments.of("paddle speed2 --stop-cost Infinity --out {out}/r", "--stop-cost must be a number or -Infinity, was Infinity"),
        Arguments.of("paddle speed2 --start NaN --out {out}/r", "--start must be a finite number, was NaN"),
        Arguments.of("paddle speed2 --restarts 0 --out {out}/r", "--restarts must be in [1, 10000], was 0"),
        Arguments.of("paddle speed2 --restarts 40 --ipop --population 9 --out {out}/r", "exceeds 1048576"),
        Arguments.of("paddle speed2 --bipop --out {out}/r", "--bipop needs a budget: --max-evaluations N"),
        Arguments.of("paddle speed2 --bipop --ipop --max-evaluations 99 --out {out}/r",
            "--ipop and --bipop are two restart strategies: give one"),
        Arguments.of("paddle speed2 --max-evaluations 0 --out {out}/r", "--max-evaluations must be >= 1, was 0"),
        Arguments.of("paddle speed2 --max-seconds -1 --out {out}/r", "--max-seconds must be > 0, was -1"),
        Arguments.of("paddle speed2 --stagnation-tolerance 0.1 --out {out}/r",
            "--stagnation-tolerance needs --stagnation G"),
        Arguments.of("--resume {in}/foreign --bipop", "only --threads and --quiet may be given with it"),
        Arguments.of("paddle speed2 --drag-exponent 3 --out {out}/r", "--drag-exponent must be in [1, 2], was 3"),
        Arguments.of("paddle speed2 --iterations abc --out {out}/r",
            "Invalid value for option '--iterations': 'abc' is not an int (see swim-optimize --help)"),
        Arguments.of("paddle speed2 --bogus --out {out}/r", "Unknown option: '--bogus' (see swim-optimize --help)"),
        Arguments.of("evaluate tadpole " + good + " --bogus", "(see swim-optimize evaluate --help)"),
        Arguments.of("paddle --out {in}/oldrun", "oldrun already holds a run (run.json); continue it with --resume"),
        Arguments.of("paddle --out {in}/afile", "afile: exists and is not a folder"),
        Arguments.of("--resume {in}/notarun", "notarun/run.json: file not found"),
        Arguments.of("--resume {in}/oldrun", "oldrun/run.json: not a swim2d run record"),
        Arguments.of("--resume {in}/damaged", "damaged/state/restart-0.1.json: damaged checkpoint"),
        Arguments.of("--resume {in}/foreign", "checkpoint of restart 0 has population 5, these settings give 9"),
        Arguments.of("--resume {in}/missing", "missing: not a folder"),
        Arguments.of("paddle --resume {in}/oldrun", "only --threads and --quiet may be given with it"),
        Arguments.of("--resume {in}/oldrun --strategy original", "only --threads and --quiet may be given with it"),
        Arguments.of("paddle speed2 --strategy bogus --out {out}/r",
            "Invalid value for option '--strategy': unknown strategy 'bogus' (valid: hansen, original, commons)"),
        Arguments.of("cma-trace --function sphere --dimension 5 --seed 1",
            "Invalid value for option '--function': expected one of [ELLIPSOID, ROSENBROCK, FLAT]"),
        Arguments.of("cma-trace --function flat --dimension 1 --seed 1", "--dimension must be in [2, 10000], was 1"),
        Arguments.of("cma-trace --function flat --dimension 5 --seed 1 --iterations 0",
            "--iterations must be in [1, 10000000], was 0"),
        Arguments.of("cma-trace --function flat --seed 1", "Missing required option: '--dimension=N'"),
        Arguments.of("--out {out}/r", "name a character to optimize (valid: "),
        Arguments.of("evaluate paddle speed2 " + paddle + " --seconds -5 --json", "--seconds must be in (0, 86400], was -5"),
        // An episode of no step would cost 0, a perfect score: bad input, whether the length or the rate is short.
        Arguments.of("evaluate paddle speed2 " + paddle + " --seconds 0.001 --json",
            "--seconds 0.001 is shorter than one step at 60 Hz (one step is 0.0166667 s): give --seconds of at least "
                + "0.00833333, or a higher --hz"),
        Arguments.of("evaluate paddle speed2 " + paddle + " --hz 0.01 --json",
            "--hz 0.01 gives paddle speed2's 10-s episode no step (one step is 100 s): give --hz of at least 0.05"),
        Arguments.of("paddle --hz 0.01 --out {out}/r", "--hz 0.01 gives paddle default's 10-s episode no step"),
        // A start the engine cannot move from: refused before the run, not an internal error in it.
        Arguments.of("paddle --start 1e100 --out {out}/r", "--start must be in [-1000000, 1000000], was 1.0E100"),
        // A body that cannot be built at the start point: refused before any evaluation.
        Arguments.of("{in}/badFin.json --iterations 2 --out {out}/r",
            "badFin.json: body.fin.vertex1.x: cannot hold the total area at "),
        Arguments.of("{in}/badFin.json --iterations 2 --out {out}/r",
            " at the start point (the experiment's initialValue 0.05 in every slot, for badFin default): the body "
                + "cannot be built there"),
        Arguments.of("{in}/badFin.json --start 0 --iterations 2 --out {out}/r", "(--start 0 in every slot"));
  }

  @ParameterizedTest(name = "{0}")
  @MethodSource("cases")
  void oneLineStatusTwoNothingWritten(String command, String expected) throws IOException {
    Path runs = Paths.get("runs");
    boolean runsBefore = Files.exists(runs);
    String[] args = command.replace("{out}", out.toString()).replace("{in}", inputs.toString()).split(" ");
    Cli.Run r = Cli.run(args);

    assertEquals(2, r.status(), r.toString());
    assertTrue(r.err().contains(expected), "stderr should contain «" + expected + "»:\n" + r);
    assertEquals(1, r.err().lines().count(), "one line on stderr:\n" + r);
    assertFalse(r.err().contains("Exception") || r.err().contains("\tat "), r.toString());
    assertEquals("", r.out(), "nothing on stdout");
    assertEquals(List.of(), listAll(out), "nothing written");
    assertEquals(runsBefore, Files.exists(runs), "no runs/ folder created");
  }

  @Test
  void anInternalErrorIsOneLineAndStatusOneWithTheTraceOnlyOnRequest() {
    java.io.StringWriter err = new java.io.StringWriter();
    picocli.CommandLine cl = ErrorPolicy.STRICT.apply(new picocli.CommandLine(new Failing()), System.out, System.err);
    cl.setErr(new java.io.PrintWriter(err, true));
    assertEquals(1, cl.execute());
    assertEquals(1, err.toString().lines().count(), err.toString());
    assertTrue(err.toString().startsWith("failing: internal error: IllegalStateException: broken (--debug"), err.toString());

    java.io.StringWriter debug = new java.io.StringWriter();
    cl.setErr(new java.io.PrintWriter(debug, true));
    assertEquals(1, cl.execute("--debug"));
    assertTrue(debug.toString().contains("\tat "), "stack trace with --debug:\n" + debug);
  }

  @picocli.CommandLine.Command(name = "failing")
  static final class Failing implements java.util.concurrent.Callable<Integer> {
    @picocli.CommandLine.Mixin DebugOption debug;

    @Override
    public Integer call() {
      throw new IllegalStateException("broken");
    }
  }

  private static List<Path> listAll(Path dir) throws IOException {
    try (Stream<Path> s = Files.walk(dir)) {
      List<Path> l = new ArrayList<>(s.filter(p -> !p.equals(dir)).toList());
      Collections.sort(l);
      return l;
    }
  }
}
