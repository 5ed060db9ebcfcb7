package org.swim2d.optimize.run;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import org.swim2d.search.SearchResult;
import org.swim2d.search.SearchSettings;

/**
 * The content of run.json: everything needed to reproduce a run (subject, settings with the seed, versions)
 * and what it found and cost. Written and read by {@link RunJson}.
 *
 * @param format {@value #FORMAT}, bumped if the layout changes
 * @param subject what was optimized
 * @param settings the search settings, seed included
 * @param outcome best cost and terms, evaluation counts, interrupted, every restart (for resume)
 * @param times start and end, wall and CPU seconds
 * @param versions project, library and JVM versions
 */
public record RunInfo(
    String format, RunSubject subject, SearchSettings settings, RunOutcome outcome, RunTimes times,
    Map<String, String> versions) {
  public static final String FORMAT = "swim2d-run/2";
  /** Run folders before checkpoints: still read (a Commons run resumes by restarts). */
  public static final String FORMAT_1 = "swim2d-run/1";
  /**
   * The most bytes a run.json has: 10^4 restarts (the most --restarts gives), each with its best vector and stop
   * conditions, stay far below it.
   */
  public static final long MAX_BYTES = 256 * org.swim2d.control.base.InputFiles.MIB;

  public RunInfo {
    Objects.requireNonNull(subject, "subject");
    Objects.requireNonNull(settings, "settings");
    Objects.requireNonNull(outcome, "outcome");
    Objects.requireNonNull(times, "times");
    versions = Collections.unmodifiableMap(new LinkedHashMap<>(versions));
  }

  /** A run's record with this build's versions. */
  public static RunInfo of(RunSubject subject, SearchSettings settings, SearchResult result,
      Map<String, Double> bestTerms, RunTimes times) {
    return of(subject, settings, RunOutcome.of(result, bestTerms), times);
  }

  public static RunInfo of(RunSubject subject, SearchSettings settings, RunOutcome outcome, RunTimes times) {
    return new RunInfo(FORMAT, subject, settings, outcome, times, Versions.all());
  }
}
