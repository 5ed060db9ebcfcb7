package org.swim2d.optimize.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.search.Cancellation;
import org.swim2d.search.CmaesSearch;
import org.swim2d.search.ResumePoint;
import org.swim2d.search.SearchSettings;

/** The journal of a run whose search fails: run.json never stays "running" once the process has given up. */
class RunJournalTest {
  @TempDir Path dir;

  @Test
  void aSearchThatFailsLeavesRunJsonInterruptedWithHowFarItGot() {
    CharacterSpec paddle = CharacterLibrary.locate().load("paddle");
    var experiment = paddle.experiment("speed2");
    Evaluator evaluator = new Evaluator(paddle, experiment, EpisodeSettings.defaults());
    SearchSettings s = SearchSettings.original(5, SearchSettings.NO_STOP_COST).toBuilder().threads(1).build();
    RunRecord record = new RunRecord(paddle, experiment, "paddle", EpisodeSettings.defaults(), s);
    RunDirectory folder = RunDirectory.create(dir.resolve("run"));
    RunJournal journal = new RunJournal(folder, record, evaluator, ResumePoint.NONE, List.of(), null);
    AtomicInteger calls = new AtomicInteger();
    IllegalStateException broken = new IllegalStateException("broken at evaluation 20");
    RuntimeException thrown = assertThrows(RuntimeException.class, () -> new CmaesSearch(s, 7).run(x -> {
      if (calls.incrementAndGet() == 20) { // in generation 3 (lambda 9): two generations are complete
        throw broken;
      }
      return evaluator.cost(x);
    }, journal, new Cancellation(), ResumePoint.NONE));
    assertSame(broken, thrown);
    journal.abort(thrown);

    RunInfo info = RunJson.read(folder.folder());
    assertEquals(RunOutcome.INTERRUPTED, info.outcome().status(), "not running: the process gave up");
    assertTrue(info.outcome().interrupted());
    assertEquals(2, info.outcome().restarts().get(0).generations(), "how far it got: its last checkpoint");
    assertEquals(18, info.outcome().evaluations());
    assertEquals(2, CheckpointSlots.states(folder.folder()).get(0).engine().iteration(),
        "the checkpoint stays for --resume");
  }

  /**
   * A full disk, simulated: the checkpoint folder's place is taken by a file, so the first checkpoint's write
   * fails with an IOException on the writer thread, and every later write of the journal throws that failure
   * again. The run stops with that one failure (never "Self-suppression not permitted"), and run.json says
   * interrupted; when run.json cannot be written either, abort says so and the failure carries why.
   */
  @Test
  void aFullDiskStopsTheRunWithOneFailureAndRunJsonInterrupted() throws Exception {
    CharacterSpec paddle = CharacterLibrary.locate().load("paddle");
    var experiment = paddle.experiment("speed2");
    Evaluator evaluator = new Evaluator(paddle, experiment, EpisodeSettings.defaults());
    SearchSettings s = SearchSettings.original(5, SearchSettings.NO_STOP_COST).toBuilder().threads(1).build();
    RunRecord record = new RunRecord(paddle, experiment, "paddle", EpisodeSettings.defaults(), s);
    RunDirectory folder = RunDirectory.create(dir.resolve("run"));
    RunJournal journal = new RunJournal(folder, record, evaluator, ResumePoint.NONE, List.of(), null);
    java.nio.file.Files.writeString(folder.folder().resolve(RunDirectory.STATE), "no room for a folder");
    RuntimeException thrown = assertThrows(RuntimeException.class, () -> new CmaesSearch(s, 7).run(evaluator::cost,
        journal, new Cancellation(), ResumePoint.NONE));
    assertTrue(thrown instanceof java.io.UncheckedIOException, thrown.toString());
    assertTrue(thrown.getMessage().contains("cannot write the checkpoint"), thrown.getMessage());
    assertTrue(journal.abort(thrown), "run.json written");
    assertEquals(0, thrown.getSuppressed().length, "the writer's failure is not added to itself");
    assertEquals(RunOutcome.INTERRUPTED, RunJson.read(folder.folder()).outcome().status());

    // Nothing can be written any more (the folder itself gone, a file in its place): abort says run.json was not.
    RunDirectory gone = RunDirectory.create(dir.resolve("gone"));
    RunJournal second = new RunJournal(gone, record, evaluator, ResumePoint.NONE, List.of(), null);
    try (var files = java.nio.file.Files.list(gone.folder())) {
      for (Path p : files.toList()) {
        java.nio.file.Files.delete(p);
      }
    }
    java.nio.file.Files.delete(gone.folder());
    java.nio.file.Files.writeString(gone.folder(), "a file where the run folder was");
    java.io.UncheckedIOException disk = new java.io.UncheckedIOException("history.csv: cannot write (No space left "
        + "on device)", new java.io.IOException("No space left on device"));
    assertFalse(second.abort(disk), "run.json could not be written");
    assertTrue(java.util.Arrays.stream(disk.getSuppressed()).allMatch(x -> x != disk));
    assertTrue(disk.getSuppressed().length >= 1, "why run.json was not written rides along");
  }
}
