package org.swim2d.optimize.cost;

import org.jbox2d.dynamics.Body;
import org.swim2d.control.Angles;
import org.swim2d.control.Episode;
import org.swim2d.control.Legacy;
import org.swim2d.control.StepObserver;
import org.swim2d.control.Swimmer;
import org.swim2d.control.spec.ExperimentSpec;

/**
 * Paper eq. 9 as the original sums it (docs/original.md section 6): after every world step
 *
 * <ul>
 *   <li>speed: {@code w1 |v_x - v_goal|} of the root body (a sum over steps, not a time integral);
 *   <li>energy: {@code w3 sum_j |tau_j|} (correction 8; legacy {@code energy-sum}: the original's
 *       |sum of signed PD torques| + sum of |motor torques|);
 *   <li>orientation: {@code w4 d} when {@code d > threshold} (0.1 pi), {@code d = |wrap(theta - theta_0)|}
 *       (correction 7; legacy {@code orientation-wrap}: the sign-keeping remainder, d in [0, 2 pi));
 * </ul>
 *
 * and once at the end, displacement: {@code w2 |x_goal - (x - x_0)|}. Beyond the paper, an experiment may add
 *
 * <ul>
 *   <li>depth: {@code w5 max(0, depth - threshold)} per step, depth = surface height - root y (keeps a swimmer at
 *       the surface);
 *   <li>a settling time: the per-step terms count only steps that end after it (the displacement still counts
 *       from the start).
 * </ul>
 *
 * An optimized body whose total is held by a penalty adds that penalty once, as the {@code body} term
 * ({@link org.swim2d.control.spec.BodyPlan#penalty()}).
 *
 * <p>One instance observes one episode.
 */
public final class CostFunction implements StepObserver {
  private final ExperimentSpec experiment;
  private boolean legacyEnergy;
  private boolean legacyOrientation;
  private boolean started;
  private double speed;
  private double energy;
  private double orientation;
  private double depth;

  private final int swimmer;

  /** The cost of the episode's first (for the optimizer, only) character. */
  public CostFunction(ExperimentSpec experiment) {
    this(experiment, 0);
  }

  /** The cost of the {@code swimmer}-th character of a scene (the GUI's multi-character scenes). */
  public CostFunction(ExperimentSpec experiment, int swimmer) {
    this.experiment = experiment;
    this.swimmer = swimmer;
  }

  @Override
  public void afterStep(Episode e) {
    if (!started) {
      legacyEnergy = e.settings().legacy(Legacy.ENERGY_SUM);
      legacyOrientation = e.settings().legacy(Legacy.ORIENTATION_WRAP);
      started = true;
    }
    if (e.time() <= experiment.settleSeconds() + 1e-9) {
      return;
    }
    Swimmer s = e.swimmer(swimmer);
    Body root = s.root();
    if (experiment.depthWeight() != 0) {
      double below = e.world().fluid().params().surfaceHeight() - root.getPosition().y;
      depth += experiment.depthWeight() * Math.max(0, below - experiment.depthThreshold());
    }
    speed += experiment.speedWeight() * Math.abs(root.getLinearVelocity().x - experiment.goalSpeed());
    energy += experiment.energyWeight() * (legacyEnergy ? s.legacyStepEnergy() : s.stepEnergy());
    double d = orientationDeviation(root.getAngle(), s.startAngle(), legacyOrientation);
    if (d > experiment.orientationThreshold()) {
      orientation += experiment.orientationWeight() * d;
    }
  }

  /** The root's deviation from its start angle as the orientation term counts it, rad. */
  public static double orientationDeviation(double angle, double start, boolean legacy) {
    return legacy ? Math.abs((angle % Angles.TWO_PI) - start) : Math.abs(Angles.wrap(angle - start));
  }

  /** The terms so far, with the displacement term for the episode's current root position. */
  public CostTerms terms(Episode e) {
    Swimmer s = e.swimmer(swimmer);
    double x = s.root().getPosition().x - s.startX();
    double disp = experiment.displacementWeight() * Math.abs(experiment.goalDisplacement() - x);
    return new CostTerms(speed, disp, energy, orientation, depth, s.plan().penalty());
  }

  public ExperimentSpec experiment() {
    return experiment;
  }
}
