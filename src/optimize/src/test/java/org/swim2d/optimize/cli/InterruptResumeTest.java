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
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A real JVM killed with SIGKILL at several moments (before its first generation, in the middle of a restart,
 * with one restart done, and again while it resumes), or stopped with Ctrl-C: {@code --resume} always finishes
 * with params.csv and history.csv byte for byte those of the uninterrupted run, and the same restarts in run.json.
 */
class InterruptResumeTest {
  private static final ObjectMapper JSON = new ObjectMapper();
  /**
   * Two restarts of 60 generations on one thread (so restart 1 starts when restart 0 ends): a few seconds, long
   * enough to kill anywhere. The resumes run on other thread counts, which must not matter either.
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
    record Moment(String name, Predicate<Path> reached) {}
    List<Moment> moments = List.of(
        new Moment("as soon as run.json exists", run -> Files.exists(run.resolve("run.json"))),
        new Moment("after 25 generations", run -> rows(run) >= 25),
        new Moment("after the first completed restart", run -> rows(run) >= 65));
    for (Moment m : moments) {
      Path run = tmp.resolve("kill-" + moments.indexOf(m));
      Process p = start(run, RUN);
      waitFor(p, run, m.reached(), m.name());
      p.destroyForcibly(); // SIGKILL: no hook runs, nothing is flushed but what was already written
      assertTrue(p.waitFor(30, TimeUnit.SECONDS));
      JsonNode killed = JSON.readTree(run.resolve("run.json").toFile());
      assertEquals("running", killed.get("outcome").get("status").asText(), m.name() + ": run.json after a kill");

      Cli.Run resumed = Cli.run("--resume", run.toString(), "--quiet", "--threads", "2");
      assertEquals(0, resumed.status(), m.name() + ": " + resumed);
      assertSameAsWhole(run, m.name());
    }
  }

  @Test
  void killedTwiceOnceWhileResuming() throws Exception {
    Path run = tmp.resolve("twice");
    Process p = start(run, RUN);
    waitFor(p, run, r -> rows(r) >= 20, "20 generations");
    p.destroyForcibly();
    assertTrue(p.waitFor(30, TimeUnit.SECONDS));
    int before = rows(run);
    Process again = start(run, "--resume", run.toString(), "--quiet", "--threads", "2");
    waitFor(again, run, r -> rows(r) >= before + 30, "30 more generations");
    Cli.Run meanwhile = Cli.run("--resume", run.toString(), "--quiet");
    assertEquals(2, meanwhile.status(), "a folder another process writes is refused: " + meanwhile);
    assertTrue(meanwhile.err().contains("another swim-optimize is writing this run folder"), meanwhile.err());
    again.destroyForcibly();
    assertTrue(again.waitFor(30, TimeUnit.SECONDS));
    assertEquals(0, Cli.run("--resume", run.toString(), "--quiet").status());
    assertSameAsWhole(run, "killed twice");
  }

  @Test
  void ctrlCWritesTheBestSoFarAndResumeFinishesTheSameRun() throws Exception {
    Path run = tmp.resolve("ctrlc");
    Process p = start(run, RUN);
    waitFor(p, run, r -> rows(r) >= 30, "30 generations");
    interrupt(p);
    if (!p.waitFor(5, TimeUnit.SECONDS)) {
      p.destroy(); // SIGINT is ignored when the JVM inherits it ignored (a background job); SIGTERM runs the same hook
    }
    assertTrue(p.waitFor(60, TimeUnit.SECONDS), "exits after Ctrl-C");
    String printed = Files.readString(run.resolveSibling(run.getFileName() + ".out"));
    assertTrue(p.exitValue() == 130 || p.exitValue() == 143, printed); // 128 + SIGINT or SIGTERM
    assertTrue(printed.contains("INTERRUPTED, best so far"), printed);
    assertTrue(printed.contains("--resume " + run), printed);
    JsonNode info = JSON.readTree(run.resolve("run.json").toFile());
    assertEquals("interrupted", info.get("outcome").get("status").asText());
    assertTrue(info.get("outcome").get("interrupted").asBoolean());
    for (JsonNode r : info.get("outcome").get("restarts")) {
      assertTrue(r.get("generations").asInt() > 0, "run.json says how far each restart got: " + r);
    }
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

  /** History rows written so far (0 while there is no file). */
  private static int rows(Path run) {
    try {
      return Math.max(0, (int) Files.readString(run.resolve("history.csv")).chars().filter(c -> c == '\n').count() - 1);
    } catch (IOException e) {
      return 0;
    }
  }

  private static void waitFor(Process p, Path run, Predicate<Path> reached, String what) throws Exception {
    long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
    while (!reached.test(run) && p.isAlive() && System.nanoTime() < deadline) {
      Thread.sleep(5);
    }
    assertTrue(p.isAlive(), "the run should still be going " + what + ": " + Files.readString(
        run.resolveSibling(run.getFileName() + ".out")));
  }

  private static Process start(Path run, String... args) throws IOException {
    String classpath = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
    List<String> cmd = new ArrayList<>(List.of(Paths.get(System.getProperty("java.home"), "bin", "java").toString(),
        "-cp", classpath, "-Dswim2d.root=" + Cli.root(), SwimOptimize.class.getName()));
    cmd.addAll(List.of(args));
    if (args[0].equals(RUN[0])) {
      cmd.addAll(List.of("--out", run.toString()));
    }
    return new ProcessBuilder(cmd).redirectErrorStream(true)
        .redirectOutput(ProcessBuilder.Redirect.appendTo(run.resolveSibling(run.getFileName() + ".out").toFile()))
        .start();
  }

  private static String[] with(String[] args, String... more) {
    List<String> all = new ArrayList<>(List.of(args));
    all.addAll(List.of(more));
    return all.toArray(new String[0]);
  }

  /** SIGINT, as Ctrl-C sends; SIGTERM (which runs the same hook) where there is no kill command. */
  private static void interrupt(Process p) throws Exception {
    try {
      new ProcessBuilder("kill", "-INT", Long.toString(p.pid())).start().waitFor();
    } catch (IOException noKill) {
      p.destroy();
    }
  }
}
