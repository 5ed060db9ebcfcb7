package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.io.ParameterSet;

/**
 * Short seeded optimizations through the command line: they improve on the start vector, repeat bit for bit,
 * and give the same files for 1 and 2 threads; several pairs in one call; the run folder's content.
 */
class OptimizeCommandTest {
  private static final ObjectMapper JSON = new ObjectMapper();

  @TempDir Path tmp;

  static Cli.Run optimize(Path out, String... args) {
    String[] all = Arrays.copyOf(args, args.length + 3);
    all[args.length] = "--out";
    all[args.length + 1] = out.toString();
    all[args.length + 2] = "--quiet";
    Cli.Run r = Cli.run(all);
    assertEquals(0, r.status(), r.toString());
    return r;
  }

  static double startCost(String character, String experiment) {
    CharacterSpec c = CharacterLibrary.locate().load(character);
    double[] start = new double[c.layout().size()];
    Arrays.fill(start, 0.05);
    return new Evaluator(c, c.experiment(experiment), EpisodeSettings.defaults()).cost(start);
  }

  static ParameterSet params(Path run, String character) {
    return ParameterFile.read(run.resolve("params.csv"), CharacterLibrary.locate().load(character).layout());
  }

  @ParameterizedTest(name = "{0} {1}")
  @CsvSource({"paddle, speed2, 6, hansen", "tadpole, highIters, 4, hansen", "paddle, speed2, 6, commons",
      "paddle, speed2, 6, original"})
  void shortSeededRunsImproveAndRepeatBitForBitForAnyThreadCount(String character, String experiment,
      String iterations, String strategy) throws IOException {
    String[] args = {character, experiment, "--iterations", iterations, "--seed", "11", "--restarts", "2",
        "--strategy", strategy};
    Path a = tmp.resolve("a");
    Path b = tmp.resolve("b");
    Path c = tmp.resolve("c");
    optimize(a, concat(args, "--threads", "1"));
    optimize(b, concat(args, "--threads", "1"));
    optimize(c, concat(args, "--threads", "2"));

    double best = params(a, character).cost().orElseThrow();
    double start = startCost(character, experiment);
    assertTrue(best < start, "best " + best + " should improve on the start vector's " + start);
    for (Path other : List.of(b, c)) {
      assertArrayEquals(Files.readAllBytes(a.resolve("params.csv")), Files.readAllBytes(other.resolve("params.csv")),
          other + "/params.csv");
      assertArrayEquals(Files.readAllBytes(a.resolve("history.csv")),
          Files.readAllBytes(other.resolve("history.csv")), other + "/history.csv");
    }
    JsonNode runA = JSON.readTree(a.resolve("run.json").toFile());
    JsonNode runC = JSON.readTree(c.resolve("run.json").toFile());
    assertEquals(runA.get("outcome"), runC.get("outcome"), "same restarts, costs and vectors");
    assertEquals(1, runA.get("settings").get("threads").asInt());
    assertEquals(2, runC.get("settings").get("threads").asInt());
    String recorded = strategy.equals("commons") ? "COMMONS" : "HANSEN"; // 'original' names the default
    assertEquals(recorded, runA.get("settings").get("strategy").asText());
    // params.csv names the strategy only when it is not the default.
    assertEquals(strategy.equals("commons") ? "commons" : null, params(a, character).get("strategy").orElse(null));
  }

