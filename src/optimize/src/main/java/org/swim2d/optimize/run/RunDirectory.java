package org.swim2d.optimize.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Messages;
import org.swim2d.control.base.ParameterLayout;
import org.swim2d.optimize.io.AtomicFiles;
import org.swim2d.optimize.io.FolderLock;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.search.GenerationStats;
import org.swim2d.search.SearchSettings;

/**
 * One optimization's output folder: where its files are, who may write them (the folder's lock; a new run only
 * in a folder that holds nothing of the user's), and its plain files:
 *
 * <ul>
 *   <li>{@code params.csv}: the best vector ({@link ParameterFile}); nothing in it varies between identical
 *       runs;
 *   <li>{@code history.csv}: one row per restart and generation ({@link HistoryCsv}), appended as the run goes;
 *   <li>{@code run.json}: {@link RunInfo}, written and read by {@link RunJson}: when the run starts (status
 *       running), after each completed restart, and at the end; it holds every restart's result so
 *       {@code --resume} can skip the completed ones;
 *   <li>{@code state/restart-K.0.json} and {@code .1.json}: the checkpoints of the restarts that run
 *       ({@link CheckpointSlots}), from which {@code --resume} continues;
 *   <li>{@code convergence.png}: {@link ConvergencePlot}.
 * </ul>
 *
 * Every file is replaced atomically (written beside, then renamed), so a run killed at any moment leaves
 * complete files behind: the run folder is always a checkpoint.
 */
public final class RunDirectory {
  public static final String PARAMS = "params.csv";
  public static final String HISTORY = "history.csv";
  public static final String RUN_JSON = "run.json";
  public static final String PLOT = "convergence.png";
  public static final String STATE = "state";
  /** Held while a process writes the folder; the operating system releases it when the process ends, however. */
  public static final String LOCK = ".lock";

  private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("uuuuMMdd-HHmmss");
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

  /** The files a run writes in its folder, each replaced whole ({@link AtomicFiles}). */
  public static final List<String> FILES = List.of(PARAMS, HISTORY, RUN_JSON, PLOT);

  /**
   * Refuses {@code folder} as the folder of a new run unless it is missing or holds nothing but what this program
   * leaves in a folder it has not started a run in yet (the lock, the temporary file of a first write a kill cut
   * off, and the files named in {@code tolerated}, which a run never writes): a run folder is created empty, so
   * no file of the user's is ever replaced.
   *
   * @throws InputException naming the folder and its first foreign files
   */
  public static void checkFresh(Path folder, Collection<String> tolerated) {
    if (!Files.exists(folder)) {
      return;
    }
    if (!Files.isDirectory(folder)) {
      throw new InputException(folder + ": exists and is not a folder");
    }
    if (Files.exists(folder.resolve(RUN_JSON))) {
      throw new InputException(folder + " already holds a run (run.json); continue it with --resume " + folder
          + ", or choose another --out");
    }
    List<String> foreign = new java.util.ArrayList<>();
    try (var entries = Files.list(folder)) {
      for (Path p : entries.sorted().toList()) {
        String name = p.getFileName().toString();
        boolean ours = name.equals(LOCK) || tolerated.contains(name)
            || java.util.stream.Stream.concat(FILES.stream(), tolerated.stream())
                .anyMatch(t -> AtomicFiles.isLeftover(name, t));
        if (!ours) {
          foreign.add(name + (Files.isDirectory(p) ? "/" : ""));
        }
      }
    } catch (IOException e) {
      throw new InputException(folder + ": cannot list (" + e.getMessage() + ")");
    }
    if (!foreign.isEmpty()) {
      String names = String.join(", ", foreign.subList(0, Math.min(3, foreign.size()))
          .stream().map(Messages::value).toList()) + (foreign.size() > 3 ? " and " + (foreign.size() - 3) + " more" : "");
      throw new InputException(folder + ": holds files this program did not write (" + names + "); a run folder is "
          + "created empty, so nothing of yours is replaced: choose another --out, or move them away");
    }
  }

