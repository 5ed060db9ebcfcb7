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
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.optimize.TestSwimmers;
import org.swim2d.optimize.run.HistoryCsv;
import org.swim2d.search.CmaParameters;

/**
 * The default search of an experiment of requirements, end to end: a body-only creature (the default gait)
 * meets its requirements within its budget; the run says so in every output (the summary, params.csv, the
 * violation column of history.csv, run.json's first feasible point); the budget comes from the file or the command
 * line; the result does not depend on threads; bad search settings are one line, exit 2, nothing written.
 */
class RequirementsSearchTest {
  private static final ObjectMapper JSON = new ObjectMapper();
  /** 20 generations of the default population (12 for the chain's gait). */
  private static final long BUDGET = 240;
  /** 25 generations: the requirements first hold at generation 4 (seed 1), 21 more to minimize the work. */
  private static final long LONG_BUDGET = 300;

  @TempDir static Path inputs;
  @TempDir Path out;
  private static Path chain;

  @BeforeAll
  static void files() throws IOException {
    chain = inputs.resolve("chain.json");
    Files.writeString(chain, TestSwimmers.chainCruise(BUDGET));
  }

  @Test
  void aBodyOnlyChainMeetsItsRequirementsWithinItsBudgetAndEveryOutputSaysSo() throws IOException {
    boolean worseAtHalf = false;
    for (long seed : new long[] {1, 2}) {
      Path run = out.resolve("seed" + seed);
      Cli.Run r = Cli.run(chain.toString(), "--seed", Long.toString(seed), "--threads", "1", "--quiet", "--out",
          run.toString());
      assertEquals(0, r.status(), r.toString());
      assertTrue(r.out().contains("feasible (every requirement holds)"), r.out());
      assertTrue(r.out().contains("the requirements first all held after "), r.out());

      JsonNode outcome = JSON.readTree(run.resolve("run.json").toFile()).get("outcome");
      assertTrue(outcome.get("bestGoals").get("success").asBoolean(), "seed " + seed + ": " + outcome);
      // The search saw the worse of the two steps' objectives (the step check), and the summary says so when half
      // the step was the worse, not that the evaluations were not deterministic (before, it did whenever it was).
      double atStep = outcome.get("bestGoals").get("objective").get("value").asDouble();
      double atHalf = outcome.get("bestGoals").get("stepCheck").get("objective").asDouble();
      assertEquals(Math.max(atStep, atHalf), outcome.get("bestCost").asDouble(), 0, outcome.toString());
      assertFalse(r.out().contains("WARNING"), r.out());
      assertEquals(atHalf > atStep, r.out().contains(" at half of it (the step check tells the search the worse)"),
          r.out());
      worseAtHalf |= atHalf > atStep;
      JsonNode first = outcome.get("firstFeasible");
      long evaluations = outcome.get("evaluations").asLong();
      assertTrue(evaluations < BUDGET + 12, "at most one generation past its budget: " + evaluations);
      assertTrue(first.get("evaluations").asLong() <= evaluations, first.toString());
      long n = Files.readAllLines(run.resolve("params.csv")).stream().filter(l -> l.matches("\\d+,.*")).count();
      assertEquals(CmaParameters.defaultLambda((int) n), outcome.get("restarts").get(0).get("population").asInt(),
          "Hansen's default lambda for the gait's " + n + " slots");

      List<String> history = Files.readAllLines(run.resolve("history.csv"));
      assertEquals(HistoryCsv.CONSTRAINED_HEADER, history.get(0));
      int g = first.get("generation").asInt();
      String[] at = history.get(g).split(","); // row g of restart 0 is line g (generation 1 on line 1)
      assertEquals(Integer.toString(g), at[1]);
      assertEquals(0.0, Double.parseDouble(at[4]), "the restart's best is feasible from there on");
      if (g > 1) {
        assertTrue(Double.parseDouble(history.get(g - 1).split(",")[4]) > 0, "and not before");
      }
      assertTrue(Files.readString(run.resolve("params.csv")).contains("# feasible: true"));

      Path twoThreads = out.resolve("seed" + seed + "-2");
      assertEquals(0, Cli.run(chain.toString(), "--seed", Long.toString(seed), "--threads", "2", "--quiet",
          "--out", twoThreads.toString()).status());
      for (String f : List.of("params.csv", "history.csv")) {
        assertArrayEquals(Files.readAllBytes(run.resolve(f)), Files.readAllBytes(twoThreads.resolve(f)),
            "seed " + seed + ": " + f + " for 1 and 2 threads");
      }
    }
    assertTrue(worseAtHalf, "a winner whose work is larger at half the step (the case the summary once misread)");
  }

