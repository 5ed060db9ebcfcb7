package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.swim2d.optimize.cli.NothingLostTest.assertUnchanged;
import static org.swim2d.optimize.cli.NothingLostTest.refused;
import static org.swim2d.optimize.cli.NothingLostTest.snapshot;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.InputException;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.TestSwimmers;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.launch.Optimization;
import org.swim2d.optimize.run.CheckpointSlots;
import org.swim2d.optimize.run.RunDirectory;
import org.swim2d.optimize.run.RunInfo;
import org.swim2d.optimize.run.RunJournal;
import org.swim2d.optimize.run.RunJson;
import org.swim2d.optimize.run.RunRecord;
import org.swim2d.optimize.run.RunSubject;
import org.swim2d.optimize.setting.PairSearch;
import org.swim2d.optimize.setting.Setting;
import org.swim2d.optimize.setting.SettingValues;
import org.swim2d.search.Cancellation;
import org.swim2d.search.CmaesSearch;
import org.swim2d.search.ResumePoint;
import org.swim2d.search.SearchSettings;

/**
 * A skeptical user's attempts at a false success or a misleading line, each a regression test named after its
 * case: a stop cost beside requirements, a checkpoint of another run, counts without a bound, scores that are
 * perfect because nothing was asked, inputs read loosely, and lines that send the user the wrong way. A refusal is
 * one line naming the file and field, exit status 2, and nothing written.
 */
class NoFalseSuccessTest {
  @TempDir Path tmp;

  private Path write(String name, String text) throws IOException {
    Path f = tmp.resolve(name);
    Files.createDirectories(f.getParent());
    Files.writeString(f, text);
    return f;
  }

  /** Refused in one line containing {@code expected}, status 2, and {@code --out} never made. */
  private void refusedWritingNothing(String expected, String... args) {
    Path out = tmp.resolve("out");
    String[] all = Stream.concat(Stream.of(args), Stream.of("--out", out.toString())).toArray(String[]::new);
    refused(Cli.run(all), expected);
    assertFalse(Files.exists(out), "nothing written");
  }

  // ---- a stop cost with requirements ----

  @Test
  void aStopCostWithRequirementsIsRefusedOnTheCommandLineAndInASweepAsInTheCharacterFile() throws IOException {
    refusedWritingNothing("--stop-cost: eel default is an experiment of requirements, which ends when they hold and "
        + "its objective settles, or at its budget; it has no stop cost", "eel", "--stop-cost", "1");
    Path spec = write("stop.json", "{\"name\": \"stop\", \"grid\": {\"subject\": \"eel\", \"stopCost\": 1, "
        + "\"seed\": \"1..2\"}}");
    Path out = tmp.resolve("sweep");
    refused(Cli.run("sweep", spec.toString(), "--out", out.toString()), "stop.json");
    refused(Cli.run("sweep", spec.toString(), "--out", out.toString()), "--stop-cost: eel default is an experiment "
        + "of requirements");
    assertFalse(Files.exists(out));
    // An experiment of eq.-9 weights keeps its stop cost.
    SearchSettings paddle = plan("paddle", "speed1", new SettingValues().put(Setting.STOP_COST, 1.0));
    assertEquals(1.0, paddle.stopCost());
  }

  private static SearchSettings plan(String id, String experiment, SettingValues given) {
    CharacterSpec c = CharacterLibrary.locate().load(id);
    return PairSearch.make(c, c.experiment(experiment), given, null, 1);
  }

  // ---- a checkpoint from another run ----

  /**
   * A run folder of paddle {@code experiment} (5 generations, seed {@code seed}) whose search failed in its third
   * generation: run.json interrupted, the checkpoint of generation 2 and its history rows.
   */
  private Path interrupted(String name, String experiment, long seed) {
    CharacterSpec paddle = CharacterLibrary.locate().load("paddle");
    ExperimentSpec e = paddle.experiment(experiment);
    Evaluator evaluator = new Evaluator(paddle, e, EpisodeSettings.defaults());
    SearchSettings s = SearchSettings.original(5, SearchSettings.NO_STOP_COST).toBuilder().seed(seed).threads(1)
        .build();
    RunDirectory folder = RunDirectory.create(tmp.resolve(name));
    RunJournal journal = new RunJournal(folder, new RunRecord(paddle, e, "paddle", EpisodeSettings.defaults(), s),
        evaluator, ResumePoint.NONE, List.of(), null);
    AtomicInteger calls = new AtomicInteger();
    RuntimeException broken = new IllegalStateException("stopped in generation 3");
    assertThrows(IllegalStateException.class, () -> new CmaesSearch(s, paddle.layout().size()).run(x -> {
      if (calls.incrementAndGet() == 20) {
        throw broken;
      }
      return evaluator.cost(x);
    }, journal, new Cancellation(), ResumePoint.NONE));
    journal.abort(broken);
    assertEquals(2, CheckpointSlots.states(folder.folder()).get(0).engine().iteration());
    return folder.folder();
  }

