package org.swim2d.optimize.run;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.swim2d.control.measure.RequirementResult;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.physics.WorldSettings;
import org.swim2d.search.Evaluation;
import org.swim2d.search.Problem;

/**
 * The search for requirements cannot win by numerics (docs/optimizer.md, "The step check"): a candidate that meets
 * every requirement at the run's physics step is evaluated again at half that step (twice the sub-steps, the same
 * control rate), and what the search is told is the worse of the two, constraint by constraint and for the objective.
 * A stroke that holds only thanks to the coarse step is then infeasible, so the incumbent, and the stroke the run
 * returns, meets its requirements at both steps. Each candidate's told value depends on its vector alone, so the
 * search stays deterministic for any thread count and a resumed run tells the same values; a candidate that does not
 * meet them at the run's step costs no second episode.
 *
 * @param nominal the run's evaluator
 * @param finer the same at half the physics step; null if the world cannot be halved (sub-steps or physics rate at
 *     their limits), when the check is off
 */
record StepCheck(Evaluator nominal, Evaluator finer) implements Problem {

  /** The check of {@code nominal}'s runs: the same character, experiment and fluid at half the physics step. */
  public static StepCheck of(Evaluator nominal) {
    WorldSettings w = nominal.settings().world();
    int doubled = 2 * w.substeps();
    boolean halvable = doubled <= WorldSettings.MAX_SUBSTEPS && w.hz() * doubled <= WorldSettings.MAX_PHYSICS_HZ;
    return new StepCheck(nominal, halvable ? new Evaluator(nominal.character(), nominal.experiment(),
        nominal.settings().withWorld(w.withSubsteps(doubled))) : null);
  }

  /** The world the check runs in, or null if it is off. */
  public WorldSettings finerWorld() {
    return finer == null ? null : finer.settings().world();
  }

  @Override
  public Evaluation evaluate(double[] x) {
    Evaluation a = nominal.evaluation(x);
    return checks(a) ? worse(a, finer.evaluation(x)) : a;
  }

  /** Whether the search also evaluates at half the step a candidate whose evaluation at the run's step is {@code a}. */
  private boolean checks(Evaluation a) {
    return finer != null && a.feasible() && !a.nonFinite();
  }

  /** The episode of {@code x} at half the step, or null if the check is off. */
  public EpisodeResult finerEpisode(double[] x) {
    return finer == null ? null : finer.evaluate(x);
  }

  /**
   * What {@link #evaluate} tells the search of a stroke, from its episodes already run: {@code atStep} at the run's
   * step and {@code atHalf} at half of it (null if the check is off). A replay of the winner compares this, not
   * the episode at the run's step alone, with what the search saw.
   */
  public Evaluation told(EpisodeResult atStep, EpisodeResult atHalf) {
    Evaluation a = Evaluator.evaluationOf(atStep);
    return atHalf != null && checks(a) ? worse(a, Evaluator.evaluationOf(atHalf)) : a;
  }

  /**
   * Constraint by constraint and for the objective, the larger (worse) value of the two (NaN if either is); a
   * blow-up at the finer step keeps its cause.
   */
  static Evaluation worse(Evaluation a, Evaluation b) {
    List<Double> ga = a.constraints();
    List<Double> gb = b.constraints();
    double[] g = new double[ga.size()];
    for (int i = 0; i < g.length; i++) {
      g[i] = Math.max(ga.get(i), gb.get(i));
    }
    Evaluation w = Evaluation.of(Math.max(a.value(), b.value()), g);
    return w.nonFinite() ? w.because(b.cause() != null ? b.cause() : a.cause()) : w;
  }

  /**
   * What run.json records of the check of the run's winner {@code x}: the finer world (control rate, sub-steps,
   * physics rate), whether every requirement holds there, each requirement's value and whether it holds, and the
   * objective; {@code {"checked": false}} when the check is off.
   */
  public Map<String, Object> record(double[] x) {
    return record(finerEpisode(x));
  }

  /** {@link #record(double[])} from the winner's episode at half the step ({@link #finerEpisode}; null: off). */
  public Map<String, Object> record(EpisodeResult r) {
    Map<String, Object> m = new LinkedHashMap<>();
    if (finer == null) {
      m.put("checked", false);
      return m;
    }
    WorldSettings w = finerWorld();
    m.put("checked", true);
    m.put("hz", w.hz());
    m.put("substeps", w.substeps());
    m.put("integration", w.integration().key());
    m.put("drive", w.drive().key());
    m.put("physicsHz", w.physicsHz());
    m.put("holds", r.success());
    Map<String, Object> req = new LinkedHashMap<>();
    for (RequirementResult q : r.goals().requirements()) {
      Map<String, Object> one = new LinkedHashMap<>();
      one.put("value", finiteOrNull(q.value()));
      one.put("holds", q.holds());
      req.put(q.name(), one);
    }
    m.put("requirements", req);
    m.put("objective", r.goals().objective() == null ? null : finiteOrNull(r.goals().objectiveValue()));
    m.put("blown_up", r.blownUp());
    return m;
  }

  private static Object finiteOrNull(double v) {
    return Double.isFinite(v) ? v : null;
  }
}
