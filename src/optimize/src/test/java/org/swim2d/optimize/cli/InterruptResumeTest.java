package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.optimize.run.CheckpointSlots;

/**
 * A real JVM killed with SIGKILL at several moments (after its first generation, in the middle of a restart, with
 * one restart done, and again while it resumes), or stopped with Ctrl-C: {@code --resume} always finishes with
 * params.csv and history.csv byte for byte those of the uninterrupted run, and the same restarts in run.json.
 *
 * <p>Each moment is a step count, not a clock: the child ({@link PausingMain}) pauses its search once a given
 * restart has completed a given generation and says so on stdout; the test reads that line and only then kills
 * it, so a busy machine can neither make the kill come early nor let the run finish first.
 */
class InterruptResumeTest {
  private static final ObjectMapper JSON = new ObjectMapper();
  /**
   * Two restarts of 60 generations on one thread (so restart 1 starts when restart 0 ends). The resumes run on
   * other thread counts, which must not matter either.
   */
  private static final String[] RUN = {"paddle", "speed2", "--iterations", "60", "--restarts", "2", "--seed", "9",
      "--threads", "1", "--quiet"};

  @TempDir static Path tmp;
  private static Path whole;

  @BeforeAll
  static void uninterrupted() {
    whole = tmp.resolve("whole");
    assertEquals(0, Cli.run(with(RUN, "--out", whole.toString())).status());
  }

  @Test
  void sigkillAtAnyMomentThenResumeEqualsTheUninterruptedRun() throws Exception {
    record Moment(String name, String pause) {}
    List<Moment> moments = List.of(
        new Moment("after its first generation", "0:1"),
        new Moment("after 25 generations", "0:25"),
        new Moment("five generations after the first completed restart", "1:5"));
    for (Moment m : moments) {
      Path run = tmp.resolve("kill-" + moments.indexOf(m));
      Child c = Child.start(run, m.pause(), with(RUN, "--out", run.toString()));
      c.killed();
      JsonNode killed = JSON.readTree(run.resolve("run.json").toFile());
      assertEquals("running", killed.get("outcome").get("status").asText(), m.name() + ": run.json after a kill");

      Cli.Run resumed = Cli.run("--resume", run.toString(), "--quiet", "--threads", "2");
      assertEquals(0, resumed.status(), m.name() + ": " + resumed);
      assertSameAsWhole(run, m.name());
    }
  }

  /**
   * BIPOP (restarts one after another, planned from the ones before: 12 generations of lambda 9, of 18, two small
   * restarts of lambda 9 with drawn sigmas, then lambda 36 until the budget of 900 evaluations): killed in the
   * first small restart, and in the large one after four completed restarts, it resumes to the same files.
   */
  @Test
  void aBipopRunKilledInASmallRestartOrAfterCompletedRestartsResumesByteForByte() throws Exception {
    String[] bipop = {"paddle", "speed2", "--iterations", "12", "--bipop", "--max-evaluations", "900", "--seed", "9",
        "--threads", "1", "--quiet"};
    Path reference = tmp.resolve("bipop-whole");
    assertEquals(0, Cli.run(with(bipop, "--out", reference.toString())).status());
    JsonNode restarts = JSON.readTree(reference.resolve("run.json").toFile()).get("outcome").get("restarts");
    List<Integer> populations = new ArrayList<>();
    restarts.forEach(r -> populations.add(r.get("population").asInt()));
    assertEquals(List.of(9, 18, 9, 9, 36), populations, "the schedule this test kills into");
    assertEquals("BUDGET", restarts.get(4).get("stop").asText());
    record Moment(String pause, String regime) {}
    for (Moment m : List.of(new Moment("2:6", "SMALL"), new Moment("4:3", "LARGE"))) {
      Path run = tmp.resolve("bipop-kill-" + m.regime());
      Child.start(run, m.pause(), with(bipop, "--out", run.toString())).killed();
      var states = CheckpointSlots.states(run);
      assertTrue(states.size() <= 1, "one restart at a time: " + states.size());
      // A checkpoint the writer had written before the kill names the restart's regime (the schedule is in it).
      states.forEach(s -> assertEquals(m.regime(), s.plan().regime().name()));
      Cli.Run resumed = Cli.run("--resume", run.toString(), "--quiet", "--threads", "2");
      assertEquals(0, resumed.status(), m.pause() + ": " + resumed);
      for (String f : List.of("params.csv", "history.csv")) {
        assertArrayEquals(Files.readAllBytes(reference.resolve(f)), Files.readAllBytes(run.resolve(f)),
            "killed at " + m.pause() + ": " + f);
      }
      assertEquals(restarts, JSON.readTree(run.resolve("run.json").toFile()).get("outcome").get("restarts"));
    }
  }

