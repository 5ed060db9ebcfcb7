package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The six parameter files the original program shipped, replayed with every correction switched back off
 * ({@code --legacy all}) and with none, beside what the original measured (docs/original.md section 13.3).
 *
 * <p>The golden numbers are what this engine gives now (JBox2D 2.2.1.1 is not the original's engine, so equality
 * with the original is not expected; docs/optimizer.md explains the differences). They change only on purpose.
 */
class OriginalParamsTest {
  private static final List<String> TABLE = new ArrayList<>();

  @ParameterizedTest(name = "{0} {1}")
  @CsvSource({
    // file,                 character,       experiment, original cost, legacy all,           no legacy
    "tadpole.csv,            tadpole,         default,    3.0e-5,        0.6486854553222656,   0.24971437454223633",
    "tadpole_highIters.csv,  tadpole,         highIters,  3.13e-4,       0.07195568084716797,  0.5100679397583008",
    "paddle_speed1.csv,      paddle,          speed1,     284.37,        258.1933195531019,    258.1933195531019",
    "paddle_speed2.csv,      paddle,          speed2,     800.50,        800.5012244136888,    800.5012244136888",
    "paddle_speed3.csv,      paddle,          speed3,     2053.29,       2053.2649345640093,   2053.2649345640093",
    "humanFlyRefTraj.csv,    humanFlyRefTraj, default,    155626.8,      215025.38764637132,   356028.34172751935"
  })
  void replayedBesideTheOriginal(String file, String character, String experiment, double original,
      double legacyAll, double corrected) throws IOException {
    JsonNode all = EvaluateCommandTest.json("evaluate", character, experiment, Cli.original(file), "--legacy", "all",
        "--json");
    JsonNode none = EvaluateCommandTest.json("evaluate", character, experiment, Cli.original(file), "--json");
    double a = all.get("cost").asDouble();
    double n = none.get("cost").asDouble();
    TABLE.add(String.format(Locale.ROOT, "| %s | %s %s | %.6g | %.6g | %.3f | %.6g | %.3f |", file, character,
        experiment, original, a, all.get("final_x").asDouble(), n, none.get("final_x").asDouble()));
    assertEquals(legacyAll, a, 1e-9 * Math.abs(legacyAll), file + " under --legacy all");
    assertEquals(corrected, n, 1e-9 * Math.abs(corrected), file + " with every correction");
  }

  @AfterAll
  static void print() {
    System.out.println("| file | evaluated as | original cost (original.md 13.3) | --legacy all: cost | final x | "
        + "corrected: cost | final x |");
    TABLE.forEach(System.out::println);
  }
}
