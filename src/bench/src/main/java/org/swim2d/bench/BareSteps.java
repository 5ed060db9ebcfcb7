package org.swim2d.bench;

import java.util.Locale;
import org.swim2d.control.Episode;

/**
 * The outside check's bare side: builds a case's bare JBox2D world and steps it for {@code seconds} of simulated
 * time, timed from JVM start like a whole {@code swim-optimize evaluate} command. Run it twice in fresh JVMs
 * with two lengths and subtract, as scripts/bench.sh does, so start-up and JIT warm-up cancel.
 *
 * <p>Usage: {@code BareSteps <case> <seconds>}; prints {@code steps, y of the root (so the work is not dropped)}.
 */
public final class BareSteps {
  private BareSteps() {}

  public static void main(String[] args) {
    BenchCase.Fixture f = BenchCase.of(args[0]).load();
    double seconds = Double.parseDouble(args[1]);
    long steps = Episode.stepsFor(seconds, f.settings().world().dt());
    long t0 = System.nanoTime();
    float y = f.bare().run(steps);
    System.out.printf(Locale.ROOT, "%s bare: %d steps in %.3f s (root y %.1f)%n", f.benchCase().id, steps,
        (System.nanoTime() - t0) / 1e9, y);
  }
}
