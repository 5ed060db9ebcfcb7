package org.swim2d.optimize.launch;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.base.InputException;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.optimize.cli.SwimOptimize;
import org.swim2d.optimize.setting.Setting;
import org.swim2d.optimize.setting.SettingValues;

/** A run started from a request value, without the command line, is the command line's run. */
class OptimizationRequestTest {
  @Test
  void aRequestRunsWhatTheCommandLineRuns(@TempDir Path tmp) throws IOException {
    SettingValues given = new SettingValues().put(Setting.ITERATIONS, 2).put(Setting.SEED, 3L);
    Path byRequest = tmp.resolve("request");
    OptimizationRequest r = new OptimizationRequest(List.of("paddle", "speed2"), given, null, 1, byRequest, null, true);
    StringWriter printed = new StringWriter();
    ByteArrayOutputStream progress = new ByteArrayOutputStream();
    int status;
    try (PrintWriter out = new PrintWriter(printed);
        PrintStream err = new PrintStream(progress, true, StandardCharsets.UTF_8)) {
      status = Optimization.of(r).run(out, err);
    }
    assertEquals(0, status, printed.toString());
    assertTrue(printed.toString().contains("paddle speed2: best cost"), printed.toString());
    assertEquals("", progress.toString(StandardCharsets.UTF_8), "quiet: no progress");

    Path byCli = tmp.resolve("cli");
    PrintStream quiet = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
    assertEquals(0, SwimOptimize.execute(quiet, quiet, "optimize", "paddle", "speed2", "--iterations", "2",
        "--seed", "3", "--threads", "1", "--quiet", "--out", byCli.toString()));
    assertArrayEquals(Files.readAllBytes(byCli.resolve("params.csv")), Files.readAllBytes(byRequest.resolve(
        "params.csv")), "the same best vector, bit for bit");
  }

  @Test
  void theRequestIsAValueTheCallerCannotChangeAfterwards() {
    SettingValues given = new SettingValues().put(Setting.ITERATIONS, 2);
    List<String> words = new ArrayList<>(List.of("paddle"));
    OptimizationRequest r = OptimizationRequest.of(words, given);
    given.put(Setting.SEED, 9L);
    words.add("tadpole");
    assertEquals(List.of("paddle"), r.targets());
    assertTrue(!r.given().given(Setting.SEED) && r.given().given(Setting.ITERATIONS), "its own copy");
    assertThrows(UnsupportedOperationException.class, () -> r.given().put(Setting.SEED, 1L));
  }

  @Test
  void aResumeTakesOnlyThreadsAndQuiet(@TempDir Path tmp) {
    InputException e = assertThrows(InputException.class, () -> new OptimizationRequest(List.of(),
        new SettingValues().put(Setting.SEED, 2L), null, 2, null, tmp, true));
    assertTrue(e.getMessage().startsWith("--resume takes every setting from DIR/run.json"), e.getMessage());
    assertEquals(tmp, new OptimizationRequest(List.of(), new SettingValues(), null, 2, null, tmp, true).resume());
    assertEquals("--threads must be in [1, 1024], was 0", assertThrows(InputException.class,
        () -> new OptimizationRequest(List.of("paddle"), new SettingValues(), null, 0, null, null, false)
            .threadCount()).getMessage());
  }

  @Test
  void aCharacterNameStartsANewGroup() {
    CharacterLibrary lib = CharacterLibrary.locate();
    List<String> pairs = Targets.parse(lib, List.of("paddle", "speed1", "tadpole", "highIters", "humanFly"), Set.of())
        .stream().map(Targets.Target::runName).toList();
    assertEquals(List.of("paddle_speed1", "tadpole_highIters", "humanFly"), pairs);
    assertEquals(List.of("paddle", "tadpole"),
        Targets.parse(lib, List.of("paddle", "tadpole"), Set.of()).stream().map(Targets.Target::runName).toList());
  }
}
