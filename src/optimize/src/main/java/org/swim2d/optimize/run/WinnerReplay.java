package org.swim2d.optimize.run;

import java.util.LinkedHashMap;
import java.util.Map;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.search.Evaluation;

/**
 * The winner of a run replayed for its records: its episode at the run's step, its cost terms (run.json's
 * {@code outcome.terms}), its requirements with the step check's replay at half the step ({@code
 * outcome.bestGoals}, empty for an experiment of eq.-9 weights), and what the search was told of it (for
 * requirements the worse of the two steps, {@link StepCheck#told}: what a deterministic replay must give again).
 */
record WinnerReplay(EpisodeResult best, Map<String, Double> terms, Map<String, Object> goals, Evaluation told) {
  static WinnerReplay of(Evaluator evaluator, double[] x) {
    EpisodeResult best = evaluator.evaluate(x);
    if (best.goals().isEmpty()) {
      return new WinnerReplay(best, RunRecord.termsOf(best), Map.of(), Evaluator.evaluationOf(best));
    }
    Map<String, Object> goals = new LinkedHashMap<>(GoalsJson.map(best.goals(), best.blownUp()));
    StepCheck check = StepCheck.of(evaluator);
    EpisodeResult half = check.finerEpisode(x);
    goals.put("stepCheck", check.record(half));
    return new WinnerReplay(best, RunRecord.termsOf(best), goals, check.told(best, half));
  }
}
