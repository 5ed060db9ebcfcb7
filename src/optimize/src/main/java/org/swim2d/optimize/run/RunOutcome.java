package org.swim2d.optimize.run;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.swim2d.optimize.search.RestartResult;
import org.swim2d.optimize.search.SearchResult;

/**
 * What a run found, as run.json records it.
 *
 * @param bestCost the winner's cost; null if the run was cancelled before any evaluation
 * @param bestRestart the winner's restart index; null likewise
 * @param bestTerms the winner's cost split into terms (speed, displacement, energy, orientation), as given
 * @param evaluations objective calls over all restarts
 * @param penalisedEvaluations calls whose cost was NaN or infinite and became the penalty
 * @param interrupted whether the run was cancelled before every restart completed
 * @param restarts every restart's result; those with {@code stop != INTERRUPTED} are kept by {@code --resume}
 */
public record RunOutcome(
    Double bestCost, Integer bestRestart, Map<String, Double> bestTerms, long evaluations,
    long penalisedEvaluations, boolean interrupted, List<RestartResult> restarts) {
  public RunOutcome {
    bestTerms = Collections.unmodifiableMap(new LinkedHashMap<>(bestTerms == null ? Map.of() : bestTerms));
    restarts = List.copyOf(restarts);
  }

  public static RunOutcome of(SearchResult result, Map<String, Double> bestTerms) {
    var best = result.best();
    return new RunOutcome(best.map(RestartResult::bestCost).orElse(null),
        best.map(RestartResult::restart).orElse(null), bestTerms, result.evaluations(), result.penalised(),
        result.interrupted(), result.restarts());
  }

  /** The restarts that ran to their end. */
  public List<RestartResult> completedRestarts() {
    return restarts.stream().filter(RestartResult::completed).toList();
  }
}
