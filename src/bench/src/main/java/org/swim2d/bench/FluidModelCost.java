package org.swim2d.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.swim2d.control.Episode;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.physics.FluidModel;

/**
 * The fluid models' cost: a case's episode steps in the paper's fluid and in the hydrodynamic model against bare
 * JBox2D stepping the same bodies and joints as many steps, interleaved in one warm JVM (each round one of each, in
 * rotating order), timing only the steps, the fluid's record of the last step off as in the optimizer's evaluations. Prints medians and the median over rounds of each round's ratio.
 *
 * <p>Usage: {@code FluidModelCost [seconds] [case...]}; output {@code COST case paper_ms hydro_ms bare_ms
 * paper/bare hydro/bare hydro/paper rounds}.
 */
public final class FluidModelCost {
  private static volatile double sink;

  private FluidModelCost() {}

  public static void main(String[] args) {
    double seconds = args.length > 0 ? Double.parseDouble(args[0]) : 8;
    List<BenchCase> cases = new ArrayList<>();
    for (int i = 1; i < args.length; i++) {
      cases.add(BenchCase.of(args[i]));
    }
    if (cases.isEmpty()) {
      cases.addAll(Arrays.asList(BenchCase.values()));
    }
    for (BenchCase c : cases) {
      measure(c, seconds);
    }
  }

  private static void measure(BenchCase c, double seconds) {
    BenchCase.Fixture f = c.load();
    int steps = f.steps();
    Evaluator paper = f.evaluator();
    Evaluator hydro = new Evaluator(f.spec(), f.experiment(),
        f.settings().withFluid(f.settings().fluid().withModel(FluidModel.HYDRODYNAMIC)));
    List<double[]> rounds = new ArrayList<>();
    long end = System.nanoTime() + (long) (seconds * 1e9);
    for (int round = 0; System.nanoTime() < end || rounds.size() < 5; round++) {
      double[] t = new double[3];
      for (int k = 0; k < 3; k++) {
        int v = (k + round) % 3;
        t[v] = v == 0 ? steps(paper, f.params(), steps) : v == 1 ? steps(hydro, f.params(), steps) : bare(f, steps);
      }
      if (round >= 3) { // the first rounds warm up
        rounds.add(t);
      }
    }
    double[] p = column(rounds, r -> r[0]);
    double[] h = column(rounds, r -> r[1]);
    double[] b = column(rounds, r -> r[2]);
    System.out.printf(Locale.ROOT, "COST\t%s\t%.4f\t%.4f\t%.4f\t%.3f\t%.3f\t%.3f\t%d%n", c.id, median(p), median(h),
        median(b), median(column(rounds, r -> r[0] / r[2])), median(column(rounds, r -> r[1] / r[2])),
        median(column(rounds, r -> r[1] / r[0])), rounds.size());
  }

  private static double steps(Evaluator e, double[] x, int steps) {
    Episode episode = e.newEpisode(x);
    episode.world().fluid().setRecording(false); // as the optimizer's evaluations run it
    long t0 = System.nanoTime();
    episode.run(steps);
    double ms = (System.nanoTime() - t0) / 1e6;
    if (episode.blownUp() || episode.steps() != steps) {
      throw new IllegalStateException("the episode stopped after " + episode.steps() + " of " + steps + " steps");
    }
    episode.release();
    return ms;
  }

  private static double bare(BenchCase.Fixture f, int steps) {
    BareWorld w = f.bareQuiet();
    long t0 = System.nanoTime();
    sink += w.run(steps);
    return (System.nanoTime() - t0) / 1e6;
  }

  private static double[] column(List<double[]> rows, java.util.function.ToDoubleFunction<double[]> f) {
    return rows.stream().mapToDouble(f).toArray();
  }

  private static double median(double[] v) {
    double[] s = v.clone();
    Arrays.sort(s);
    return s.length % 2 == 1 ? s[s.length / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
  }
}
