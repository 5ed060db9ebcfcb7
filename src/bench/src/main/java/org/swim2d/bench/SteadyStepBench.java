package org.swim2d.bench;

import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.swim2d.control.Episode;
import org.swim2d.control.SwimStatistics;
import org.swim2d.optimize.cost.CostFunction;

/**
 * One step per operation of a long-running episode (fluid, controllers, world step, cost and statistics) and of
 * the bare JBox2D world, rebuilt only every 10^6 steps: with {@code -prof gc}, gc.alloc.rate.norm is the
 * steady-state allocation per step, the world's one-off growth at its first steps amortized away.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(1)
public class SteadyStepBench {
  private static final long REBUILD = 1_000_000;

  @Param({"paddle", "tadpole", "humanFlyRefTraj"})
  public String character;

  private BenchCase.Fixture fixture;
  private Episode episode;
  private BareWorld bare;
  private long bareSteps;

  @Setup
  public void setUp() {
    fixture = BenchCase.of(character).load();
    newEpisode();
    bare = fixture.bare();
  }

  private void newEpisode() {
    episode = fixture.evaluator().newEpisode(fixture.params());
    episode.observe(new CostFunction(fixture.experiment())).observe(new SwimStatistics());
  }

  @Benchmark
  public long episodeStep() {
    if (!episode.step() || episode.steps() >= REBUILD) {
      newEpisode();
    }
    return episode.steps();
  }

  @Benchmark
  public long bareStep() {
    bare.step();
    if (++bareSteps >= REBUILD) {
      bare = fixture.bare();
      bareSteps = 0;
    }
    return bareSteps;
  }
}
