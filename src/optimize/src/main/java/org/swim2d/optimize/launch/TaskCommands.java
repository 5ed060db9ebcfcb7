package org.swim2d.optimize.launch;

import java.io.PrintStream;
import java.util.function.Function;
import org.swim2d.optimize.run.RunMatch;
import org.swim2d.optimize.sweep.SweepTask;

/**
 * What running a sweep's tasks needs of the command line, which this package does not parse: swim-optimize in
 * this process ({@code entry}: a task's optimize words, then {@code evaluate --json} of its best vector), the run a
 * task's folder must hold ({@code expected}: planned from the task's words as they would run now) and the main
 * class of a child JVM that runs one task ({@code childMain}).
 */
public record TaskCommands(Entry entry, Function<SweepTask, RunMatch> expected, String childMain) {
  public TaskCommands {
    if (entry == null || expected == null || childMain == null || childMain.isBlank()) {
      throw new IllegalArgumentException("a task's commands need an entry, its expected run and a main class");
    }
  }

  /** A command line run with the given streams, to its exit status. */
  @FunctionalInterface
  public interface Entry {
    int execute(PrintStream out, PrintStream err, String... args);
  }
}
