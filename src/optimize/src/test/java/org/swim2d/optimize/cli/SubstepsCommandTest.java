package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Physics sub-steps as a user asks for them (docs/physics.md, "Sub-steps"): the experiment's {@code world}, the
 * {@code --substeps} option over it, and what evaluate --json and run.json record.
 */
class SubstepsCommandTest {
  private static final ObjectMapper JSON = new ObjectMapper();
  @TempDir Path dir;

  private JsonNode evaluate(String... args) throws IOException {
    Cli.Run r = Cli.run(args);
    assertEquals(0, r.status(), r.toString());
    return JSON.readTree(r.out());
  }

  @Test
  void theExperimentsWorldAndTheOptionOverItAreWhatRunsAndWhatIsRecorded() throws IOException {
    Path file = dir.resolve("paddleFine.json");
    Files.writeString(file, """
        {"id": "paddleFine", "base": "%s", "experiments": [{"name": "default", "seconds": 10,
          "goalSpeed": 0.2, "weights": {"speed": 10, "energy": 1, "orientation": 1}, "world": {"substeps": 4}}]}"""
        .formatted(Cli.root().resolve("characters/paddle.json")));
    String params = Cli.root().resolve("params/paddle.csv").toString();
    JsonNode paper = evaluate("evaluate", "paddle", params, "--json");
    assertEquals(60, paper.get("hz").asDouble());
    assertEquals(1, paper.get("substeps").asInt(), "the paper's experiment: one physics step per control step");

    JsonNode fine = evaluate("evaluate", file.toString(), params, "--json");
    assertEquals(4, fine.get("substeps").asInt(), "the experiment's own world");
    assertEquals(600, fine.get("steps").asLong(), "600 control steps of 1/60 s");
    assertNotEquals(paper.get("final_x").asDouble(), fine.get("final_x").asDouble());
    // The curated stroke swims about the same at 240 Hz: within 3 % (docs/physics.md, "Convergence").
    assertEquals(paper.get("final_x").asDouble(), fine.get("final_x").asDouble(),
        0.03 * paper.get("final_x").asDouble());

    JsonNode over = evaluate("evaluate", file.toString(), params, "--substeps", "2", "--json");
    assertEquals(2, over.get("substeps").asInt(), "the option replaces the experiment's value");
    JsonNode option = evaluate("evaluate", "paddle", params, "--substeps", "4", "--json");
    assertEquals(fine.get("final_x").asDouble(), option.get("final_x").asDouble(), 0, "the same world, the same bits");

    Path run = dir.resolve("run");
    Cli.Run r = Cli.run(file.toString(), "--iterations", "1", "--quiet", "--out", run.toString());
    assertEquals(0, r.status(), r.toString());
    JsonNode options = JSON.readTree(run.resolve("run.json").toFile()).get("subject").get("options");
    assertEquals(60, options.get("hz").asDouble());
    assertEquals(4, options.get("substeps").asInt());
    String meta = Files.readString(run.resolve("params.csv"));
    assertEquals(true, meta.contains("60 Hz x 4 substeps"), meta);
  }

  @Test
  void theIntegrationIsAWorldSettingAskedForAndRecordedAsTheSubstepsAre() throws IOException {
    String params = Cli.root().resolve("params/paddle.csv").toString();
    JsonNode paper = evaluate("evaluate", "paddle", params, "--json");
    assertEquals("explicit", paper.get("integration").asText(), "the paper's experiment: the original's drag");
    JsonNode implicit = evaluate("evaluate", "paddle", params, "--integration", "implicit", "--json");
    assertEquals("implicit", implicit.get("integration").asText());
    assertNotEquals(paper.get("final_x").asDouble(), implicit.get("final_x").asDouble());

    Path file = dir.resolve("paddleImplicit.json");
    Files.writeString(file, """
        {"id": "paddleImplicit", "base": "%s", "experiments": [{"name": "default", "seconds": 10,
          "goalSpeed": 0.2, "weights": {"speed": 10, "energy": 1, "orientation": 1},
          "world": {"integration": "implicit"}}]}""".formatted(Cli.root().resolve("characters/paddle.json")));
    JsonNode own = evaluate("evaluate", file.toString(), params, "--json");
    assertEquals(implicit.get("final_x").asDouble(), own.get("final_x").asDouble(), 0, "the same world, the same bits");
    JsonNode over = evaluate("evaluate", file.toString(), params, "--integration", "explicit", "--json");
    assertEquals(paper.get("final_x").asDouble(), over.get("final_x").asDouble(), 0, "the option over the file's");

    Path run = dir.resolve("run");
    Cli.Run r = Cli.run(file.toString(), "--iterations", "1", "--quiet", "--out", run.toString());
    assertEquals(0, r.status(), r.toString());
    JsonNode options = JSON.readTree(run.resolve("run.json").toFile()).get("subject").get("options");
    assertEquals("implicit", options.get("integration").asText());
    String fluidLine = Files.readAllLines(run.resolve("params.csv")).stream().filter(l -> l.startsWith("# fluid: "))
        .findFirst().orElseThrow().substring("# fluid: ".length());
    assertEquals(true, fluidLine.endsWith("60 Hz, implicit drag"), fluidLine);
    assertEquals(org.swim2d.physics.Integration.IMPLICIT,
        org.swim2d.optimize.run.FluidLine.parse(fluidLine, null).orElseThrow().world().integration(),
        "params.csv reads back as it was written");
  }

