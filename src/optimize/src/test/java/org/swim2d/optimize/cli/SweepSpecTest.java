package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.base.InputException;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.optimize.sweep.SweepSpec;
import org.swim2d.optimize.sweep.SweepTask;

/** Sweep specs: the task list (stable, named, in order) and every kind of bad input (one line, exit 2, nothing written). */
class SweepSpecTest {
  @TempDir Path tmp;

  private static final CharacterLibrary LIBRARY = new CharacterLibrary(Cli.root().resolve("characters"));

  private SweepSpec parse(String json) {
    return SweepSpec.parse(tmp.resolve("s.json"), json.getBytes(StandardCharsets.UTF_8), LIBRARY,
        SweepCommand.planCheck());
  }

  @Test
  void theExampleHasAStableTaskList() {
    Cli.Run r = Cli.run("sweep", Cli.root().resolve("sweeps/example.json").toString(), "--list");
    assertEquals(0, r.status(), r.toString());
    List<String> lines = r.out().lines().toList();
    assertEquals(13, lines.size(), r.out());
    assertTrue(lines.get(0).startsWith("sweep example: 12 tasks in 4 cells"), lines.get(0));
    // The order is the contract of a job array: task I must name the same run on every machine and every day.
    assertEquals(" 0  paddle_speed1.drag-0.5/seed1  swim-optimize paddle speed1 --iterations 25 --drag 0.5 --seed 1",
        lines.get(1));
    assertEquals(" 5  paddle_speed1.drag-0.7/seed3  swim-optimize paddle speed1 --iterations 25 --drag 0.7 --seed 3",
        lines.get(6));
    assertEquals("11  paddle_speed2.drag-0.7/seed3  swim-optimize paddle speed2 --iterations 25 --drag 0.7 --seed 3",
        lines.get(12));
    assertEquals("12", Cli.run("sweep", Cli.root().resolve("sweeps/example.json").toString(), "--tasks").out().strip());
  }

  @Test
  void thePaperSpecHoldsTheRunsOfTheReproduction() {
    SweepSpec s = SweepSpec.read(Cli.root().resolve("sweeps/paper.json"), LIBRARY, t -> { });
    // 21 experiments x 5 seeds, and the paddle speeds x 30 seeds x 2 engines.
    assertEquals(21 * 5 + 3 * 30 * 2, s.tasks().size());
    assertEquals(27, s.cells().size());
    assertEquals("humanCrawl_default/seed1", s.tasks().get(0).name());
    assertTrue(s.cells().contains("humanFlyRefTraj_default.legacy-reaction-torque"), s.cells().toString());
    assertTrue(s.cells().contains("humanFlyRefTraj_default"), "the legacy switch is named only where it is set");
    assertTrue(s.cells().contains("paddle_speed2"), "the default engine is not named");
    assertTrue(s.cells().contains("paddle_speed2.strategy-commons"));
    assertEquals("tadpole_lowIters/seed5", s.tasks().get(s.tasks().size() - 1).name());
    assertEquals(List.of("humanFlyRefTraj", "--legacy", "reaction-torque", "--seed", "3"),
        s.tasks().stream().filter(t -> t.name().equals("humanFlyRefTraj_default.legacy-reaction-torque/seed3"))
            .findFirst().orElseThrow().optimizeArguments());
    assertEquals(List.of("paddle", "speed3", "--strategy", "commons", "--seed", "30"),
        s.tasks().stream().filter(t -> t.name().equals("paddle_speed3.strategy-commons/seed30"))
            .findFirst().orElseThrow().optimizeArguments());
    // results.csv's strategy column: the engine the task runs, the default where the grid names none.
    assertEquals("hansen", task(s, "paddle_speed3/seed30").columns().get("strategy"));
    assertEquals("hansen", task(s, "humanCrawl_default/seed1").columns().get("strategy"));
    assertEquals("commons", task(s, "paddle_speed3.strategy-commons/seed30").columns().get("strategy"));
  }

  private static SweepTask task(SweepSpec s, String name) {
    return s.tasks().stream().filter(t -> t.name().equals(name)).findFirst().orElseThrow();
  }

