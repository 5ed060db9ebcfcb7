package org.swim2d.optimize.launch;

import java.nio.file.Path;
import java.util.List;
import org.swim2d.control.base.InputException;
import org.swim2d.optimize.setting.Setting;
import org.swim2d.optimize.setting.SettingValues;
import org.swim2d.search.SearchSettings;

/**
 * What one call of the optimizer is asked to run, without the command line that usually makes it: the characters
 * and experiments ({@code targets}, the optimize command's words: {@code tadpole}, {@code paddle speed1 speed2
 * tadpole highIters}), the rows of the settings table given over the experiments' own ({@code given}: search and
 * episode rows), the wall-time budget, the worker threads, the run folder and whether to show progress; or, with
 * {@code resume}, the run folder to continue, whose run.json gives everything but the threads and the progress.
 *
 * @param targets the characters and experiments, read by {@link Targets}; empty with {@code resume}
 * @param given the settings given (an unmodifiable copy is kept)
 * @param maxSeconds the wall-time budget of the whole search, or null for none
 * @param threads worker threads, or null for every core (checked when the run is planned)
 * @param out the run folder (with several pairs, their parent), or null for runs/&lt;name&gt;-&lt;time&gt;/
 * @param resume the run folder to continue, or null for a new run
 * @param quiet no progress display, only the results
 */
public record OptimizationRequest(List<String> targets, SettingValues given, Double maxSeconds, Integer threads,
    Path out, Path resume, boolean quiet) {
  /** Most worker threads {@code --threads} takes. */
  public static final int MAX_THREADS = 1024;

  public OptimizationRequest {
    targets = List.copyOf(targets);
    given = SettingValues.copyOf(given);
    if (resume != null && (!targets.isEmpty() || given.any(Setting.Group.SEARCH) || maxSeconds != null
        || out != null || given.any(Setting.Group.EPISODE))) {
      throw new InputException("--resume takes every setting from DIR/run.json; only --threads and --quiet may "
          + "be given with it");
    }
  }

  /** A new run of {@code targets} with the settings {@code given}, into the default folders, on every core. */
  public static OptimizationRequest of(List<String> targets, SettingValues given) {
    return new OptimizationRequest(targets, given, null, null, null, null, false);
  }

  /** The worker threads, checked, or every core. */
  public int threadCount() {
    return threads == null ? SearchSettings.defaultThreads() : range("--threads", threads, 1, MAX_THREADS);
  }

  /** {@code v}, or bad input naming {@code option} if it is outside [min, max]. */
  public static int range(String option, int v, int min, int max) {
    if (v < min || v > max) {
      throw new InputException(option + " must be in [" + min + ", " + max + "], was " + v);
    }
    return v;
  }
}