  private static void copyTree(Path from, Path to) throws IOException {
    try (Stream<Path> s = Files.walk(from)) {
      for (Path p : s.sorted().toList()) {
        Path t = to.resolve(from.relativize(p).toString());
        if (Files.isDirectory(p)) {
          Files.createDirectories(t);
        } else {
          Files.copy(p, t, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        }
      }
    }
  }

  @Test
  void aCheckpointFromAnotherRunIsRefusedNamingTheCheckpointNotHistoryCsv() throws IOException {
    Path mine = interrupted("mine", "speed2", 1);
    Path otherExperiment = interrupted("other", "speed1", 1); // same seed, dimension and population
    Path otherSeed = interrupted("seed2", "speed2", 2);
    for (Path foreign : List.of(otherExperiment, otherSeed)) {
      Path victim = tmp.resolve("victim-" + foreign.getFileName());
      copyTree(mine, victim);
      try (Stream<Path> old = Files.list(victim.resolve("state"))) {
        for (Path p : old.toList()) {
          Files.delete(p);
        }
      }
      copyTree(foreign.resolve("state"), victim.resolve("state"));
      Files.copy(foreign.resolve("history.csv"), victim.resolve("history.csv"),
          java.nio.file.StandardCopyOption.REPLACE_EXISTING);
      Map<String, byte[]> before = snapshot(victim);
      Cli.Run r = Cli.run("--resume", victim.toString(), "--quiet");
      refused(r, victim.resolve("state").resolve("restart-0.*.json") + ": a checkpoint of another run");
      assertFalse(r.err().contains("history.csv"), r.toString());
      assertUnchanged(before, victim);
    }
    // Its own checkpoint: the identity it carries is the one run.json gives back, so it resumes and completes.
    Cli.Run own = Cli.run("--resume", mine.toString(), "--quiet");
    assertEquals(0, own.status(), own.toString());
    assertEquals("completed", RunJson.read(mine).outcome().status());
  }

  // ---- a full disk ----

  @Test
  void aFullDiskIsOneLineSayingTheRunStoppedAndHowToGoOn() {
    Path run = Paths.get("runs", "full");
    RuntimeException e = Optimization.stopped(new java.io.UncheckedIOException(run.resolve("run.json")
        + ": cannot write (No space left on device)", new IOException("No space left on device")), run, false);
    assertEquals(run.resolve("run.json") + ": cannot write (No space left on device); the run stopped with its last "
        + "checkpoint kept (run.json still says running: read as a run that was killed): make room and "
        + "swim-optimize --resume " + run, e.getMessage());
    assertTrue(Optimization.stopped(new java.io.UncheckedIOException("x: cannot write (full)", new IOException()),
        run, true).getMessage().contains("kept: make room"), "run.json said interrupted: no word of it");
    IllegalStateException bug = new IllegalStateException("a bug");
    assertEquals(bug, Optimization.stopped(bug, run, true), "anything else as it is");
  }

  // ---- counts without an upper bound ----

  @Test
  void everyCountInAFileHasAnUpperBound() throws IOException {
    String chain = TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1}");
    Path harmonics = write("harmonics.json", chain.replace("\"experiments\"", "\"gait\": {\"harmonics\": 100000}, "
        + "\"experiments\""));
    refusedWritingNothing("harmonics.json: gait.harmonics: must be in [1, 32], was 100000", harmonics.toString());
    Path copies = write("copies.json", chain.replace("\"limits\": [-0.6, 0.6]",
        "\"limits\": [-0.6, 0.6], \"copies\": 4294967297"));
    refusedWritingNothing("copies.json: joints[0].copies: must be in [1, 2], was 4294967297", copies.toString());
    Path population = write("population.json", TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1, "
        + "\"population\": 1000000000000}"));
    refusedWritingNothing("population.json: experiments[0].population: must be in [0, 1048576], was 1000000000000",
        population.toString());
    Path terms = write("terms.json", TestSwimmers.twoBoxes("{\"name\": \"default\", \"seconds\": 1}")
        .replace("\"terms\": 1", "\"terms\": 1e3"));
    refusedWritingNothing("terms.json: controllers[0].trajectory.terms: must be a whole number, was 1000.0",
        terms.toString());
  }

  // ---- false or perfect scores ----

  @Test
  void aCourseWhoseFirstWaypointHoldsTheStartIsRefused() throws IOException {
    write("course/start.json", "{\"waypoints\": [{\"x\": 0.2, \"depth\": 0.1}, {\"x\": 3, \"depth\": 1}]}");
    Path c = write("course/c.json", TestSwimmers.chain("{\"name\": \"default\", \"path\": \"start.json\", "
        + "\"seconds\": 5}"));
    refusedWritingNothing("c.json: experiments[0].path: the first waypoint, (0.2, 0.1) within 0.5 m, holds the start "
        + "(0, 0.0): it is reached before the first stroke", c.toString());
  }

  @Test
  void emptyRequirementsAreRefusedNotZeroOfZeroHold() throws IOException {
    Path f = write("empty.json", TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1, \"requirements\": {}, "
        + "\"objective\": {\"minimize\": \"work\"}}"));
    refusedWritingNothing("empty.json: experiments[0].requirements: is empty: give at least one requirement",
        f.toString());
  }

  @Test
  void aSetPointAboveTheWaterIsRefused() throws IOException {
    Path f = write("above.json", TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1, "
        + "\"setPoint\": {\"depth\": -1}, \"requirements\": {\"speed\": {\"atLeast\": 0.1}}}"));
    refusedWritingNothing("above.json: experiments[0].setPoint.depth: must be >= 0 (m below the surface; 0 is the "
        + "surface), was -1.0", f.toString());
  }

  @Test
  void aPathFarAwayIsRefusedNotFlattenedToCrossTrackZero() throws IOException {
    write("far/far.json", "{\"waypoints\": [{\"x\": 1e300, \"depth\": 1}]}");
    Path c = write("far/c.json", TestSwimmers.chain("{\"name\": \"default\", \"path\": \"far.json\", "
        + "\"seconds\": 5}"));
    refusedWritingNothing("far.json: waypoints[0].x: must be within 1000000 m of the "
        + "start, was 1.0E300", c.toString());
    // Within the bound the line-of-sight guidance keeps its cross-track error (the leg's length does not overflow).
    var los = new org.swim2d.control.steer.LineOfSight().update(0, 1, 0, 0, 1e6, 0, 1);
    assertEquals(-1.0, los.crossTrack(), 1e-9);
  }

  // ---- inputs read loosely ----

  @Test
  void textAfterTheJsonOfACharacterOrPathFileIsRefused() throws IOException {
    Path c = write("trailing.json", TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1}") + " {\"id\": 2}");
    refusedWritingNothing("trailing.json:1:", c.toString());
    refusedWritingNothing("invalid JSON", c.toString());
    write("tp/p.json", "{\"waypoints\": [{\"x\": 3, \"depth\": 1}]}\n]");
    Path withPath = write("tp/c.json", TestSwimmers.chain("{\"name\": \"default\", \"path\": \"p.json\", "
        + "\"seconds\": 5}"));
    refusedWritingNothing("p.json:2:1: invalid JSON", withPath.toString());
  }

  @Test
  void aStartFileWithADuplicatedSlotOrOnlyAHeaderIsRefused() throws IOException {
    Path c = write("st/c.json", TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1, "
        + "\"requirements\": {\"speed\": {\"atLeast\": 0.1}}, \"search\": {\"start\": \"start.csv\"}}"));
    String slot = CharacterLibrary.locate().load(c.toString()).layout().name(0);
    write("st/start.csv", ParameterFile.HEADER + "\n0," + slot + ",0.5\n1," + slot + ",0.25\n");
    refusedWritingNothing("start.csv:3: slot '" + slot + "' is given twice (first on line 2)", c.toString());
    write("st/start.csv", ParameterFile.HEADER + "\n");
    refusedWritingNothing("start.csv: gives no slot", c.toString());
  }

  @Test
  void iterationsBesideRequirementsIsRefused() throws IOException {
    Path f = write("iter.json", TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1, \"iterations\": 150, "
        + "\"requirements\": {\"speed\": {\"atLeast\": 0.1}}}"));
    refusedWritingNothing("iter.json: experiments[0].iterations: an experiment of requirements runs restarts until "
        + "they hold", f.toString());
  }

  @Test
  void aLibraryFileWhoseIdDiffersFromItsNameIsRefused() throws IOException {
    Path lib = Files.createDirectories(tmp.resolve("lib"));
    Files.writeString(lib.resolve("mine.json"), TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1}"));
    InputException e = assertThrows(InputException.class, () -> new CharacterLibrary(lib).load("mine"));
    assertEquals(lib.resolve("mine.json") + ": id: 'chain' differs from the file's name (mine.json); a character in "
        + "a characters/ folder is named by its file: make them the same", e.getMessage());
    // Given by its path, the file may carry any ID: its runs are named by the ID.
    assertEquals("chain", new CharacterLibrary(lib).load(lib.resolve("mine.json").toString()).id());
  }

  // ---- misleading lines ----

  @Test
  void aPathOrStartFileThatIsAFolderOrADeviceSaysWhatItIs() throws IOException {
    Files.createDirectories(tmp.resolve("dev/folder.json"));
    Path c = write("dev/c.json", TestSwimmers.chain("{\"name\": \"default\", \"path\": \"folder.json\", "
        + "\"seconds\": 5}"));
    refusedWritingNothing("folder.json: is a folder, not a path file", c.toString());
    Path s = write("dev/s.json", TestSwimmers.chain("{\"name\": \"default\", \"seconds\": 1, "
        + "\"requirements\": {\"speed\": {\"atLeast\": 0.1}}, \"search\": {\"start\": \"folder.json\"}}"));
    refusedWritingNothing("folder.json: is a folder, not a parameter file", s.toString());
    if (Files.exists(Paths.get("/dev/zero"))) {
      Path z = write("dev/z.json", TestSwimmers.chain("{\"name\": \"default\", \"path\": \"/dev/zero\", "
          + "\"seconds\": 5}"));
      refusedWritingNothing("/dev/zero: larger than 16 MiB, more than a path file can hold", z.toString());
    }
  }

  @Test
  void aPathSetToTheCharacterFileItselfSaysItIsNotAPathFile() throws IOException {
    Path c = write("self.json", TestSwimmers.chain("{\"name\": \"default\", \"path\": \"self.json\", "
        + "\"seconds\": 5}"));
    refusedWritingNothing("self.json: not a path file: no \"waypoints\" (its fields: "
        + "id, root, bodies, joints, experiments)", c.toString());
  }

  @Test
  void aCharacterWithoutBodiesOrParametersNamesItsFile() throws IOException {
    Path none = write("nobodies.json", "{\"id\": \"nobodies\", \"root\": \"a\", \"bodies\": [], "
        + "\"experiments\": [{\"name\": \"default\", \"seconds\": 1}]}");
    refusedWritingNothing("nobodies.json: bodies: the character has no bodies", none.toString());
    Path fixed = write("fixed.json", "{\"id\": \"fixed\", \"root\": \"a\", \"bodies\": [{\"name\": \"a\", "
        + "\"box\": [1, 0.2], \"density\": 1}], \"experiments\": [{\"name\": \"default\", \"seconds\": 1}]}");
    refusedWritingNothing(fixed + ": fixed has no parameters to optimize", fixed.toString());
  }

  @Test
  void ipopUnderABudgetCapsItsRestartsInsteadOfNamingRestart9999() {
    SearchSettings s = plan("eel", "default", new SettingValues().put(Setting.IPOP, true)
        .put(Setting.MAX_EVALUATIONS, 40L));
    int lambda = s.populationOf(0, 58);
    assertTrue(s.restarts() < 20, "capped: " + s.restarts());
    assertTrue((long) lambda << (s.restarts() - 1) <= SearchSettings.MAX_POPULATION);
    assertTrue((long) lambda << s.restarts() > SearchSettings.MAX_POPULATION, "and no lower");
    refusedWritingNothing("--ipop doubles the population at each restart: from 9, at most 17 restarts stay within "
        + "the largest population, 1048576, not 30; give --restarts 17 or fewer", "paddle", "speed1", "--ipop",
        "--restarts", "30");
  }

  /**
   * A run folder of {@code character}'s default experiment that stopped before its first generation: run.json
   * interrupted, no checkpoint (what a resume reads before any state).
   */
  private Path stoppedAtOnce(String name, CharacterSpec character, SearchSettings s) {
    ExperimentSpec e = character.experiment(null);
    EpisodeSettings episode = new EpisodeSettings(e.fluidOver(org.swim2d.physics.FluidParams.water()),
        EpisodeSettings.defaults().world(), EpisodeSettings.defaults().legacy());
    RunDirectory folder = RunDirectory.create(tmp.resolve(name));
    RunJournal journal = new RunJournal(folder, new RunRecord(character, e, character.source().toAbsolutePath()
        .toString(), episode, s), new Evaluator(character, e, episode), ResumePoint.NONE, List.of(), null);
    journal.abort(new IllegalStateException("stopped"));
    return folder.folder();
  }

  @Test
  void anEditedCoursePathOnResumeNamesThePathFileNotTheCharacterFile() throws IOException {
    Files.copy(Cli.root().resolve("characters/eel.json"), tmp.resolve("eel.json"));
    Path path = write("course.json", "{\"waypoints\": [{\"x\": 3, \"depth\": 1, \"within\": 4}]}");
    Path c = write("eelC.json", "{\"id\": \"eelC\", \"base\": \"eel.json\", \"steering\": {}, \"experiments\": "
        + "[{\"name\": \"default\", \"path\": \"course.json\", \"fluid\": {\"dragExponent\": 2}}]}");
    CharacterSpec eel = CharacterLibrary.locate().load(c.toString());
    Path run = stoppedAtOnce("course-run", eel, SearchSettings.original(1, SearchSettings.NO_STOP_COST));
    Files.writeString(path, "{\"waypoints\": [{\"x\": 4, \"depth\": 1, \"within\": 4}]}");
    Map<String, byte[]> before = snapshot(run);
    Cli.Run r = Cli.run("--resume", run.toString());
    refused(r, "the course's path file " + path.toAbsolutePath().normalize() + " (hash ");
    assertTrue(r.err().contains("changed since the run in " + run + " (the character file did not)"), r.toString());
    assertUnchanged(before, run);
  }

  @Test
  void aResumeWhereACharactersFolderOverridesTheBuiltInFileItUsedResumesWithTheBuiltIn() throws IOException {
    CharacterLibrary builtIn = new CharacterLibrary(List.of(CharacterLibrary.builtIn().orElseThrow()));
    CharacterSpec eel = builtIn.load("eel");
    SearchSettings s = SearchSettings.builder().iterations(1).population(4).seed(3).threads(1).build();
    Path run = stoppedAtOnce("builtin-run", eel, s);
    // run.json as a run of the jar's eel records it: its ID as the file, the built-in source.
    RunInfo info = RunJson.read(run);
    RunSubject sub = info.subject();
    RunSubject builtInSubject = new RunSubject(sub.character(), "eel", sub.characterHash(), sub.experiment(),
        sub.dimension(), sub.options(), CharacterLibrary.BUILT_IN + ":/" + CharacterLibrary.RESOURCE + "/eel.json");
    RunJson.write(RunDirectory.create(run).folder(), RunInfo.of(builtInSubject, info.settings(), info.outcome(),
        info.times()));
    // Resumed where characters/eel.json is another eel.
    Path here = Files.createDirectories(tmp.resolve("here/characters"));
    Files.writeString(here.resolve("eel.json"), Files.readString(Cli.root().resolve("characters/eel.json"))
        .replace("An eel of eight", "Another eel of eight"));
    String root = System.getProperty("swim2d.root");
    System.setProperty("swim2d.root", here.getParent().toString());
    Cli.Run r;
    try {
      assertFalse(CharacterLibrary.locate().load("eel").contentHash().equals(eel.contentHash()), "overridden");
      r = Cli.run("--resume", run.toString(), "--quiet");
    } finally {
      System.setProperty("swim2d.root", root);
    }
    assertEquals(0, r.status(), r.toString());
    assertEquals("completed", RunJson.read(run).outcome().status());
    assertEquals(eel.contentHash(), RunJson.read(run).subject().characterHash());
  }
}