  @Test
  void gridsAreCartesianProductsInKeyOrderWithTheSeedFastest() {
    SweepSpec s = parse("""
        {"name": "t", "common": {"seed": [7, "1..2"], "iterations": 3},
         "grids": [{"subject": ["paddle speed1", "tadpole"], "buoyancy": [1, 0.5]},
                   {"subject": "fish sprint", "hz": 120, "legacy": "pd-sign"}]}""");
    List<String> names = s.tasks().stream().map(SweepTask::name).toList();
    assertEquals(List.of("paddle_speed1.buoyancy-1/seed7", "paddle_speed1.buoyancy-1/seed1",
        "paddle_speed1.buoyancy-1/seed2", "paddle_speed1.buoyancy-0.5/seed7", "paddle_speed1.buoyancy-0.5/seed1",
        "paddle_speed1.buoyancy-0.5/seed2", "tadpole_default.buoyancy-1/seed7", "tadpole_default.buoyancy-1/seed1",
        "tadpole_default.buoyancy-1/seed2", "tadpole_default.buoyancy-0.5/seed7",
        "tadpole_default.buoyancy-0.5/seed1", "tadpole_default.buoyancy-0.5/seed2",
        "fish_sprint.hz-120.legacy-pd-sign/seed7", "fish_sprint.hz-120.legacy-pd-sign/seed1",
        "fish_sprint.hz-120.legacy-pd-sign/seed2"), names);
    for (int i = 0; i < names.size(); i++) {
      assertEquals(i, s.tasks().get(i).id());
    }
    assertEquals(List.of("character", "experiment", "iterations", "buoyancy", "hz", "legacy", "seed"), s.columns());
    SweepTask fish = s.tasks().get(12);
    assertEquals("fish sprint, hz 120, legacy pd-sign", fish.cellWords());
    // Defaults are filled in where the spec leaves a column out: the fish's buoyancy, the paddle's legacy and hz.
    assertEquals(Map.of("character", "fish", "experiment", "sprint", "iterations", "3", "buoyancy", "1",
        "hz", "120", "legacy", "pd-sign", "seed", "7"), fish.columns());
    assertEquals("none", s.tasks().get(0).columns().get("legacy"));
    assertEquals("60", s.tasks().get(0).columns().get("hz"));
    assertEquals(List.of("paddle", "speed1", "--iterations", "3", "--buoyancy", "1", "--seed", "7"),
        s.tasks().get(0).optimizeArguments());
  }

  @Test
  void parsingTheSameSpecTwiceGivesTheSameTasks() {
    String json = """
        {"name": "t", "grid": {"subject": ["paddle speed1", "paddle speed2"], "drag": [0.5, 0.7],
          "strategy": ["commons", "original"], "seed": "1..3", "iterations": 2}}""";
    assertEquals(parse(json).tasks(), parse(json).tasks());
    assertEquals(24, parse(json).tasks().size());
    assertEquals("paddle_speed1.strategy-commons.drag-0.7/seed1", parse(json).tasks().get(3).name());
    assertEquals("paddle_speed1.strategy-original.drag-0.5/seed1", parse(json).tasks().get(6).name());
  }

