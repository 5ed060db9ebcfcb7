package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Path;
import org.swim2d.optimize.run.EvaluationRecord;

/**
 * The numbers of one evaluation that the report uses: read from an eval.json ({@link EvaluationRecord}, the type
 * evaluate --json writes) or from a row of a collected sweep's results.csv; a missing statistic is NaN.
 *
 * @param cost the experiment's cost
 * @param meanSpeed mean forward speed of the root over the episode, m/s
 * @param finalX displacement of the root, m
 * @param energy sum over steps and joints of abs(tau), N·m
 * @param finalAngle root angle at the end, rad, not wrapped
 * @param maxAngleDeviation max abs(theta - theta_0) over the episode, unwrapped, rad
 * @param blownUp the simulation became non-finite
 */
record Evaluation(double cost, double meanSpeed, double finalX, double energy, double finalAngle,
    double maxAngleDeviation, boolean blownUp) {
  /** Reads an eval.json file (evaluate --json). */
  public static Evaluation read(Path file) throws IOException {
    return of(EvaluationRecord.read(file));
  }

  /** The report's numbers of an evaluation record. */
  public static Evaluation of(EvaluationRecord r) {
    return new Evaluation(r.cost(), r.meanSpeed(), r.finalX(), r.energy(), r.finalAngle(), r.maxAbsAngleDeviation(),
        r.blownUp());
  }
}
