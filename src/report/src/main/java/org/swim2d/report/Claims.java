package org.swim2d.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.swim2d.optimize.sweep.Quartiles;

/**
 * The paper's claims checked against the runs, each stated with its numbers; a claim without its runs is
 * reported as not checked, never as met.
 */
final class Claims {
  /**
   * One checked claim.
   *
   * @param claim what is claimed
   * @param met true if the runs meet it, null if it could not be checked
   * @param evidence the measured numbers
   */
  public record Claim(String claim, Boolean met, String evidence) {
    public String verdict() {
      return met == null ? "not checked" : met ? "**holds**" : "**fails**";
    }
  }

  private final Map<String, RunGroup> groups;
  private final OriginalFacts facts;

  public Claims(Map<String, RunGroup> groups, OriginalFacts facts) {
    this.groups = groups;
    this.facts = facts;
  }

  /** Every claim of the reproduction, in the paper's order. */
  public List<Claim> all() {
    List<Claim> c = new ArrayList<>();
    c.add(tadpoleGoal());
    for (int k = 1; k <= 3; k++) {
      c.add(paddleSpeed(k));
    }
    c.add(torqueControl());
    c.add(shoulderPhase(""));
    c.add(shoulderPhase("reaction-torque"));
    return c;
  }

  /** Paper 7.2: after 50 iterations the tadpole ends within 0.01 m of 5 m in at least 4 of 5 seeds. */
  public Claim tadpoleGoal() {
    String claim = "tadpole after 50 iterations (highIters) ends within 0.01 m of the 5 m goal in >= 4 of 5 seeds";
    Optional<RunGroup> g = group("tadpole_highIters");
    if (g.isEmpty()) {
      return new Claim(claim, null, "no runs");
    }
    int hits = 0;
    StringBuilder xs = new StringBuilder();
    for (SeedRun r : g.get().runs()) {
      double x = r.evaluation().finalX();
      if (Math.abs(x - 5) <= 0.01) {
        hits++;
      }
      xs.append(xs.length() == 0 ? "" : ", ").append(String.format(java.util.Locale.ROOT, "%.4f", x));
    }
    int n = g.get().runs().size();
    return new Claim(claim, hits >= 4, hits + " of " + n + " seeds (final x " + xs + " m; mean speed "
        + g.get().summary(Evaluation::meanSpeed).text() + " m/s)");
  }

  /**
   * The reproduction's claim: the median best cost of paddle speedK over seeds 1..30 is at most the original
   * program's over the same seeds (docs/original.md section 14; its five time-seeded runs of section 13.2 were a
   * small sample). With the same engine and seed both programs sample the same first candidates.
   */
  public Claim paddleSpeed(int k) {
    double[] original = facts.paddleSeeds(k);
    Quartiles o = Quartiles.of(original);
    String claim = "paddle speed" + k + ": median best cost over seeds 1..30 at most the original's over the same "
        + "seeds (" + Numbers.format(o.median()) + ")";
    Optional<RunGroup> g = group("paddle_speed" + k);
    if (g.isEmpty()) {
      return new Claim(claim, null, "no runs");
    }
    double[] ours = costs(g.get());
    Quartiles q = Quartiles.of(ours);
    int lower = 0;
    int paired = 0;
    for (SeedRun r : g.get().runs()) {
      if (r.seed() >= 1 && r.seed() <= original.length) {
        paired++;
        lower += r.evaluation().cost() < original[r.seed() - 1] ? 1 : 0;
      }
    }
    double diff = (q.median() - o.median()) / o.median() * 100;
    StringBuilder ev = new StringBuilder("median " + quartiles(q) + " over seeds " + ConvergenceChart.seedList(g.get())
        + ", " + signed(diff) + " % against the original's " + quartiles(o) + "; lower than the original's same "
        + "seed on " + lower + " of " + paired);
    group("paddle_speed" + k + ".strategy-commons").ifPresent(c -> ev.append("; Commons Math: ")
        .append(quartiles(Quartiles.of(costs(c)))));
    ev.append("; mean speed ").append(g.get().summary(Evaluation::meanSpeed).text()).append(" m/s");
    return new Claim(claim, q.median() <= o.median(), ev.toString());
  }