  @Test
  void badSpecsNameTheFileThePathAndTheProblem() {
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\",}}", "s.json:1:", "malformed JSON");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\"}, \"grid\": {}}", "s.json:1:", "Duplicate field");
    bad("{\"grid\": {\"subject\": \"paddle\"}}", "s.json: $: no \"name\"");
    bad("{\"name\": \"a b\", \"grid\": {\"subject\": \"paddle\"}}", "s.json: $.name: use letters");
    bad("{\"name\": \"..\", \"grid\": {\"subject\": \"paddle\"}}", "s.json: $.name: use letters",
        "starting with a letter or digit, was \"..\"");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\"}} and a note", "s.json:1:", "malformed JSON");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\"}} {\"name\": \"u\"}", "s.json:1:",
        "malformed JSON (Trailing token");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"iterations\": \"" + "9".repeat(5000) + "\"}}",
        "s.json: $.grid.iterations: expected an integer, was \"" + "9".repeat(56) + "...(5002 characters)");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\"}, \"seeds\": 3}", "s.json: $.seeds: unknown key");
    bad("{\"name\": \"t\"}", "s.json: $: give exactly one of \"grid\"");
    bad("{\"name\": \"t\", \"grid\": {\"seed\": 1}}", "s.json: $.grid: no \"subject\"");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"drag\": [0.5, -1]}}",
        "s.json: $.grid.drag[1]: must be >= 0, was -1");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"drag\": []}}", "s.json: $.grid.drag: an axis needs");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"drag\": [0.5, 0.5]}}",
        "s.json: $.grid.drag[1]: value 0.5 repeats the one at $.grid.drag[0]");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"dragExponent\": 3}}",
        "s.json: $.grid.dragExponent: must be in [1, 2], was 3");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"iterations\": 2.5}}",
        "s.json: $.grid.iterations: expected an integer, was 2.5");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"population\": 1}}",
        "s.json: $.grid.population: must be in [2, 1048576], was 1");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"hz\": \"60\"}}",
        "s.json: $.grid.hz: expected a finite number, was \"60\"");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"substeps\": 0}}",
        "s.json: $.grid.substeps: must be in [1, 100], was 0");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"substeps\": [2, -1]}}",
        "s.json: $.grid.substeps[1]: must be in [1, 100], was -1");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"integration\": \"semi\"}}",
        "s.json: $.grid.integration: expected one of [\"explicit\", \"implicit\"], was \"semi\"");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"drive\": \"fast\"}}",
        "s.json: $.grid.drive: expected one of [\"held\", \"substep\"], was \"fast\"");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"substeps\": 1.5}}",
        "s.json: $.grid.substeps: expected an integer, was 1.5");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"substeps\": \"NaN\"}}",
        "s.json: $.grid.substeps: expected an integer, was \"NaN\"");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"hz\": 5000, \"substeps\": 4}}",
        "s.json: ", "--hz 5000 with --substeps 4 gives a physics rate of 20000 Hz, above 10000");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"strategy\": \"cmaes\"}}",
        "s.json: $.grid.strategy: expected one of [\"hansen\", \"original\", \"commons\"]", "was \"cmaes\"");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"legacy\": \"pd-sign,nope\"}}",
        "s.json: $.grid.legacy: unknown legacy switch 'nope'");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"seed\": \"5..1\"}}",
        "s.json: $.grid.seed: a range FIRST..LAST needs FIRST <= LAST");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"seed\": [1, \"x\"]}}",
        "s.json: $.grid.seed[1]: expected an integer or a range");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": [\"paddle\", \"nosuchcreature\"]}}",
        "s.json: $.grid.subject[1]: ");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle speed9\"}}",
        "s.json: $.grid.subject: unknown experiment 'speed9' for character paddle");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle speed1 speed2\"}}",
        "s.json: $.grid.subject: expected one character and at most one experiment");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"speed\": 1}}",
        "s.json: $.grid.speed: unknown setting (valid: subject, strategy");
    bad("{\"name\": \"t\", \"common\": {\"seed\": 1}, \"grid\": {\"subject\": \"paddle\", \"seed\": 2}}",
        "s.json: $.grid.seed: also set in $.common");
    bad("{\"name\": \"t\", \"grids\": [{\"subject\": \"paddle\"}, {\"subject\": \"paddle\", \"seed\": [2, 1]}]}",
        "s.json: $.grids[1]: task paddle_default/seed1 repeats task 0 (from $.grids[0])");
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"seed\": \"1..200000\"}}", "at most 100000 seeds");
    // Found by the optimize command's own planning: the IPOP population of the last restart overflows.
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"population\": 1000000, \"restarts\": 3, "
        + "\"ipop\": true}}", "s.json: $.grid: task 0 (paddle_default/seed1): population 1000000 doubled 2 times");
    // A step rate that leaves the episode no step would "complete" with cost 0.
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"hz\": [60, 0.01]}}",
        "s.json: $.grid: task 1 (paddle_default.hz-0.01/seed1): --hz 0.01 gives paddle default's 10-s episode no step");
  }

  @Test
  void aSweepOfABodyThatCannotBeBuiltAtTheStartIsRefusedBeforeAnythingRuns() throws IOException {
    Path fin = tmp.resolve("badFin.json");
    Files.writeString(fin, """
        {"id": "badFin", "base": "%s",
         "morphology": {"bodies": {"fin": {"mirror": true,
                                            "vertex1.x": {"bounds": [-0.6, 0.6], "offset": 0.55, "scale": 1}}},
                        "hold": {"total": "area", "by": "normalise"}}}""".formatted(
        Cli.root().resolve("characters/fishCruise.json")));
    bad("{\"name\": \"t\", \"grid\": {\"subject\": \"" + fin + "\", \"iterations\": 2}}",
        "s.json: $.grid: task 0 (badFin_default/seed1): badFin.json: body.fin.vertex1.x: cannot hold the total area",
        "at the start point");
  }

  private void bad(String json, String... expected) {
    InputException e = assertThrows(InputException.class, () -> parse(json), json);
    for (String x : expected) {
      assertTrue(e.getMessage().contains(x), "'" + e.getMessage() + "' should contain '" + x + "'");
    }
    assertFalse(e.getMessage().contains("\n"), e.getMessage());
  }

  @Test
  void theCommandLineExitsWithTwoAndWritesNothing() throws IOException {
    Path spec = tmp.resolve("bad.json");
    Files.writeString(spec, "{\"name\": \"t\", \"grid\": {\"subject\": \"paddle\", \"lift\": -2}}");
    Path out = tmp.resolve("out");
    Cli.Run r = Cli.run("sweep", spec.toString(), "--out", out.toString());
    assertEquals(2, r.status(), r.toString());
    assertEquals(1, r.err().lines().count(), r.err());
    assertTrue(r.err().startsWith("swim-optimize: " + spec + ": $.grid.lift: must be >= 0, was -2"), r.err());
    assertFalse(Files.exists(out), "nothing written");

    Cli.Run missing = Cli.run("sweep", tmp.resolve("nope.json").toString(), "--list");
    assertEquals(2, missing.status());
    assertTrue(missing.err().contains("nope.json: file not found"), missing.err());
    assertEquals(2, Cli.run("sweep", Cli.root().resolve("sweeps/example.json").toString()).status(),
        "one of --list, --tasks, --out");
    Cli.Run range = Cli.run("sweep", Cli.root().resolve("sweeps/example.json").toString(), "--out",
        out.toString(), "--task", "12");
    assertEquals(2, range.status());
    assertTrue(range.err().contains("no task 12 (the sweep has tasks 0..11)"), range.err());
    assertFalse(Files.exists(out), "nothing written");
    Cli.Run word = Cli.run("collect", tmp.toString());
    assertEquals(2, word.status());
    assertTrue(word.err().contains("not a sweep folder (no sweep.json)"), word.err());
  }

  @Test
  void taskAutoReadsTheSchedulersIndex() {
    assertEquals(7, SweepCommand.taskIndex("auto", Map.of("SLURM_ARRAY_TASK_ID", "7")));
    assertEquals(3, SweepCommand.taskIndex("auto", Map.of("JOB_COMPLETION_INDEX", "3")));
    assertEquals(4, SweepCommand.taskIndex("4", Map.of("SLURM_ARRAY_TASK_ID", "7")));
    InputException none = assertThrows(InputException.class, () -> SweepCommand.taskIndex("auto", Map.of()));
    assertTrue(none.getMessage().contains("neither SLURM_ARRAY_TASK_ID"), none.getMessage());
    InputException word = assertThrows(InputException.class,
        () -> SweepCommand.taskIndex("auto", Map.of("JOB_COMPLETION_INDEX", "x")));
    assertTrue(word.getMessage().startsWith("JOB_COMPLETION_INDEX must be a task number"), word.getMessage());
  }

  @Test
  void aSweepFolderRefusesAnotherSpec() throws IOException {
    Path a = tmp.resolve("a.json");
    Path b = tmp.resolve("b.json");
    Files.writeString(a, "{\"name\": \"t\", \"grid\": {\"subject\": \"tadpole lowIters\", \"iterations\": 1}}");
    Files.writeString(b, "{\"name\": \"t\", \"grid\": {\"subject\": \"tadpole lowIters\", \"iterations\": 1, "
        + "\"seed\": 2}}");
    Path out = tmp.resolve("out");
    SweepSpec sa = SweepSpec.read(a, LIBRARY, t -> { });
    org.swim2d.optimize.sweep.SweepFolder.prepare(out, sa);
    org.swim2d.optimize.sweep.SweepFolder.prepare(out, sa); // the same spec again: fine
    Files.writeString(a, "{ \"name\" : \"t\",\n \"grid\": {\"subject\": \"tadpole lowIters\", \"iterations\": 1}}");
    org.swim2d.optimize.sweep.SweepFolder.prepare(out, SweepSpec.read(a, LIBRARY, t -> { })); // reformatted: same
    Cli.Run r = Cli.run("sweep", b.toString(), "--out", out.toString());
    assertEquals(2, r.status(), r.toString());
    assertTrue(r.err().contains("holds a sweep of another spec"), r.err());
    assertEquals(List.of("sweep.json"), Files.list(out).map(p -> p.getFileName().toString()).toList());
  }
}
