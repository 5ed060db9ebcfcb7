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
import org.swim2d.optimize.cost.EpisodeResult;

/**
 * One whole evaluation (build the world, step the experiment's length with fluid, controllers, cost and
 * statistics, score) against the bare JBox2D world of the same bodies and joints (build, step the same number of
 * steps). The {@code Build} variants build and score without stepping, so that with {@code -prof gc}
 * (episode - build) / steps is the allocation per step.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class EpisodeBench {
  @Param({"paddle", "tadpole", "humanFlyRefTraj"})
  public String character;

  private BenchCase.Fixture fixture;

  @Setup
  public void setUp() {
    fixture = BenchCase.of(character).load();
  }

  @Benchmark
  public EpisodeResult episode() {
    return fixture.evaluator().evaluate(fixture.params());
  }

  @Benchmark
  public float bare() {
    return fixture.bare().run(fixture.steps());
  }

}
