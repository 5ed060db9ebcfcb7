package org.swim2d.optimize.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.ZoneOffset;
import java.time.ZonedDateTime;
import java.util.List;
import java.util.Map;
import java.util.stream.IntStream;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.ParameterLayout;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.search.Cancellation;
import org.swim2d.search.CmaesSearch;
import org.swim2d.search.GenerationStats;
import org.swim2d.search.HistoryRecorder;
import org.swim2d.search.SearchListener;
import org.swim2d.search.SearchResult;
import org.swim2d.search.SearchSettings;
import org.swim2d.search.StopReason;

class RunDirectoryTest {
  private static final ParameterLayout LAYOUT =
      ParameterLayout.of(IntStream.range(0, 3).mapToObj(i -> "p" + i).toList());
  private static final Objective3 SPHERE = new Objective3();

  @TempDir Path dir;

  /** Sphere around 0.3, in a named class so the test reads as data. */
  private static final class Objective3 implements org.swim2d.search.Objective {
    @Override
    public double cost(double[] x) {
      double s = 0;
      for (double v : x) {
        s += (v - 0.3) * (v - 0.3);
      }
      return s;
    }
  }

  @Test
  void writesAFolderThatReadsBack() throws IOException {
    SearchSettings settings = SearchSettings.builder().iterations(30).stopCost(SearchSettings.NO_STOP_COST).restarts(2)
        .seed(-7).threads(2).build();
    HistoryRecorder history = new HistoryRecorder();
    RunTimes.Clock clock = RunTimes.start();
    SearchResult result = new CmaesSearch(settings, 3).run(SPHERE, history, new Cancellation(), List.of());
    RunSubject subject = new RunSubject("tadpole", "characters/tadpole.json", "sha256:abc", "highIters", 3,
        Map.of("fluid", Map.of("density", 1.1, "drag", 0.7), "legacy", List.of()));
    Map<String, Double> terms = Map.of("speed", 0.0, "displacement", result.bestCost(), "energy", 0.0,
        "orientation", 0.0);
    RunInfo info = RunInfo.of(subject, settings, result, terms, clock.stop());

    RunDirectory run = RunDirectory.create(dir.resolve("runs/tadpole_highIters-x"));
    run.writeParams(LAYOUT, result.bestVector(), ParameterFile.metadata("tadpole", "highIters", result.bestCost()));
    run.writeHistory(history.rows());
    RunJson.write(run.folder(), info);
    run.writePlot(history.rows(), "tadpole highIters");

    try (Stream<Path> files = Files.list(run.folder())) {
      assertEquals(List.of("convergence.png", "history.csv", "params.csv", "run.json"),
          files.map(p -> p.getFileName().toString()).sorted().toList(), "no temporary files left");
    }
    RunInfo back = RunJson.read(run.folder());
    assertEquals(info, back);
    assertEquals(result.completedRestarts(), RunJson.completedRestarts(run.folder()));
    assertEquals(withoutTimes(history.rows()), withoutTimes(RunDirectory.readHistory(run.folder())),
        "every column but the wall time, which history.csv leaves to run.json");
    assertEquals(result.bestCost(), back.outcome().bestCost());
    assertEquals(result.evaluations(), back.outcome().evaluations());
    assertEquals(-7, back.settings().seed());
    assertEquals(SearchSettings.NO_STOP_COST, back.settings().stopCost());
    assertEquals(0, back.outcome().penalisedEvaluations());
    assertFalse(back.outcome().interrupted());
    assertEquals(info.times(), back.times());
    assertNotNull(back.versions().get("swim2d"));
    assertEquals("3.6.1", back.versions().get("commons-math3"));
    assertFalse(back.versions().get("swim2d").contains("${"), "resource filtering ran");

    double[] params = ParameterFile.read(run.file(RunDirectory.PARAMS), LAYOUT).toArray();
    assertEquals(result.restarts().get(result.best().orElseThrow().restart()).bestX(),
        java.util.Arrays.stream(params).boxed().toList());

    BufferedImage png = ImageIO.read(run.file(RunDirectory.PLOT).toFile());
    assertEquals(ConvergencePlot.WIDTH, png.getWidth());
    assertEquals(ConvergencePlot.HEIGHT, png.getHeight());

    String json = RunJson.toJson(info);
    for (String key : List.of("\"characterHash\" : \"sha256:abc\"", "\"experiment\" : \"highIters\"",
        "\"seed\" : -7", "\"interrupted\" : false", "\"penalisedEvaluations\"", "\"cpuSeconds\"",
        "\"startTime\"", "\"restarts\"", "\"covariance\" : \"DIAGONAL\"", "\"bestTerms\"")) {
      assertTrue(json.contains(key), key + " in\n" + json);
    }
  }