  @Test
  void theDrivesUpdateIsAWorldSettingAskedForAndRecordedAsTheIntegrationIs() throws IOException {
    String params = Cli.root().resolve("params/paddle.csv").toString();
    JsonNode paper = evaluate("evaluate", "paddle", params, "--json");
    assertEquals("held", paper.get("drive").asText(), "the paper's experiment: the original's held torques");
    JsonNode one = evaluate("evaluate", "paddle", params, "--drive", "substep", "--json");
    assertEquals("substep", one.get("drive").asText());
    assertEquals(paper.get("final_x").asDouble(), one.get("final_x").asDouble(), 0,
        "one physics step per control step: the same arithmetic, the same bits");
    JsonNode held = evaluate("evaluate", "paddle", params, "--substeps", "4", "--json");
    JsonNode sub = evaluate("evaluate", "paddle", params, "--substeps", "4", "--drive", "substep", "--json");
    assertNotEquals(held.get("final_x").asDouble(), sub.get("final_x").asDouble(),
        "the motor's torque follows its clock through the control step");

    Path file = dir.resolve("paddleSubstep.json");
    Files.writeString(file, """
        {"id": "paddleSubstep", "base": "%s", "experiments": [{"name": "default", "seconds": 10,
          "goalSpeed": 0.2, "weights": {"speed": 10, "energy": 1, "orientation": 1},
          "world": {"substeps": 4, "drive": "substep"}}]}""".formatted(Cli.root().resolve("characters/paddle.json")));
    JsonNode own = evaluate("evaluate", file.toString(), params, "--json");
    assertEquals(sub.get("final_x").asDouble(), own.get("final_x").asDouble(), 0, "the same world, the same bits");
    JsonNode over = evaluate("evaluate", file.toString(), params, "--drive", "held", "--json");
    assertEquals(held.get("final_x").asDouble(), over.get("final_x").asDouble(), 0, "the option over the file's");

    Path run = dir.resolve("run");
    Cli.Run r = Cli.run(file.toString(), "--iterations", "1", "--quiet", "--out", run.toString());
    assertEquals(0, r.status(), r.toString());
    JsonNode options = JSON.readTree(run.resolve("run.json").toFile()).get("subject").get("options");
    assertEquals("substep", options.get("drive").asText());
    assertEquals(org.swim2d.physics.DriveUpdate.SUBSTEP, org.swim2d.optimize.run.RunOptions.episode(
        JSON.convertValue(options, java.util.Map.class)).world().drive(), "run.json reads back as it was written");
    String fluidLine = Files.readAllLines(run.resolve("params.csv")).stream().filter(l -> l.startsWith("# fluid: "))
        .findFirst().orElseThrow().substring("# fluid: ".length());
    assertEquals(true, fluidLine.endsWith("60 Hz x 4 substeps, substep drive"), fluidLine);
    assertEquals(org.swim2d.physics.DriveUpdate.SUBSTEP,
        org.swim2d.optimize.run.FluidLine.parse(fluidLine, null).orElseThrow().world().drive(),
        "params.csv reads back as it was written");
    org.swim2d.control.EpisodeSettings single = org.swim2d.control.EpisodeSettings.defaults();
    assertEquals(org.swim2d.optimize.run.FluidLine.describe(single), org.swim2d.optimize.run.FluidLine.describe(
        single.withWorld(single.world().withDrive(org.swim2d.physics.DriveUpdate.SUBSTEP))),
        "one physics step per control step: both drives are the same arithmetic, the line names none");
    String before = "density 1.1, drag 0.7, p 1, C_b 1, flow 0, lift 0, 60 Hz x 16 substeps, implicit drag";
    org.swim2d.physics.WorldSettings old = org.swim2d.optimize.run.FluidLine.parse(before, null).orElseThrow().world();
    assertEquals(org.swim2d.physics.DriveUpdate.HELD, old.drive(), "a file written before the setting: held");
    assertEquals(16, old.substeps());
    assertEquals(org.swim2d.physics.Integration.IMPLICIT, old.integration());
  }
}