  /**
   * An experiment of requirements (the default search: BIPOP under the file's budget of 240 evaluations, the
   * augmented Lagrangian's state in every checkpoint): killed before its first feasible candidate and after it, it
   * resumes to the same params.csv and history.csv, the same restarts and the same first feasible point.
   */
  @Test
  void aRequirementRunKilledBeforeOrAfterItsFirstFeasibleCandidateResumesByteForByte() throws Exception {
    Path chain = tmp.resolve("chain.json");
    Files.writeString(chain, org.swim2d.optimize.TestSwimmers.chainCruise(240));
    String[] goals = {chain.toString(), "--seed", "2", "--threads", "1", "--quiet"};
    Path reference = tmp.resolve("goals-whole");
    assertEquals(0, Cli.run(with(goals, "--out", reference.toString())).status());
    JsonNode outcome = JSON.readTree(reference.resolve("run.json").toFile()).get("outcome");
    JsonNode first = outcome.get("firstFeasible");
    int feasibleAt = first.get("generation").asInt();
    assertTrue(feasibleAt >= 2 && feasibleAt < 12, "the moments this test kills at: " + first);
    for (String pause : List.of("0:1", "0:12")) {
      Path run = tmp.resolve("goals-kill-" + pause.replace(':', '-'));
      Child.start(run, pause, with(goals, "--out", run.toString())).killed();
      assertTrue(CheckpointSlots.states(run).stream()
          .allMatch(st -> st.transform().size() == 5 + 4 * 2), "the Lagrangian's state of two constraints");
      Cli.Run resumed = Cli.run("--resume", run.toString(), "--quiet", "--threads", "2");
      assertEquals(0, resumed.status(), pause + ": " + resumed);
      for (String f : List.of("params.csv", "history.csv")) {
        assertArrayEquals(Files.readAllBytes(reference.resolve(f)), Files.readAllBytes(run.resolve(f)),
            "killed at " + pause + ": " + f);
      }
      JsonNode again = JSON.readTree(run.resolve("run.json").toFile()).get("outcome");
      assertEquals(outcome.get("restarts"), again.get("restarts"), pause);
      for (String k : List.of("evaluations", "restart", "generation")) {
        assertEquals(first.get(k), again.get("firstFeasible").get(k), pause + ": firstFeasible." + k);
      }
    }
  }

  @Test
  void killedTwiceOnceWhileResuming() throws Exception {
    Path run = tmp.resolve("twice");
    Child.start(run, "0:20", with(RUN, "--out", run.toString())).killed();
    Child again = Child.start(run, "0:50", "--resume", run.toString(), "--quiet", "--threads", "2");
    Cli.Run meanwhile = Cli.run("--resume", run.toString(), "--quiet");
    assertEquals(2, meanwhile.status(), "a folder another process writes is refused: " + meanwhile);
    assertTrue(meanwhile.err().contains("another swim-optimize is writing this run folder"), meanwhile.err());
    again.killed();
    assertEquals(0, Cli.run("--resume", run.toString(), "--quiet").status());
    assertSameAsWhole(run, "killed twice");
  }

  @Test
  void ctrlCWritesTheBestSoFarAndResumeFinishesTheSameRun() throws Exception {
    Path run = tmp.resolve("ctrlc");
    Child c = Child.start(run, "0:30", with(RUN, "--out", run.toString()));
    String printed = c.interrupted();
    assertTrue(c.process.exitValue() == 130 || c.process.exitValue() == 143, printed); // 128 + SIGINT or SIGTERM
    assertTrue(printed.contains("INTERRUPTED, best so far"), printed);
    assertTrue(printed.contains("--resume " + run), printed);
    JsonNode info = JSON.readTree(run.resolve("run.json").toFile());
    assertEquals("interrupted", info.get("outcome").get("status").asText());
    assertTrue(info.get("outcome").get("interrupted").asBoolean());
    JsonNode restarts = info.get("outcome").get("restarts");
    assertEquals(1, restarts.size(), "restart 1 had not started: " + restarts);
    int generations = restarts.get(0).get("generations").asInt();
    assertTrue(generations == 30 || generations == 31, "run.json says how far the restart got: " + generations);
    assertTrue(Files.size(run.resolve("params.csv")) > 0);
    assertTrue(Files.size(run.resolve("convergence.png")) > 0);

    Cli.Run resumed = Cli.run("--resume", run.toString(), "--quiet", "--threads", "2");
    assertEquals(0, resumed.status(), resumed.toString());
    assertSameAsWhole(run, "Ctrl-C");
    assertFalse(Files.exists(run.resolve("state")), "no checkpoints left once the run completed");
    Cli.Run again = Cli.run("--resume", run.toString());
    assertEquals(2, again.status(), "a completed run cannot be resumed: " + again);
    assertTrue(again.err().contains("the run completed; there is nothing to resume"), again.err());
  }