  @Test
  void theStrategyIsRecordedAndOlderRunJsonsReadAsTheyWereMade() throws IOException {
    SearchSettings hansen = SearchSettings.builder().iterations(3).threads(1).build();
    assertEquals(SearchSettings.Strategy.HANSEN, hansen.strategy(), "the default");
    SearchResult result = new CmaesSearch(hansen, 3).run(SPHERE);
    RunDirectory run = RunDirectory.create(dir.resolve("s"));
    RunJson.write(run.folder(), RunInfo.of(new RunSubject("paddle", "paddle", "h", null, 3, null), hansen, result,
        Map.of(), RunTimes.start().stop()));
    String json = Files.readString(run.file(RunDirectory.RUN_JSON));
    assertTrue(json.contains("\"strategy\" : \"HANSEN\""), json);
    // The older files below had no sum of their own (a file with one that no longer matches is damaged).
    assertTrue(json.matches("(?s).*,\n  \"digest\" : \"sha256:[0-9a-f]{64}\"\n}"), json);
    json = json.replaceFirst(",\n  \"digest\" : \"sha256:[0-9a-f]{64}\"", "");
    assertTrue(json.contains("\"format\" : \"swim2d-run/2\""), json);
    assertEquals(hansen, RunJson.read(run.folder()).settings());

    // Format 1 without a strategy: Commons, the only engine then.
    String old = json.replace(",\n    \"strategy\" : \"HANSEN\"", "").replace("swim2d-run/2", "swim2d-run/1");
    Files.writeString(run.file(RunDirectory.RUN_JSON), old);
    SearchSettings read = RunJson.read(run.folder()).settings();
    assertEquals(hansen.toBuilder().strategy(SearchSettings.Strategy.COMMONS).build(), read);

    // Format 1 of the former clean-room 'original' strategy: a one-line reason, not a wrong resume.
    Files.writeString(run.file(RunDirectory.RUN_JSON), json.replace("\"HANSEN\"", "\"ORIGINAL\"")
        .replace("swim2d-run/2", "swim2d-run/1"));
    InputException e = assertThrows(InputException.class, () -> RunJson.read(run.folder()));
    assertTrue(e.getMessage().contains("earlier separable 'original' strategy"), e.getMessage());
  }

  @Test
  void resumeFromAFolderOfAnInterruptedRun() {
    SearchSettings settings = SearchSettings.builder().iterations(20).restarts(3).threads(1).build();
    CmaesSearch search = new CmaesSearch(settings, 3);
    Cancellation cancel = new Cancellation();
    HistoryRecorder history = new HistoryRecorder();
    SearchListener stopInRestart1 = SearchListener.all(history, new SearchListener() {
      @Override
      public void onGeneration(GenerationStats g) {
        if (g.restart() == 1 && g.generation() == 5) {
          cancel.cancel();
        }
      }
    });
    SearchResult partial = search.run(SPHERE, stopInRestart1, cancel, List.of());
    RunDirectory run = RunDirectory.create(dir.resolve("r"));
    RunJson.write(run.folder(), RunInfo.of(new RunSubject("paddle", "paddle", "h", null, 3, null), settings, partial,
        Map.of(), RunTimes.start().stop()));
    run.writeHistory(history.rows());
    assertTrue(RunJson.read(run.folder()).outcome().interrupted());
    assertEquals(StopReason.INTERRUPTED, RunJson.read(run.folder()).outcome().restarts().get(1).stop());

    List<org.swim2d.search.RestartResult> done = RunJson.completedRestarts(run.folder());
    assertEquals(List.of(0), done.stream().map(r -> r.restart()).toList());
    HistoryRecorder resumedHistory = HistoryRecorder.resuming(RunDirectory.readHistory(run.folder()), done);
    SearchResult resumed = search.run(SPHERE, resumedHistory, new Cancellation(), done);

    HistoryRecorder fullHistory = new HistoryRecorder();
    SearchResult full = search.run(SPHERE, fullHistory, new Cancellation(), List.of());
    assertEquals(full, resumed);
    assertEquals(withoutTimes(fullHistory.rows()), withoutTimes(resumedHistory.rows()));
  }

