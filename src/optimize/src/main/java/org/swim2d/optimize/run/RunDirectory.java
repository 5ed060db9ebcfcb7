package org.swim2d.optimize.run;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.util.List;
import java.util.Map;
import org.swim2d.control.InputException;
import org.swim2d.control.ParameterLayout;
import org.swim2d.optimize.io.AtomicFiles;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.search.GenerationStats;
import org.swim2d.optimize.search.RestartResult;

/**
 * One optimization's output folder:
 *
 * <ul>
 *   <li>{@code params.csv}: the best vector ({@link ParameterFile}); nothing in it varies between identical
 *       runs;
 *   <li>{@code history.csv}: one row per restart and generation ({@link HistoryCsv});
 *   <li>{@code run.json}: {@link RunInfo}, including every restart's result so {@code --resume} can skip the
 *       completed ones;
 *   <li>{@code convergence.png}: {@link ConvergencePlot}.
 * </ul>
 *
 * Every file is written atomically, so the folder can be rewritten as a checkpoint after each restart and a
 * run killed at any moment leaves complete files behind.
 */
public final class RunDirectory {
  public static final String PARAMS = "params.csv";
  public static final String HISTORY = "history.csv";
  public static final String RUN_JSON = "run.json";
  public static final String PLOT = "convergence.png";

  private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("uuuuMMdd-HHmmss");
  private static final ObjectMapper JSON = new ObjectMapper()
      .enable(SerializationFeature.INDENT_OUTPUT)
      .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES); // later versions may add fields

  private final Path folder;

  private RunDirectory(Path folder) {
    this.folder = folder;
  }

  /**
   * {@code <runsRoot>/<character>[_<experiment>]-<yyyyMMdd-HHmmss>}, with {@code -2}, {@code -3}... added if
   * that folder exists already (two runs started in the same second).
   */
  public static Path defaultFolder(Path runsRoot, String character, String experiment, ZonedDateTime time) {
    String id = safe(character) + (experiment == null || experiment.isEmpty() ? "" : "_" + safe(experiment));
    String base = id + "-" + STAMP.format(time);
    Path candidate = runsRoot.resolve(base);
    for (int k = 2; Files.exists(candidate); k++) {
      candidate = runsRoot.resolve(base + "-" + k);
    }
    return candidate;
  }

  /** Uses {@code folder} as the run folder, creating it (and its parents) if missing. */
  public static RunDirectory create(Path folder) {
    if (Files.exists(folder) && !Files.isDirectory(folder)) {
      throw new InputException(folder + ": exists and is not a folder");
    }
    try {
      Files.createDirectories(folder);
    } catch (IOException e) {
      throw new InputException(folder + ": cannot create the run folder (" + e.getMessage() + ")");
    }
    return new RunDirectory(folder);
  }

  public Path folder() {
    return folder;
  }

  public Path file(String name) {
    return folder.resolve(name);
  }

  /** params.csv with the best vector and its character, experiment and cost. */
  public void writeParams(ParameterLayout layout, double[] best, Map<String, String> metadata) {
    ParameterFile.write(file(PARAMS), layout, best, metadata);
  }

  public void writeHistory(List<GenerationStats> rows) {
    HistoryCsv.write(file(HISTORY), rows);
  }

  public void writeRunInfo(RunInfo info) {
    try {
      AtomicFiles.writeBytes(file(RUN_JSON), JSON.writeValueAsBytes(info));
    } catch (JsonProcessingException e) {
      throw new UncheckedIOException(e);
    }
  }

  public void writePlot(List<GenerationStats> rows, String title) {
    AtomicFiles.writeBytes(file(PLOT), ConvergencePlot.png(rows, title));
  }

  /** run.json of an earlier run; an {@link InputException} if it is missing or not a run record. */
  public static RunInfo readRunInfo(Path folder) {
    Path file = folder.resolve(RUN_JSON);
    try {
      RunInfo info = JSON.readValue(Files.readAllBytes(file), RunInfo.class);
      if (info == null || !RunInfo.FORMAT.equals(info.format())) {
        throw new InputException(file + ": not a swim2d run record (format " + RunInfo.FORMAT + ")");
      }
      return info;
    } catch (NoSuchFileException e) {
      throw new InputException(file + ": file not found (is " + folder + " a run folder?)");
    } catch (IOException | IllegalArgumentException e) {
      throw new InputException(file + ": cannot read the run record (" + firstLine(e.getMessage()) + ")");
    }
  }

  /** The restarts an earlier run completed, for {@code --resume}: interrupted ones are run again. */
  public static List<RestartResult> readCompletedRestarts(Path folder) {
    return readRunInfo(folder).outcome().completedRestarts();
  }

  /** history.csv of an earlier run. */
  public static List<GenerationStats> readHistory(Path folder) {
    return HistoryCsv.read(folder.resolve(HISTORY));
  }

  /** run.json as text, for tests and for printing. */
  static String toJson(RunInfo info) {
    try {
      return JSON.writeValueAsString(info);
    } catch (JsonProcessingException e) {
      throw new UncheckedIOException(e);
    }
  }

  private static String safe(String name) {
    return name.replaceAll("[^A-Za-z0-9._-]", "_");
  }

  private static String firstLine(String message) {
    if (message == null) {
      return "malformed";
    }
    int nl = message.indexOf('\n');
    return nl < 0 ? message : message.substring(0, nl);
  }
}