  private static void assertSameAsWhole(Path run, String what) throws IOException {
    assertArrayEquals(Files.readAllBytes(whole.resolve("params.csv")), Files.readAllBytes(run.resolve("params.csv")),
        what + ": params.csv");
    assertArrayEquals(Files.readAllBytes(whole.resolve("history.csv")),
        Files.readAllBytes(run.resolve("history.csv")), what + ": history.csv");
    JsonNode w = JSON.readTree(whole.resolve("run.json").toFile()).get("outcome");
    JsonNode r = JSON.readTree(run.resolve("run.json").toFile()).get("outcome");
    assertEquals(w.get("restarts"), r.get("restarts"), what + ": run.json restarts");
    assertEquals("completed", r.get("status").asText());
  }

  /** A swim-optimize JVM paused at a generation ({@link PausingMain}), and what it printed. */
  private static final class Child {
    final Process process;
    final BufferedReader output;
    final StringBuilder printed = new StringBuilder();

    private Child(Process process) {
      this.process = process;
      this.output = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8));
    }

    /** Starts the child and returns once it has paused at restart R, generation G ({@code "R:G"}). */
    static Child start(Path run, String pause, String... args) throws IOException {
      String classpath = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
      List<String> cmd = new ArrayList<>(List.of(Paths.get(System.getProperty("java.home"), "bin", "java").toString(),
          "-cp", classpath, "-Dswim2d.root=" + Cli.root(), "-Dswim2d.test.pause=" + pause,
          PausingMain.class.getName()));
      cmd.addAll(List.of(args));
      Child c = new Child(new ProcessBuilder(cmd).redirectErrorStream(true).start());
      for (String line; (line = c.output.readLine()) != null; ) {
        c.printed.append(line).append('\n');
        if (line.equals(PausingMain.PAUSED + " " + pause)) {
          return c;
        }
      }
      throw new AssertionError(run + ": the child ended before it reached " + pause + ":\n" + c.printed);
    }

    /** SIGKILL: no hook runs, nothing is flushed but what was already written. */
    void killed() throws InterruptedException {
      assertTrue(process.isAlive(), "paused, so still running");
      process.destroyForcibly();
      process.waitFor();
    }

    /**
     * Ctrl-C (SIGINT; SIGTERM, which runs the same hook, where the child ignores SIGINT as a background job's JVM
     * does, or there is no kill command); returns everything it printed, once it has exited.
     */
    String interrupted() throws Exception {
      assertTrue(process.isAlive(), "paused, so still running");
      // ProcessHandle.destroy: SIGTERM without closing the pipe the child's summary comes through (Process.destroy
      // would close it).
      if (ignoresSigint(process.pid())) {
        process.toHandle().destroy();
      } else {
        try {
          new ProcessBuilder("kill", "-INT", Long.toString(process.pid())).start().waitFor();
        } catch (IOException noKill) {
          process.toHandle().destroy();
        }
      }
      for (String line; (line = output.readLine()) != null; ) {
        printed.append(line).append('\n');
      }
      process.waitFor();
      return printed.toString();
    }

    /** Whether the process ignores SIGINT (Linux: bit 2 of SigIgn in /proc/PID/status); false if unknown. */
    private static boolean ignoresSigint(long pid) {
      try {
        for (String line : Files.readAllLines(Paths.get("/proc", Long.toString(pid), "status"))) {
          if (line.startsWith("SigIgn:")) {
            return (Long.parseLong(line.substring(7).strip(), 16) & 2) != 0;
          }
        }
      } catch (IOException | RuntimeException unknown) {
        return false;
      }
      return false;
    }
  }

  private static String[] with(String[] args, String... more) {
    List<String> all = new ArrayList<>(List.of(args));
    all.addAll(List.of(more));
    return all.toArray(new String[0]);
  }
}