  @Test
  void emptyOrCancelledRunsStillWriteAPlotAndRecord() throws IOException {
    Cancellation cancel = new Cancellation();
    cancel.cancel();
    SearchSettings settings = SearchSettings.original(5, 0);
    SearchResult nothing = new CmaesSearch(settings, 2).run(SPHERE, SearchListener.NONE, cancel, List.of());
    RunDirectory run = RunDirectory.create(dir.resolve("empty"));
    run.writePlot(List.of(), "nothing");
    RunJson.write(run.folder(), RunInfo.of(new RunSubject("paddle", null, null, null, 2, null), settings, nothing,
        Map.of(), RunTimes.start().stop()));
    assertNotNull(ImageIO.read(run.file(RunDirectory.PLOT).toFile()));
    RunInfo back = RunJson.read(run.folder());
    assertNull(back.outcome().bestCost());
    assertTrue(back.outcome().interrupted());
  }

  @Test
  void negativeCostsPlotOnALinearAxis() throws IOException {
    List<GenerationStats> rows = List.of(new GenerationStats(0, 0, 1, -1, -1, 0.2, 0),
        new GenerationStats(0, 1, 10, -2, -1.5, 0.2, 0.1));
    assertFalse(ConvergencePlot.chart(rows, "t").getStyler().isYAxisLogarithmic());
    assertTrue(ConvergencePlot.chart(List.of(new GenerationStats(0, 0, 1, 3, 3, 0.2, 0),
        new GenerationStats(0, 1, 10, 0.3, 1, 0.2, 0.1)), "t").getStyler().isYAxisLogarithmic(), "falls a decade");
    assertFalse(ConvergencePlot.chart(List.of(new GenerationStats(0, 0, 1, 3, 3, 0.2, 0)), "t")
        .getStyler().isYAxisLogarithmic(), "a flat run reads better on a linear axis (ChartAxes)");
    RunDirectory.create(dir).writePlot(rows, "negative");
    assertNotNull(ImageIO.read(dir.resolve(RunDirectory.PLOT).toFile()));
  }

  @Test
  void defaultFolderNames() throws IOException {
    ZonedDateTime t = ZonedDateTime.of(2026, 12, 13, 9, 5, 7, 0, ZoneOffset.UTC);
    Path runs = dir.resolve("runs");
    assertEquals(runs.resolve("tadpole_highIters-20261213-090507"),
        RunDirectory.defaultFolder(runs, "tadpole", "highIters", t));
    Path first = RunDirectory.defaultFolder(runs, "paddle", null, t);
    assertEquals(runs.resolve("paddle-20261213-090507"), first);
    Files.createDirectories(first);
    assertEquals(runs.resolve("paddle-20261213-090507-2"), RunDirectory.defaultFolder(runs, "paddle", null, t));
    assertEquals(runs.resolve("my_fish-20261213-090507"), RunDirectory.defaultFolder(runs, "my fish", "", t));
  }

  @Test
  void badRunFolders() throws IOException {
    Path missing = dir.resolve("nope");
    InputException e = assertThrows(InputException.class, () -> RunJson.completedRestarts(missing));
    assertEquals(missing.resolve("run.json") + ": file not found (is " + missing + " a run folder?)", e.getMessage());
    Path broken = Files.createDirectories(dir.resolve("broken"));
    Files.writeString(broken.resolve("run.json"), "{\"format\": \"swim2d-run/1\", \"subject\": 3");
    e = assertThrows(InputException.class, () -> RunJson.read(broken));
    assertTrue(e.getMessage().startsWith(broken.resolve("run.json") + ": cannot read the run record ("),
        e.getMessage());
    assertFalse(e.getMessage().contains("\n"));
    Path file = Files.writeString(dir.resolve("afile"), "x");
    e = assertThrows(InputException.class, () -> RunDirectory.create(file));
    assertEquals(file + ": exists and is not a folder", e.getMessage());
  }

