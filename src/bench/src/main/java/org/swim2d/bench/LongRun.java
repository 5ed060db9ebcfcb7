package org.swim2d.bench;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.swim2d.control.Episode;

/**
 * The outside check's companion in one warm JVM: a long episode (by default the hour of the outside check)
 * against bare JBox2D and against JBox2D replaying that episode's own trajectory, interleaved over a few rounds.
 *
 * <p>Usage: {@code LongRun <case> [seconds] [rounds]}; prints {@code LONG case steps episode_us bare_us replay_us}
 * per step (medians over rounds) and the ratios.
 */
public final class LongRun {
  private LongRun() {}

  public static void main(String[] args) {
    BenchCase.Fixture f = BenchCase.of(args[0]).load();
    double seconds = args.length > 1 ? Double.parseDouble(args[1]) : 3601;
    int rounds = args.length > 2 ? Integer.parseInt(args[2]) : 3;
    int steps = (int) Episode.stepsFor(seconds, f.settings().world().dt());
    Replay replay = Replay.record(f, true, steps);
    if (!replay.matches()) {
      throw new IllegalStateException("the replay does not reproduce the episode");
    }
    double[][] us = new double[3][rounds];
    for (int r = 0; r < rounds; r++) {
      long t0 = System.nanoTime();
      f.evaluator().evaluate(f.params(), seconds, List.of());
      long t1 = System.nanoTime();
      f.bare().run(steps);
      long t2 = System.nanoTime();
      replay.run();
      long t3 = System.nanoTime();
      us[0][r] = (t1 - t0) / 1e3 / steps;
      us[1][r] = (t2 - t1) / 1e3 / steps;
      us[2][r] = (t3 - t2) / 1e3 / steps;
    }
    double ep = Interleaved.median(us[0]);
    double bare = Interleaved.median(us[1]);
    double rep = Interleaved.median(us[2]);
    System.out.printf(Locale.ROOT, "LONG\t%s\t%d\t%.3f\t%.3f\t%.3f%n", f.benchCase().id, steps, ep, bare, rep);
    System.out.printf(Locale.ROOT, "%s, %d steps in one warm JVM (%d rounds, us/step medians; each round %s): episode"
            + " %.2f, bare JBox2D %.2f, JBox2D replaying the episode %.2f -> episode / bare %.2f, episode / replay"
            + " %.2f%n", f.benchCase().id, steps, rounds, Arrays.toString(us[0]).replaceAll("(\\.\\d\\d)\\d+", "$1"),
        ep, bare, rep, ep / bare, ep / rep);
  }
}