  @Test
  void theRunFolderHoldsEverythingAndTheReplayMatches() throws IOException {
    Path run = tmp.resolve("run");
    Cli.Run r = Cli.run("paddle", "speed1", "--iterations", "3", "--seed", "5", "--out", run.toString());
    assertEquals(0, r.status(), r.toString());
    for (String f : List.of("params.csv", "history.csv", "run.json", "convergence.png")) {
      assertTrue(Files.size(run.resolve(f)) > 0, f);
    }
    assertTrue(r.out().contains("seed 5"), r.out());
    assertTrue(r.out().contains("wrote " + run.resolve("params.csv")), r.out());
    assertTrue(r.out().contains("mean speed"), "the best vector's statistics:\n" + r.out());
    assertTrue(r.err().contains("restart 0 gen 1/3"), "plain progress lines when not on a terminal:\n" + r.err());

    ParameterSet p = params(run, "paddle");
    assertEquals("paddle", p.get("character").orElseThrow());
    assertEquals("speed1", p.get("experiment").orElseThrow());
    assertEquals("5", p.get("seed").orElseThrow());
    JsonNode info = JSON.readTree(run.resolve("run.json").toFile());
    assertEquals(p.cost().orElseThrow(), info.get("outcome").get("bestCost").asDouble());
    assertFalse(info.get("outcome").get("interrupted").asBoolean());
    assertEquals(5, info.get("settings").get("seed").asLong());
    assertEquals(3, info.get("settings").get("iterations").asInt());
    assertEquals(3 * 9 + 1, info.get("outcome").get("evaluations").asInt(), "3 generations and the final mean");
    assertEquals("speed1", info.get("subject").get("experiment").asText());
    assertEquals(CharacterLibrary.locate().load("paddle").contentHash(),
        info.get("subject").get("characterHash").asText());

    JsonNode replay = EvaluateCommandTest.json("evaluate", "paddle", run.resolve("params.csv").toString(), "--json");
    assertEquals(p.cost().orElseThrow(), replay.get("cost").asDouble(), 0, "replay gives the recorded cost");
    assertEquals(info.get("outcome").get("bestTerms").get("speed").asDouble(),
        replay.get("terms").get("speed").asDouble(), 0);
    assertEquals(3, Files.readAllLines(run.resolve("history.csv")).size() - 1, "generations 1..3");
  }

  @Test
  void searchOptionsOverrideTheExperimentsAndAreRecorded() throws IOException {
    Path d = tmp.resolve("o");
    Cli.Run r = Cli.run("tadpole", "medIters", "--start", "0.1", "--stop-cost", "4", "--full-covariance", "--quiet",
        "--out", d.toString());
    assertEquals(0, r.status(), r.toString());
    JsonNode s = JSON.readTree(d.resolve("run.json").toFile()).get("settings");
    assertEquals(0.1, s.get("initialValue").asDouble());
    assertEquals(4.0, s.get("stopCost").asDouble());
    assertEquals("FULL", s.get("covariance").asText());
  }

  @Test
  void theDefaultSeedIsFixedAndPrinted() {
    Cli.Run r = Cli.run("paddle", "speed2", "--iterations", "1", "--out", tmp.resolve("d").toString());
    assertEquals(0, r.status(), r.toString());
    assertTrue(r.out().contains("seed 1 (default)"), r.out());
    assertEquals("1", params(tmp.resolve("d"), "paddle").get("seed").orElseThrow());
  }

  @Test
  void theDefaultPopulationIsFourPlusFloorThreeLnN() throws IOException {
    // The experiments leave the population to the optimizer: 4 + floor(3 ln n), as Hansen's CMA-ES 0.99.40
    // derives it. paddle n 7 -> 9, the ref-trajectory humans n 16 -> 12 (the original's 24 slots gave 13),
    // tadpole n 24 -> 13; the header of each run says what the search used.
    for (String[] c : new String[][] {{"paddle", "7", "9"}, {"humanCrawlRefTraj", "16", "12"},
        {"tadpole", "24", "13"}}) {
      Cli.Run r = Cli.run(c[0], "--iterations", "1", "--out", tmp.resolve("pop-" + c[0]).toString());
      assertEquals(0, r.status(), r.toString());
      assertTrue(r.out().contains(c[0] + " default: " + c[1] + " parameters, population " + c[2] + ", "), r.out());
      assertEquals(Integer.parseInt(c[2]), JSON.readTree(tmp.resolve("pop-" + c[0]).resolve("run.json").toFile())
          .path("outcome").path("restarts").get(0).get("population").asInt());
    }
  }