  private static List<List<Object>> withoutTimes(List<GenerationStats> rows) {
    return rows.stream().map(g -> List.<Object>of(g.restart(), g.generation(), g.evaluations(), g.best(),
        g.median(), g.sigma())).toList();
  }

  @Test
  void aCheckpointCutOffByAKillFallsBackToTheSlotOfTheGenerationBefore() throws IOException {
    RunDirectory run = RunDirectory.create(dir.resolve("k"));
    org.swim2d.search.CmaParameters p = org.swim2d.search.CmaParameters.of(5, 8, 20);
    org.swim2d.search.HansenCma cma = new org.swim2d.search.HansenCma(p,
        org.swim2d.search.CmaOptions.original(20, 0), new double[5], 0.2, true,
        new org.swim2d.search.JavaRandom(2));
    List<org.swim2d.search.RestartState> written = new java.util.ArrayList<>();
    for (int g = 1; g <= 6; g++) {
      double[][] x = cma.ask();
      cma.tell(java.util.Arrays.stream(x).mapToDouble(v -> SPHERE.cost(v)).toArray());
      org.swim2d.search.RestartState s = new org.swim2d.search.RestartState(0, 2, 8, cma.snapshot(), 0);
      CheckpointSlots.write(run.folder(), s);
      written.add(s);
    }
    assertEquals(List.of(written.get(5)), CheckpointSlots.states(run.folder()), "the newer of the two slots");
    Path slot6 = run.file("state/restart-0.0.json");
    byte[] whole = Files.readAllBytes(slot6);
    Files.write(slot6, java.util.Arrays.copyOf(whole, whole.length / 2)); // a kill in the middle of the write
    assertEquals(List.of(written.get(4)), CheckpointSlots.states(run.folder()));
    Files.write(slot6, new byte[0]); // a kill between truncating and writing
    assertEquals(List.of(written.get(4)), CheckpointSlots.states(run.folder()));
    Files.delete(run.file("state/restart-0.1.json"));
    assertEquals(List.of(), CheckpointSlots.states(run.folder()), "the first write cut off: start from the seed");
    Files.writeString(slot6, "{\"format\" : \"swim2d-checkpoint/1\", \"restart\" : 3 }");
    InputException e = assertThrows(InputException.class, () -> CheckpointSlots.states(run.folder()));
    assertTrue(e.getMessage().contains("restart-0.0.json: damaged checkpoint"), e.getMessage());
    CheckpointSlots.delete(run.folder(), 0);
    assertFalse(Files.exists(run.file("state")));
  }