  static double[] costs(RunGroup g) {
    return g.runs().stream().mapToDouble(r -> r.evaluation().cost()).toArray();
  }

  /** "median (Q1 / Q3, min to max)". */
  static String quartiles(Quartiles q) {
    return Numbers.format(q.median()) + " (quartiles " + Numbers.format(q.q1()) + " / " + Numbers.format(q.q3())
        + ", " + Numbers.format(q.min()) + " to " + Numbers.format(q.max()) + ")";
  }

  /** Paper 4: direct torque control "did not scale" to the tadpole; reference trajectories did. */
  public Claim torqueControl() {
    String claim = "tadpole: direct torque motors (Gaussian, sine) do worse than PD-tracked sine trajectories "
        + "(same 300 iterations, same goal)";
    Optional<RunGroup> pd = group("tadpole_default");
    Optional<RunGroup> gauss = group("tadpoleGaussMotor_default");
    Optional<RunGroup> sine = group("tadpoleSineMotor_default");
    if (pd.isEmpty() || gauss.isEmpty() || sine.isEmpty()) {
      return new Claim(claim, null, "missing runs");
    }
    double p = pd.get().summary(Evaluation::cost).median();
    double gm = gauss.get().summary(Evaluation::cost).median();
    double sm = sine.get().summary(Evaluation::cost).median();
    String ev = "median cost (= |5 m - x|): trajectories " + pd.get().summary(Evaluation::cost).text()
        + ", Gaussian motors " + gauss.get().summary(Evaluation::cost).text() + ", sine motors "
        + sine.get().summary(Evaluation::cost).text() + "; final x: " + pd.get().summary(Evaluation::finalX).text()
        + " / " + gauss.get().summary(Evaluation::finalX).text() + " / "
        + sine.get().summary(Evaluation::finalX).text() + " m";
    return new Claim(claim, gm > p && sm > p, ev);
  }

  /**
   * Paper 7.3: the shoulder-locked phase helps prevent loop-de-loop motions. Measured by the largest root angle
   * deviation over the episode (a loop is 2 pi) and the orientation cost, shoulder phase against time phase.
   */
  public Claim shoulderPhase(String legacy) {
    String suffix = legacy.isEmpty() ? "" : ".legacy-" + legacy;
    String claim = "human: shoulder phase rolls less than time phase (median largest root angle deviation)"
        + (legacy.isEmpty() ? ", corrected" : ", with --legacy " + legacy);
    Optional<RunGroup> sh = group("humanFlyRefTraj_default" + suffix);
    Optional<RunGroup> tp = group("humanFlyTimePhase_default" + suffix);
    if (sh.isEmpty() || tp.isEmpty()) {
      return new Claim(claim, null, "missing runs");
    }
    Summary a = sh.get().summary(Evaluation::maxAngleDeviation);
    Summary b = tp.get().summary(Evaluation::maxAngleDeviation);
    String ev = "largest root angle deviation, rad: shoulder phase " + a.text() + ", time phase " + b.text()
        + "; cost: " + sh.get().summary(Evaluation::cost).text() + " / " + tp.get().summary(Evaluation::cost).text()
        + "; mean speed: " + sh.get().summary(Evaluation::meanSpeed).text() + " / "
        + tp.get().summary(Evaluation::meanSpeed).text() + " m/s";
    return new Claim(claim, a.median() < b.median(), ev);
  }

  private Optional<RunGroup> group(String key) {
    return Optional.ofNullable(groups.get(key));
  }

  static String signed(double v) {
    return (v >= 0 ? "+" : "") + Numbers.format(v);
  }
}