  @Test
  void severalPairsRunInParallelEachIntoItsOwnFolder() throws IOException {
    Path out = tmp.resolve("many");
    Cli.Run r = Cli.run("paddle", "speed1", "speed2", "tadpole", "lowIters", "--iterations", "2", "--seed", "3",
        "--out", out.toString());
    assertEquals(0, r.status(), r.toString());
    for (String f : List.of("paddle_speed1", "paddle_speed2", "tadpole_lowIters")) {
      assertTrue(Files.exists(out.resolve(f).resolve("params.csv")), f);
    }
    assertTrue(r.err().contains("[paddle_speed2] restart 0"), "progress lines name their pair:\n" + r.err());
    // each pair gives what it gives alone
    Path alone = tmp.resolve("alone");
    optimize(alone, "paddle", "speed2", "--iterations", "2", "--seed", "3");
    assertArrayEquals(Files.readAllBytes(alone.resolve("params.csv")),
        Files.readAllBytes(out.resolve("paddle_speed2/params.csv")));
  }

  private static String[] concat(String[] a, String... b) {
    String[] all = Arrays.copyOf(a, a.length + b.length);
    System.arraycopy(b, 0, all, a.length, b.length);
    return all;
  }

  @Test
  void aRunFolderOfTheEarlierFormatResumesByRestarts() throws IOException {
    // A Commons run of two restarts, made into a folder as the version before checkpoints left it after Ctrl-C in
    // restart 1: format 1, no strategy (Commons was the only engine), no status, history with its elapsed column.
    String[] args = {"paddle", "speed2", "--iterations", "8", "--restarts", "2", "--seed", "4", "--strategy",
        "commons", "--quiet", "--threads", "1"};
    Path whole = tmp.resolve("whole");
    assertEquals(0, Cli.run(concat(args, "--out", whole.toString())).status());
    Path old = tmp.resolve("old");
    Files.createDirectories(old);
    var tree = (com.fasterxml.jackson.databind.node.ObjectNode) JSON.readTree(whole.resolve("run.json").toFile());
    tree.put("format", "swim2d-run/1");
    ((com.fasterxml.jackson.databind.node.ObjectNode) tree.get("settings")).remove("strategy");
    var outcome = (com.fasterxml.jackson.databind.node.ObjectNode) tree.get("outcome");
    outcome.remove("status");
    outcome.put("interrupted", true);
    var restarts = (com.fasterxml.jackson.databind.node.ArrayNode) outcome.get("restarts");
    restarts.remove(1);
    ((com.fasterxml.jackson.databind.node.ObjectNode) restarts.get(0)).remove("stopConditions");
    tree.remove(List.of("digest", "historyDigest")); // as that version wrote it: without sums
    Files.writeString(old.resolve("run.json"), JSON.writerWithDefaultPrettyPrinter().writeValueAsString(tree));
    List<String> rows = Files.readAllLines(whole.resolve("history.csv"));
    StringBuilder history = new StringBuilder(rows.get(0) + ",elapsed\n");
    rows.stream().skip(1).filter(r -> r.startsWith("0,")).forEach(r -> history.append(r).append(",0.25\n"));
    Files.writeString(old.resolve("history.csv"), history.toString());

    Cli.Run resumed = Cli.run("--resume", old.toString(), "--quiet");
    assertEquals(0, resumed.status(), resumed.toString());
    assertArrayEquals(Files.readAllBytes(whole.resolve("params.csv")), Files.readAllBytes(old.resolve("params.csv")));
    assertArrayEquals(Files.readAllBytes(whole.resolve("history.csv")), Files.readAllBytes(old.resolve("history.csv")),
        "the kept rows carried over, the new ones written, in the current format");
    var expected = (com.fasterxml.jackson.databind.node.ArrayNode) JSON.readTree(whole.resolve("run.json").toFile())
        .get("outcome").get("restarts");
    // The kept restart keeps what its folder recorded: no words for its stop.
    ((com.fasterxml.jackson.databind.node.ObjectNode) expected.get(0)).putArray("stopConditions");
    assertEquals(expected, JSON.readTree(old.resolve("run.json").toFile()).get("outcome").get("restarts"));
  }
}