  @Test
  void aCheckpointKeepsTheSearchsStateBesideTheEnginesAndOneOfTheEarlierFormatStillReads() throws IOException {
    RunDirectory run = RunDirectory.create(dir.resolve("formats"));
    org.swim2d.search.HansenCma cma = new org.swim2d.search.HansenCma(org.swim2d.search.CmaParameters.of(3, 6, 9),
        org.swim2d.search.CmaOptions.original(9, 0), new double[3], 0.05, true, new org.swim2d.search.JavaRandom(4));
    double[][] x = cma.ask();
    cma.tell(java.util.Arrays.stream(x).mapToDouble(v -> SPHERE.cost(v)).toArray());
    var schedule = new org.swim2d.search.BipopState(120, 61, 1, 12, 120,
        new org.swim2d.search.JavaRandom(8).state());
    var plan = new org.swim2d.search.RestartPlan(2, 77, 6, 0.05, 9,
        org.swim2d.search.RestartPlan.Regime.SMALL, schedule);
    var state = new org.swim2d.search.RestartState(2, 77, 6, cma.snapshot(), 1, 1,
        new org.swim2d.search.Incumbent(List.of(0.1, 0.2, 0.3),
            org.swim2d.search.Evaluation.of(0.14, -0.5, 1e-3)), List.of(0.14, 0.2), List.of(0.1, 3.0), plan);
    CheckpointSlots.write(run.folder(), state);
    assertEquals(List.of(state), CheckpointSlots.states(run.folder()), "every part, bit for bit");
    Path slot = run.file("state/restart-2.1.json");
    var json = new com.fasterxml.jackson.databind.ObjectMapper();
    assertEquals("swim2d-checkpoint/4", json.readTree(slot.toFile()).get("format").asText());

    // A feasible best and a stretch of generations without a feasible candidate since: the count reads back.
    var streak = new org.swim2d.search.RestartState(2, 77, 6, cma.snapshot(), 1, 1,
        new org.swim2d.search.Incumbent(List.of(0.1, 0.2, 0.3), org.swim2d.search.Evaluation.of(0.14, -0.5, 0)),
        List.of(0.14, 0.2), List.of(0.1, 3.0), plan, java.util.Map.of("joint", 1L), 7);
    CheckpointSlots.write(run.folder(), streak);
    assertEquals(List.of(streak), CheckpointSlots.states(run.folder()));
    assertEquals(7, json.readTree(slot.toFile()).get("restart").get("infeasibleStreak").asInt());

    // Format 2 (before the streak was kept): none counted; and one of format 2 written before causes were counted.
    var tree2 = (com.fasterxml.jackson.databind.node.ObjectNode) json.readTree(slot.toFile());
    tree2.put("format", "swim2d-checkpoint/2");
    tree2.remove("digest");
    ((com.fasterxml.jackson.databind.node.ObjectNode) tree2.get("restart")).remove("infeasibleStreak");
    tree2.put("digest", Digests.of(json.writeValueAsBytes(tree2)));
    Files.writeString(slot, tree2.toString());
    var two = CheckpointSlots.states(run.folder()).get(0);
    assertEquals(0, two.infeasibleStreak());
    assertEquals(new org.swim2d.search.RestartState(2, 77, 6, cma.snapshot(), 1, 1, streak.best(), streak.recent(),
        streak.transform(), plan, streak.causes(), 0), two, "every other part as written");
    tree2.remove("digest");
    ((com.fasterxml.jackson.databind.node.ObjectNode) tree2.get("restart")).remove("causes");
    tree2.put("digest", Digests.of(json.writeValueAsBytes(tree2)));
    Files.writeString(slot, tree2.toString());
    assertEquals(java.util.Map.of(), CheckpointSlots.states(run.folder()).get(0).causes());
    for (String every : List.of("swim2d-checkpoint/3", "swim2d-checkpoint/4")) {
      tree2.put("format", every);
      tree2.remove("digest");
      tree2.put("digest", Digests.of(json.writeValueAsBytes(tree2)));
      Files.writeString(slot, tree2.toString());
      InputException missing = assertThrows(InputException.class, () -> CheckpointSlots.states(run.folder()));
      assertTrue(missing.getMessage().contains("damaged checkpoint"), every + " has every field: " + missing);
    }
    // Format 3 (before the augmented Lagrangian kept its stretch in its transform state): the same fields.
    CheckpointSlots.write(run.folder(), streak);
    var tree3 = (com.fasterxml.jackson.databind.node.ObjectNode) json.readTree(slot.toFile());
    tree3.put("format", "swim2d-checkpoint/3");
    tree3.remove("digest");
    tree3.put("digest", Digests.of(json.writeValueAsBytes(tree3)));
    Files.writeString(slot, tree3.toString());
    assertEquals(List.of(streak), CheckpointSlots.states(run.folder()), "format 3 reads as written");
    CheckpointSlots.write(run.folder(), state);

    // Format 1 (before the search kept its own part): the engine's best is the restart's.
    var tree = (com.fasterxml.jackson.databind.node.ObjectNode) new com.fasterxml.jackson.databind.ObjectMapper()
        .readTree(slot.toFile());
    tree.put("format", "swim2d-checkpoint/1");
    tree.remove(List.of("digest", "historyDigest")); // format 1 carried no sums
    ((com.fasterxml.jackson.databind.node.ObjectNode) tree.get("restart")).remove(List.of("best", "recent",
        "transform", "plan", "causes", "infeasibleStreak"));
    Files.writeString(slot, tree.toString());
    var old = CheckpointSlots.states(run.folder()).get(0);
    assertEquals(new org.swim2d.search.RestartState(2, 77, 6, cma.snapshot(), 1, 1), old);
    assertEquals(cma.bestValue(), old.best().evaluation().value());
    assertEquals(null, old.plan(), "planned by the settings, as then");
  }
}
