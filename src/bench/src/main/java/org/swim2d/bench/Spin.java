package org.swim2d.bench;

import java.util.Locale;

/**
 * Runs one variant of one case in a loop for a while, for a profiler: {@code Spin <case> episode|bare|fluid <seconds>}.
 * Prints the number of episodes and the mean time per episode.
 */
public final class Spin {
  private static volatile double sink;

  private Spin() {}

  public static void main(String[] args) {
    BenchCase.Fixture f = BenchCase.of(args[0]).load();
    String variant = args.length > 1 ? args[1] : "episode";
    double seconds = args.length > 2 ? Double.parseDouble(args[2]) : 20;
    Snapshots snaps = variant.equals("fluid") ? new Snapshots(f, 20) : null;
    long end = System.nanoTime() + (long) (seconds * 1e9);
    long t0 = System.nanoTime();
    long n = 0;
    while (System.nanoTime() < end) {
      sink += switch (variant) {
        case "episode" -> f.evaluator().evaluate(f.params()).cost();
        case "bare" -> f.bare().run(f.steps());
        case "fluid" -> {
          double s = 0;
          for (int i = 0; i < f.steps(); i++) {
            s += snaps.fluid();
          }
          yield s;
        }
        default -> throw new IllegalArgumentException("variant: episode, bare or fluid, was " + variant);
      };
      n++;
    }
    System.out.printf(Locale.ROOT, "%s %s: %d episodes, %.4f ms each%n", args[0], variant, n,
        (System.nanoTime() - t0) / 1e6 / n);
  }
}
