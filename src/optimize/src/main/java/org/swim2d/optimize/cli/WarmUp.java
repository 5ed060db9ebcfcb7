package org.swim2d.optimize.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.List;
import java.util.Map;
import org.swim2d.control.spec.CharacterLibrary;
import org.swim2d.optimize.run.ConvergencePlot;
import org.swim2d.optimize.search.GenerationStats;

/**
 * Loads, on a second core, what an optimization needs later but its first seconds run on one thread: the JSON
 * library (character files, run.json), the built-in characters' zip file system, and the plotting and image
 * classes of convergence.png. A short run spends more time loading classes than evaluating (docs/performance.md,
 * "Fixed cost"); started before the command line is parsed, this overlaps with it. It changes no result: it only
 * initializes classes, which the JVM does once whichever thread asks first.
 */
final class WarmUp {
  private WarmUp() {}

  /** Starts the warm-up on a daemon thread (it never keeps the JVM alive). */
  static void start() {
    Thread t = new Thread(WarmUp::run, "swim-optimize-warm-up");
    t.setDaemon(true);
    t.setPriority(Thread.MIN_PRIORITY);
    t.start();
  }

  private static void run() {
    try {
      ObjectMapper json = new ObjectMapper();
      json.readTree(json.writeValueAsBytes(Map.of("warm", List.of(1.0, 2.0))));
      CharacterLibrary.locate();
      ConvergencePlot.png(List.of(new GenerationStats(0, 1, 1, 1, 1, 0.2, 0),
          new GenerationStats(0, 2, 2, 0.5, 1, 0.2, 0)), "warm-up");
    } catch (java.io.IOException | RuntimeException | LinkageError ignored) {
      // Only a head start: whatever fails here fails again where it is needed, and is reported there.
    }
  }

  /**
   * Whether a command line runs an optimization (the words do not start with a subcommand or help), unless
   * {@code -Dswim2d.warmUp=false} (the benchmark's "before").
   */
  static boolean optimizes(String[] args) {
    if (args.length == 0 || "false".equals(System.getProperty("swim2d.warmUp"))) {
      return false;
    }
    return switch (args[0]) {
      case "evaluate", "list", "cma-trace", "sweep", "collect", "-h", "--help", "-V", "--version" -> false;
      default -> true;
    };
  }
}
