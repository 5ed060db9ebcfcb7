package org.swim2d.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.nio.file.Paths;
import org.swim2d.control.Episode;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.physics.FluidModel;

/**
 * The fluid models' cost: a case's episode steps in the paper's fluid and in the hydrodynamic model against bare
 * JBox2D stepping the same bodies and joints as many steps, on swim2d's quiet broad phase (as the episodes run) and
 * on JBox2D's stock one (docs/performance.md's "bare"), interleaved in one warm JVM (each round one of each, in
 * rotating order), timing only the steps, the fluid's record of the last step off as in the optimizer's
 * evaluations. Prints medians and the median over rounds of each round's ratio.
 *
 * <p>Usage: {@code FluidModelCost [seconds] [case...]}, a case a {@link BenchCase} or {@code character=params.csv}
 * (its default experiment at its own settings, e.g. a gallery creature's 60 Hz x 16, 300 control steps); output {@code COST case paper_ms hydro_ms bare_ms
 * paper/bare hydro/bare hydro/paper rounds stock_ms paper/stock hydro/stock} (bare: the quiet broad phase; stock:
 * JBox2D's own).
 */
public final class FluidModelCost {
  private static volatile double sink;

  private FluidModelCost() {}

  public static void main(String[] args) {
    double seconds = args.length > 0 ? Double.parseDouble(args[0]) : 8;
    List<String> cases = new ArrayList<>(Arrays.asList(args).subList(Math.min(1, args.length), args.length));
    if (cases.isEmpty()) {
      for (BenchCase c : BenchCase.values()) {
        cases.add(c.id);
      }
    }
    for (String c : cases) {
      if (c.contains("=")) {
        measure(subject(c), seconds);
      } else {
        BenchCase.Fixture f = BenchCase.of(c).load();
        measure(new Subject(c, f.spec(), f.experiment(), f.settings(), f.params(), f.steps()), seconds);
      }
    }
  }

  /** What is timed: a character's experiment, its episode settings, a stroke and a number of control steps. */
  private record Subject(String id, CharacterSpec spec, ExperimentSpec experiment, EpisodeSettings settings,
      double[] params, int steps) {}

  /**
   * {@code character=params.csv}: the character's default experiment at its own settings (a gallery experiment's
   * 60 Hz x 16), 300 control steps (5 s).
   */
  private static Subject subject(String arg) {
    String[] kv = arg.split("=", 2);
    CharacterSpec spec = CharacterLibrary.locate().load(kv[0]);
    ExperimentSpec e = spec.experiment(null);
    double[] x = ParameterFile.read(Paths.get(kv[1]), spec.layout()).toArray();
    return new Subject(kv[0], spec, e, EpisodeSettings.of(e), x, 300);
  }

  private static void measure(Subject f, double seconds) {
    int steps = f.steps();
    EpisodeSettings own = f.settings();
    Evaluator paper = new Evaluator(f.spec(), f.experiment(), own.withFluid(own.fluid().withModel(FluidModel.PAPER)));
    Evaluator hydro = new Evaluator(f.spec(), f.experiment(),
        own.withFluid(own.fluid().withModel(FluidModel.HYDRODYNAMIC)));
    List<double[]> rounds = new ArrayList<>();
    long end = System.nanoTime() + (long) (seconds * 1e9);
    for (int round = 0; System.nanoTime() < end || rounds.size() < 5; round++) {
      double[] t = new double[4];
      for (int k = 0; k < 4; k++) {
        int v = (k + round) % 4;
        t[v] = v == 0 ? steps(paper, f.params(), steps) : v == 1 ? steps(hydro, f.params(), steps)
            : bare(f, steps, v == 2);
      }
      if (round >= 3) { // the first rounds warm up
        rounds.add(t);
      }
    }
    double[] p = column(rounds, r -> r[0]);
    double[] h = column(rounds, r -> r[1]);
    double[] b = column(rounds, r -> r[2]);
    System.out.printf(Locale.ROOT, "COST\t%s\t%.4f\t%.4f\t%.4f\t%.3f\t%.3f\t%.3f\t%d\t%.4f\t%.3f\t%.3f%n", f.id(),
        median(p), median(h), median(b), median(column(rounds, r -> r[0] / r[2])),
        median(column(rounds, r -> r[1] / r[2])), median(column(rounds, r -> r[1] / r[0])), rounds.size(),
        median(column(rounds, r -> r[3])), median(column(rounds, r -> r[0] / r[3])),
        median(column(rounds, r -> r[1] / r[3])));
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

  private static double bare(Subject f, int steps, boolean quiet) {
    BareWorld w = BareWorld.build(f.spec(), f.settings(), f.settings().world(), quiet);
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
