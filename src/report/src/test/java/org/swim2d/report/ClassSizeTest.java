package org.swim2d.report;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The window's state and the run folder stay split along their concerns (docs/architecture.md, "Layers"): no main
 * class of {@code gui.ui} or {@code optimize.run} is longer than {@value #LINES} lines, so a class that grows
 * past it is split before it mixes concerns again. The classes that were longer when the rule came are listed
 * with the length they may not pass; the list only shrinks (a listed class under the limit fails until it is
 * taken off).
 */
class ClassSizeTest {
  static final int LINES = 300;
  /** The packages the rule holds in, as their folders under a module's src/main/java. */
  static final List<String> PACKAGES = List.of("org/swim2d/gui/ui", "org/swim2d/optimize/run");
  /** Longer before the rule: each may not grow; split it and take it off. */
  static final Map<String, Integer> STILL_LONGER = Map.of(
      "EvaluationRecord.java", 379,
      "RunRecord.java", 334);

  @Test
  void noClassOfTheWindowOrTheRunFolderGrowsPastTheLimit() throws IOException {
    Path src = Paths.get(System.getProperty("swim2d.root", "../..")).toAbsolutePath().normalize().resolve("src");
    Map<String, Long> lengths = lengths(src);
    assertTrue(lengths.containsKey("SwimApp.java") && lengths.containsKey("RunDirectory.java"),
        "expected the classes of gui.ui and optimize.run, found " + lengths.keySet());
    List<String> faults = new ArrayList<>();
    lengths.forEach((name, n) -> {
      Integer ceiling = STILL_LONGER.get(name);
      if (ceiling == null && n > LINES) {
        faults.add(name + ": " + n + " lines, more than " + LINES + ": split it along its concerns");
      } else if (ceiling != null && n > ceiling) {
        faults.add(name + ": " + n + " lines, more than the " + ceiling + " it had: split it, do not grow it");
      } else if (ceiling != null && n <= LINES) {
        faults.add(name + ": " + n + " lines now: take it off ClassSizeTest.STILL_LONGER");
      }
    });
    STILL_LONGER.keySet().stream().filter(k -> !lengths.containsKey(k))
        .forEach(k -> faults.add(k + ": listed in ClassSizeTest.STILL_LONGER but gone: take it off"));
    assertTrue(faults.isEmpty(), String.join("\n", faults));
  }

  /** Lines of each main source file of the packages, by file name. */
  static Map<String, Long> lengths(Path src) throws IOException {
    Map<String, Long> lengths = new TreeMap<>();
    try (Stream<Path> files = Files.walk(src)) {
      for (Path f : files.filter(ClassSizeTest::inPackages).toList()) {
        try (Stream<String> lines = Files.lines(f)) {
          lengths.put(f.getFileName().toString(), lines.count());
        }
      }
    }
    return lengths;
  }

  private static boolean inPackages(Path f) {
    String p = f.toString().replace('\\', '/');
    return p.endsWith(".java") && PACKAGES.stream().anyMatch(pkg -> {
      int at = p.indexOf("/src/main/java/" + pkg + "/");
      return at >= 0 && p.indexOf('/', at + "/src/main/java/".length() + pkg.length() + 1) < 0;
    });
  }
}
