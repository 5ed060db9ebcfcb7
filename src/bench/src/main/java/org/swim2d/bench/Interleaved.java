package org.swim2d.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.DoubleSupplier;
import org.swim2d.control.Episode;
import org.swim2d.control.SwimStatistics;
import org.swim2d.optimize.cost.CostFunction;

/**
 * Episode, bare JBox2D, fluid-only and controllers-only times of each case, measured interleaved in one warm JVM
 * (the machine is noisy, so both sides of every ratio share the same moments): each round runs a batch of each
 * variant (4 episodes each) in a rotating order and times every episode alone. Prints medians over all episodes and the median
 * over rounds of the round's episode / bare ratio.
 *
 * <p>Variants per case, each one episode's worth:
 * <ul>
 *   <li>{@code episode}: {@code Evaluator.evaluate(x)}: build, steps with fluid, controllers, cost and statistics;
 *   <li>{@code bare}: the same bodies and joints in plain JBox2D, built and stepped as many steps (they fall
 *       freely: there is no fluid);
 *   <li>{@code episodeSteps}, {@code bareSteps}: the same two, timing only the steps (not the build);
 *   <li>{@code replay}: stock JBox2D moving the same bodies along the episode's own trajectory ({@link Replay});
 *   <li>{@code replayQuiet}: the same on the quiet broad phase: JBox2D's share of the episode itself;
 *   <li>{@code fluid}: {@code FluidController.apply()} as many times, on 20 states spread over the episode;
 *   <li>{@code control}: {@code Swimmer.actuate(t)} as many times, on the same states.
 * </ul>
 *
 * <p>Usage: {@code Interleaved [seconds-per-case] [case...]}; output lines {@code RESULT case variant median_ms
 * p10_ms p90_ms n} and {@code RATIO case episode/bare episodeSteps/bareSteps episode/replayQuiet rounds}.
 */
public final class Interleaved {
  private static volatile double sink;

  private Interleaved() {}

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
    Snapshots snaps = new Snapshots(f, 20);
    int steps = f.steps();
    Replay replay = Replay.record(f, false);
    Replay replayQuiet = Replay.record(f, true);
    if (!replay.matches() || !replayQuiet.matches()) {
      throw new IllegalStateException(c.id + ": the replay does not reproduce the episode");
    }
    String[] names = {"episode", "bare", "episodeSteps", "bareSteps", "replay", "replayQuiet", "fluid", "control"};
    Timed[] variants = {
        () -> timed(() -> f.evaluator().evaluate(f.params()).cost()),
        () -> timed(() -> f.bare().run(steps)),
        () -> {
          Episode e = f.evaluator().newEpisode(f.params());
          e.observe(new CostFunction(f.experiment())).observe(new SwimStatistics());
          long t0 = System.nanoTime();
          e.run(steps);
          long t = System.nanoTime() - t0;
          e.release();
          return t;
        },
        () -> {
          BareWorld w = f.bare();
          long t0 = System.nanoTime();
          sink += w.run(steps);
          return System.nanoTime() - t0;
        },
        () -> timed(replay::run),
        () -> timed(replayQuiet::run),
        () -> timed(() -> {
          double s = 0;
          for (int i = 0; i < steps; i++) {
            s += snaps.fluid();
          }
          return s;
        }),
        () -> timed(() -> {
          double s = 0;
          for (int i = 0; i < steps; i++) {
            s += snaps.actuate();
          }
          return s;
        })};
    System.err.printf(Locale.ROOT, "%s: %d steps, params from %s%n", c.id, steps, f.paramsSource());

    // Warm-up: a third of the time, interleaved the same way.
    runRounds(variants, seconds / 3, 5, null);
    List<List<Double>> samples = new ArrayList<>();
    for (int v = 0; v < variants.length; v++) {
      samples.add(new ArrayList<>());
    }
    List<double[]> roundRatios = new ArrayList<>();
    runRounds(variants, seconds * 2 / 3, 4, (round, perVariant) -> {
      for (int v = 0; v < variants.length; v++) {
        for (double t : perVariant[v]) {
          samples.get(v).add(t);
        }
      }
      double ep = median(perVariant[0]);
      roundRatios.add(new double[] {ep / median(perVariant[1]), median(perVariant[2]) / median(perVariant[3]),
          ep / median(perVariant[5])});
    });
    for (int v = 0; v < variants.length; v++) {
      double[] s = samples.get(v).stream().mapToDouble(Double::doubleValue).toArray();
      Arrays.sort(s);
      System.out.printf(Locale.ROOT, "RESULT\t%s\t%s\t%.4f\t%.4f\t%.4f\t%d%n", c.id, names[v], quantile(s, 0.5),
          quantile(s, 0.1), quantile(s, 0.9), s.length);
    }
    double[] r0 = roundRatios.stream().mapToDouble(r -> r[0]).toArray();
    double[] r1 = roundRatios.stream().mapToDouble(r -> r[1]).toArray();
    double[] r2 = roundRatios.stream().mapToDouble(r -> r[2]).toArray();
    System.out.printf(Locale.ROOT, "RATIO\t%s\t%.4f\t%.4f\t%.4f\t%d%n", c.id, median(r0), median(r1), median(r2),
        r0.length);
  }

  interface RoundSink {
    void accept(int round, double[][] perVariantMs);
  }

  /** One run of a variant; returns the nanoseconds of the part it times. */
  interface Timed {
    long run();
  }

  private static long timed(DoubleSupplier work) {
    long t0 = System.nanoTime();
    sink += work.getAsDouble();
    return System.nanoTime() - t0;
  }

  static void runRounds(Timed[] variants, double seconds, int batch, RoundSink sink) {
    long end = System.nanoTime() + (long) (seconds * 1e9);
    int round = 0;
    while (System.nanoTime() < end || round < 3) {
      double[][] times = new double[variants.length][batch];
      for (int i = 0; i < variants.length; i++) {
        int v = (i + round) % variants.length; // rotate who goes first
        for (int b = 0; b < batch; b++) {
          times[v][b] = variants[v].run() / 1e6;
        }
      }
      if (sink != null) {
        sink.accept(round, times);
      }
      round++;
    }
  }

  static double median(double[] values) {
    double[] s = values.clone();
    Arrays.sort(s);
    return quantile(s, 0.5);
  }

  /** Linear-interpolated quantile of sorted values. */
  static double quantile(double[] sorted, double q) {
    if (sorted.length == 0) {
      return Double.NaN;
    }
    double pos = q * (sorted.length - 1);
    int i = (int) Math.floor(pos);
    int j = Math.min(i + 1, sorted.length - 1);
    return sorted[i] + (pos - i) * (sorted[j] - sorted[i]);
  }
}
