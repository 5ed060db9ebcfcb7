package org.swim2d.dist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.optimize.cli.SwimOptimize;

/**
 * The modules' descriptors at run time: the module jars the build made and their dependencies put on the module
 * path, and swim-optimize and swim-gui run from their modules ({@code -m}), so a missing {@code requires}, export
 * or {@code opens} (picocli's options, Jackson's run.json and checkpoints, opencsv's parameter files) fails here.
 * The unit tests and the shipped jars run on the class path (the parent pom's surefire configuration says why).
 */
class ModulePathIT {
  private static final ObjectMapper JSON = new ObjectMapper();

  @TempDir Path tmp;

  @Test
  void optimizeResumeAndEvaluateRunFromTheirModule() throws Exception {
    Path run = tmp.resolve("run");
    Run o = java("org.swim2d.optimize/org.swim2d.optimize.cli.SwimOptimize", "optimize", "paddle", "speed2",
        "--iterations", "2", "--seed", "3", "--threads", "1", "--quiet", "--out", run.toString());
    assertEquals(0, o.status(), o.toString());
    assertTrue(Files.exists(run.resolve("params.csv")) && Files.exists(run.resolve("convergence.png")), o.out());
    Run resumed = java("org.swim2d.optimize/org.swim2d.optimize.cli.SwimOptimize", "--resume", run.toString());
    assertEquals(2, resumed.status(), resumed.toString());
    assertTrue(resumed.err().contains("the run completed; there is nothing to resume"), resumed.err());
    Run e = java("org.swim2d.optimize/org.swim2d.optimize.cli.SwimOptimize", "evaluate", "paddle", "speed2",
        run.resolve("params.csv").toString(), "--json");
    assertEquals(0, e.status(), e.toString());
    JsonNode expected = JSON.readTree(inProcess("evaluate", "paddle", "speed2", run.resolve("params.csv").toString(),
        "--json"));
    assertEquals(expected.get("cost").asDouble(), JSON.readTree(e.out()).get("cost").asDouble(), 0.0,
        "the module path's numbers are the class path's");
  }

  @Test
  void renderRunsFromTheGuiModule() throws Exception {
    Path gif = tmp.resolve("t.gif");
    Path root = Paths.get(System.getProperty("swim2d.root"));
    Run r = java("org.swim2d.gui/org.swim2d.gui.SwimGui", "render", "tadpole",
        root.resolve("params/tadpole.csv").toString(), "--out", gif.toString(), "--seconds", "0.5");
    assertEquals(0, r.status(), r.toString());
    assertTrue(Files.size(gif) > 1000, r.toString());
  }

  /** What one process printed and returned. */
  record Run(int status, String out, String err) {
    @Override
    public String toString() {
      return "status " + status + "\n--- stdout\n" + out + "--- stderr\n" + err;
    }
  }

  /** {@code java --module-path ... -m module/main args} in {@link #tmp}, from the checkout's characters. */
  private Run java(String module, String... args) throws Exception {
    List<String> cmd = new ArrayList<>(List.of(Paths.get(System.getProperty("java.home"), "bin", "java").toString(),
        "-Djava.awt.headless=true", "-Dswim2d.root=" + System.getProperty("swim2d.root"), "--module-path",
        modulePath(), "-m", module));
    cmd.addAll(List.of(args));
    Path out = Files.createTempFile(tmp, "out", ".txt");
    Path err = Files.createTempFile(tmp, "err", ".txt");
    Process p = new ProcessBuilder(cmd).directory(Paths.get(System.getProperty("swim2d.root")).toFile())
        .redirectOutput(out.toFile()).redirectError(err.toFile()).start();
    if (!p.waitFor(5, TimeUnit.MINUTES)) {
      p.destroyForcibly();
      throw new AssertionError(cmd + " did not finish in 5 minutes");
    }
    return new Run(p.exitValue(), Files.readString(out), Files.readString(err));
  }

  /**
   * This test's class path without its own classes and the test libraries: the swim2d module jars (the reactor's
   * packaged jars at integration-test) and every library they need.
   */
  private static String modulePath() {
    String cp = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
    List<String> entries = Arrays.stream(cp.split(File.pathSeparator))
        .filter(e -> e.endsWith(".jar") && !e.contains("junit") && !e.contains("opentest4j")
            && !e.contains("apiguardian") && !e.contains("surefire") && !e.contains("failsafe"))
        .toList();
    assertTrue(entries.stream().anyMatch(e -> e.contains("swim-optimize")) && entries.stream()
        .anyMatch(e -> e.contains("swim-gui")), "the module jars are on the test's class path: " + cp);
    return entries.stream().collect(Collectors.joining(File.pathSeparator));
  }

  /** What the command line prints run in this JVM, on the class path. */
  private static String inProcess(String... args) {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    PrintStream stdout = new PrintStream(out, true, StandardCharsets.UTF_8);
    assertEquals(0, SwimOptimize.execute(stdout, System.err, args), String.join(" ", args));
    return out.toString(StandardCharsets.UTF_8);
  }
}
