package org.swim2d.optimize.run;

import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.swim2d.control.base.InputException;
import org.swim2d.search.GenerationStats;
import org.swim2d.search.RestartResult;
import org.swim2d.search.RestartState;
import org.swim2d.search.ResumePoint;

/**
 * The history.csv rows a resume keeps, and the check that they are the rows the run wrote: a resume continues
 * from them, so rows changed on the disk would give another result than the uninterrupted run.
 */
public final class ResumedHistory {
  private ResumedHistory() {}

  /** The rows a resume keeps: all rows of completed restarts, the others' up to their checkpoint's generation. */
  static List<GenerationStats> kept(List<GenerationStats> history, ResumePoint resume) {
    Map<Integer, Long> upTo = new TreeMap<>();
    resume.completed().forEach(r -> upTo.put(r.restart(), Long.MAX_VALUE));
    resume.interrupted().forEach(s -> upTo.put(s.restart(), s.engine().iteration()));
    return history.stream().filter(g -> g.generation() <= upTo.getOrDefault(g.restart(), -1L)).toList();
  }

  /**
   * Refuses to resume from a history.csv whose kept rows are not those the run wrote: the completed restarts'
   * rows must have the sum run.json recorded, and an interrupted restart's rows up to its checkpoint the sum its
   * state file holds (either check is skipped for a file written before the sums were kept).
   *
   * @param historySums each interrupted restart's sum from its state file (null or absent: not checked)
   * @throws InputException naming history.csv and what to do
   */
  public static void check(Path folder, List<GenerationStats> history, ResumePoint resume,
      Map<Integer, String> historySums) {
    List<GenerationStats> kept = sorted(kept(history, resume));
    Path file = folder.resolve(RunDirectory.HISTORY);
    String recorded = RunJson.historyDigest(folder);
    if (recorded != null && !resume.completed().isEmpty()) {
      Map<Integer, String> sums = new TreeMap<>();
      for (RestartResult r : resume.completed()) {
        sums.put(r.restart(), Digests.rows(kept.stream().filter(g -> g.restart() == r.restart()).toList()));
      }
      if (!Digests.completed(sums).equals(recorded)) {
        throw new InputException(file + ": damaged: the rows of the completed restarts are not "
            + "those run.json recorded, so the run cannot be resumed to the same result (start a new run)");
      }
    }
    for (RestartState s : resume.interrupted()) {
      String sum = historySums.get(s.restart());
      List<GenerationStats> mine = kept.stream().filter(g -> g.restart() == s.restart()).toList();
      if (sum != null && !sum.equals(Digests.rows(mine))) {
        throw new InputException(file + ": damaged: the rows of restart " + s.restart()
            + " are not those its checkpoint came after: remove " + folder.resolve(RunDirectory.STATE)
            .resolve("restart-" + s.restart() + ".*.json") + " and --resume again to run it from its seed to the "
            + "same result (completed restarts are kept)");
      }
    }
  }

  /** The rows by restart, then generation: history.csv's order. */
  static List<GenerationStats> sorted(List<GenerationStats> rows) {
    return rows.stream()
        .sorted(Comparator.comparingInt(GenerationStats::restart).thenComparingInt(GenerationStats::generation))
        .toList();
  }
}
