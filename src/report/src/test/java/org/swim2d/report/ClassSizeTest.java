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
 * past it is split before it mixes concerns again.
 */
class ClassSizeTest {
  static final int LINES = 300;
  /** The packages the rule holds in, as their folders under a module's src/main/java. */
  static final List<String> PACKAGES = List.of("org/swim2d/gui/ui", "org/swim2d/optimize/run");

  @Test
  void noClassOfTheWindowOrTheRunFolderGrowsPastTheLimit() throws IOException {
    Path src = Paths.get(System.getProperty("swim2d.root", "../..")).toAbsolutePath().normalize().resolve("src");
    Map<String, Long> lengths = lengths(src);
    assertTrue(lengths.containsKey("SwimApp.java") && lengths.containsKey("RunDirectory.java"),
        "expected the classes of gui.ui and optimize.run, found " + lengths.keySet());
    List<String> faults = new ArrayList<>();
    lengths.forEach((name, n) -> {
      if (n > LINES) {
        faults.add(name + ": " + n + " lines, more than " + LINES + ": split it along its concerns");
      }
    });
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
