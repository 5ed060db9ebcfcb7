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
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Ctrl-C in a real JVM: the shutdown hook writes the best so far with run.json saying interrupted, and
 * {@code --resume} finishes the run with exactly the result of an uninterrupted one.
 */
class InterruptResumeTest {
  private static final ObjectMapper JSON = new ObjectMapper();
  // Long enough (5 x 200 generations, ~1.5 s each) that the run is still going well after its first checkpoint.
  private static final String[] RUN = {"paddle", "speed2", "--iterations", "200", "--restarts", "5", "--seed", "9",
      "--threads", "1", "--quiet"};

  @TempDir Path tmp;

  @Test
  void ctrlCWritesTheBestSoFarAndResumeFinishesTheSameRun() throws Exception {
    Path run = tmp.resolve("run");
    Process p = start(run);
    Path json = run.resolve("run.json");
    long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
    while (!Files.exists(json) && p.isAlive() && System.nanoTime() < deadline) {
      Thread.sleep(20); // the checkpoint after the first completed restart
    }
    assertTrue(p.isAlive(), "the run should still be going after its first restart: " + output(p));
    interrupt(p);
    if (!p.waitFor(5, TimeUnit.SECONDS)) {
      p.destroy(); // SIGINT is ignored when the JVM inherits it ignored (a background job); SIGTERM runs the same hook
    }
    assertTrue(p.waitFor(60, TimeUnit.SECONDS), "exits after Ctrl-C");
    String printed = output(p);
    System.out.println("interrupted run exited with status " + p.exitValue());
    assertTrue(p.exitValue() == 130 || p.exitValue() == 143, printed); // 128 + SIGINT or SIGTERM
    assertTrue(printed.contains("INTERRUPTED, best so far"), printed);
    assertTrue(printed.contains("--resume " + run), printed);

    JsonNode info = JSON.readTree(json.toFile());
    assertTrue(info.get("outcome").get("interrupted").asBoolean(), info.toString());
    int completed = 0;
    for (JsonNode r : info.get("outcome").get("restarts")) {
      completed += r.get("stop").asText().equals("INTERRUPTED") ? 0 : 1;
    }
    assertTrue(completed >= 1 && completed < 5, completed + " restarts completed before Ctrl-C");
    assertTrue(Files.size(run.resolve("params.csv")) > 0);
    assertTrue(Files.size(run.resolve("convergence.png")) > 0);

    Cli.Run resumed = Cli.run("--resume", run.toString(), "--quiet", "--threads", "2");
    assertEquals(0, resumed.status(), resumed.toString());
    JsonNode after = JSON.readTree(json.toFile());
    assertFalse(after.get("outcome").get("interrupted").asBoolean());
    assertEquals(5, after.get("outcome").get("restarts").size());
    Cli.Run again = Cli.run("--resume", run.toString());
    assertEquals(2, again.status(), "a completed run cannot be resumed: " + again);

    Path whole = tmp.resolve("whole");
    List<String> args = new ArrayList<>(List.of(RUN));
    args.addAll(List.of("--out", whole.toString()));
    assertEquals(0, Cli.run(args.toArray(new String[0])).status());
    assertArrayEquals(Files.readAllBytes(whole.resolve("params.csv")), Files.readAllBytes(run.resolve("params.csv")),
        "interrupted + resumed == uninterrupted");
    JsonNode w = JSON.readTree(whole.resolve("run.json").toFile());
    assertEquals(w.get("outcome").get("restarts"), after.get("outcome").get("restarts"));
    assertEquals(OptimizeCommandTest.historyWithoutTimes(whole), OptimizeCommandTest.historyWithoutTimes(run));
  }

  private static Process start(Path run) throws IOException {
    String classpath = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
    List<String> cmd = new ArrayList<>(List.of(Paths.get(System.getProperty("java.home"), "bin", "java").toString(),
        "-cp", classpath, "-Dswim2d.root=" + Cli.root(), SwimOptimize.class.getName()));
    cmd.addAll(List.of(RUN));
    cmd.addAll(List.of("--out", run.toString()));
    return new ProcessBuilder(cmd).redirectErrorStream(true)
        .redirectOutput(run.resolveSibling("out.txt").toFile()).start();
  }

  /** SIGINT, as Ctrl-C sends; SIGTERM (which runs the same hook) where there is no kill command. */
  private static void interrupt(Process p) throws Exception {
    try {
      new ProcessBuilder("kill", "-INT", Long.toString(p.pid())).start().waitFor();
    } catch (IOException noKill) {
      p.destroy();
    }
  }

  private String output(Process p) throws IOException {
    Path f = tmp.resolve("out.txt");
    return Files.exists(f) ? Files.readString(f) : "";
  }
}