  /**
   * Removes the temporary files that writes to this folder's files ({@link #FILES} and {@code more}) left when a
   * kill stopped them before their rename. Only while holding the folder's {@link #lock}.
   */
  public void removeLeftovers(Collection<String> more) {
    List<String> all = new java.util.ArrayList<>(FILES);
    all.addAll(more);
    AtomicFiles.removeLeftovers(folder, all);
  }

  /**
   * Removes from {@code folder} the temporary files that writes to {@code names} left when a kill stopped them
   * before their rename. Only while holding what guards those files (the folder's or a task's lock).
   */
  public static void removeLeftoversOf(Path folder, Collection<String> names) {
    AtomicFiles.removeLeftovers(folder, names);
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

  /**
   * Takes the folder for this process: an exclusive lock on {@value #LOCK}, so two processes (a run and a
   * {@code --resume} of it, or two tasks of a sweep given the same folder) never write one folder at once. The
   * lock goes with the process, also when it is killed.
   *
   * @throws InputException if another process holds it
   */
  public Lock lock() {
    try {
      return new Lock(FolderLock.tryTake(file(LOCK)).orElseThrow(() -> new InputException(folder + ": another "
          + "swim-optimize is writing this run folder (wait for it, or stop it and --resume)")));
    } catch (IOException e) {
      throw new InputException(folder + ": cannot lock the run folder (" + e.getMessage() + ")");
    }
  }

  /** Whether a process holds this folder's lock (writes it now); asked without writing anything. */
  public static boolean isLocked(Path folder) {
    return FolderLock.isHeld(folder.resolve(LOCK));
  }

  /** The folder's lock, released by {@link #close()} or with the process. */
  public static final class Lock implements AutoCloseable {
    private final FolderLock lock;

    private Lock(FolderLock lock) {
      this.lock = lock;
    }

    @Override
    public void close() {
      lock.close();
    }
  }

  /** params.csv with the best vector and its character, experiment and cost. */
  public void writeParams(ParameterLayout layout, double[] best, Map<String, String> metadata) {
    ParameterFile.write(file(PARAMS), layout, best, metadata);
  }

  public void writeHistory(List<GenerationStats> rows) {
    writeHistory(rows, false);
  }

  /** history.csv of {@code rows}, with the violation column if {@code constrained} ({@link HistoryCsv}). */
  public void writeHistory(List<GenerationStats> rows, boolean constrained) {
    HistoryCsv.write(file(HISTORY), rows, constrained);
  }

  /**
   * history.csv holding {@code rows} (by restart, then generation), open for appending the next ones. Replaced
   * atomically but not forced to the disk: the rows appended next are not either.
   */
  public HistoryLog openHistory(List<GenerationStats> rows) {
    return openHistory(rows, false);
  }

  /** {@link #openHistory(List)}, with the violation column if {@code constrained}. */
  public HistoryLog openHistory(List<GenerationStats> rows, boolean constrained) {
    AtomicFiles.replaceBytes(file(HISTORY), HistoryCsv.text(rows, constrained)
        .getBytes(java.nio.charset.StandardCharsets.UTF_8));
    return new HistoryLog(file(HISTORY), constrained);
  }

  public void writePlot(List<GenerationStats> rows, String title) {
    AtomicFiles.writeBytes(file(PLOT), ConvergencePlot.png(rows, title));
  }

  /** history.csv of an earlier run. */
  public static List<GenerationStats> readHistory(Path folder) {
    return HistoryCsv.read(folder.resolve(HISTORY), Long.MAX_VALUE / HistoryCsv.ROW_BYTES - 1);
  }

  /** history.csv of an earlier run of {@code settings}, which has at most one row per restart and generation. */
  public static List<GenerationStats> readHistory(Path folder, SearchSettings settings) {
    return HistoryCsv.read(folder.resolve(HISTORY), (long) settings.restarts() * (settings.iterations() + 1L));
  }

  private static String safe(String name) {
    return name.replaceAll("[^A-Za-z0-9._-]", "_");
  }
}