  /**
   * The least work really wins: once the requirements hold, the search goes on minimizing the objective among
   * strokes that meet them, instead of keeping the first one that did; the same bits for 1 and 2 threads.
   */
  @Test
  void theLeastWorkReallyWinsTheFeasibleBestKeepsFallingAfterTheFirstFeasibleGeneration() throws IOException {
    Path spec = out.resolve("chain-long.json");
    Files.writeString(spec, TestSwimmers.chainCruise(LONG_BUDGET));
    Path one = out.resolve("long-1");
    Path two = out.resolve("long-2");
    assertEquals(0, Cli.run(spec.toString(), "--seed", "1", "--threads", "1", "--quiet", "--out", one.toString())
        .status());
    List<String> history = Files.readAllLines(one.resolve("history.csv"));
    double first = Double.NaN;
    double last = Double.NaN;
    for (String row : history.subList(1, history.size())) {
      String[] f = row.split(",");
      if (Double.parseDouble(f[4]) == 0) {
        last = Double.parseDouble(f[3]);
        if (Double.isNaN(first)) {
          first = last;
        }
      }
    }
    // Measured, seed 1: 0.819 at generation 4, 0.132 at the budget (a sixth). The coefficients of pycma's start (1/n)
    // got to 0.551 (two thirds) by generation 23 and no further. A third tells the two apart with room on both
    // sides (a factor 2 over the measured sixth, for changes of the physics that move the strokes).
    assertTrue(last < first / 3, "the first feasible objective " + first + ", the final " + last);
    assertEquals(0, Cli.run(spec.toString(), "--seed", "1", "--threads", "2", "--quiet", "--out", two.toString())
        .status());
    for (String f : List.of("params.csv", "history.csv")) {
      assertArrayEquals(Files.readAllBytes(one.resolve(f)), Files.readAllBytes(two.resolve(f)), f);
    }
  }

  @Test
  void theDefaultSearchIsBipopFromTheSlotCentresAndTheCommandLineOverridesItsBudget() throws IOException {
    Path run = out.resolve("short");
    Cli.Run r = Cli.run(chain.toString(), "--max-evaluations", "60", "--threads", "2", "--quiet", "--out",
        run.toString());
    assertEquals(0, r.status(), r.toString());
    JsonNode info = JSON.readTree(run.resolve("run.json").toFile());
    JsonNode s = info.get("settings");
    assertTrue(s.get("bipop").asBoolean());
    assertEquals(60, s.get("maxEvaluations").asLong());
    assertEquals(0.3, s.get("sigma").asDouble(), 0);
    assertEquals(0.0, s.get("initialValue").asDouble(), 0);
    assertEquals(-1, s.get("stagnationGenerations").asInt(), "10 + 30 n / lambda of each restart");
    assertEquals(1e-3, s.get("stagnationTolerance").asDouble(), 0);
    assertEquals(60, info.get("outcome").get("evaluations").asLong());
  }

  @Test
  void badSearchSettingsAreOneLineStatusTwoNothingWritten() throws IOException {
    String cruise = TestSwimmers.chainCruise(BUDGET);
    record Bad(String json, String message) {}
    for (Bad b : List.of(
        new Bad(cruise.replace("\"maxEvaluations\": 240", "\"maxEvaluations\": 0"),
            "bad.json: experiments[0].search.maxEvaluations: must be in [1, 1000000000], was 0"),
        new Bad(cruise.replace("\"maxEvaluations\": 240", "\"maxEvaluation\": 240"),
            "bad.json: experiments[0].search.maxEvaluation: unknown field"),
        new Bad(cruise.replace("\"seconds\": 3,", "\"seconds\": 3, \"stopCost\": 1,"),
            "bad.json: experiments[0].stopCost: an experiment of requirements ends when they hold"),
        new Bad(TestSwimmers.chain("{\"name\": \"default\", \"search\": {\"maxEvaluations\": 5}}"),
            "bad.json: experiments[0].search: the default search (BIPOP under a budget) is for an experiment of "
                + "requirements"))) {
      Path bad = inputs.resolve("bad.json");
      Files.writeString(bad, b.json());
      Cli.Run r = Cli.run(bad.toString(), "--out", out.resolve("r").toString());
      assertEquals(2, r.status(), r.toString());
      assertEquals(1, r.err().lines().count(), r.toString());
      assertTrue(r.err().contains(b.message()), r.err());
      assertTrue(!Files.exists(out.resolve("r")), "nothing written");
    }
  }
}
