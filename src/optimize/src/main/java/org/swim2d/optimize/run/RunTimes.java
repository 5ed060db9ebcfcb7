package org.swim2d.optimize.run;

import java.lang.management.ManagementFactory;
import java.lang.management.OperatingSystemMXBean;
import java.time.Instant;

/**
 * When a run started and ended and what it cost in time. Kept in run.json only: nothing that decides a
 * search's result may depend on these.
 *
 * @param startTime ISO-8601 instant
 * @param endTime ISO-8601 instant
 * @param wallSeconds elapsed wall time
 * @param cpuSeconds CPU time of the whole process (all worker threads), or -1 if the JVM cannot tell
 */
public record RunTimes(String startTime, String endTime, double wallSeconds, double cpuSeconds) {

  /** Starts measuring; {@link Clock#stop()} gives the times. */
  public static Clock start() {
    return new Clock(Instant.now(), System.nanoTime(), processCpuNanos());
  }

  /** A started measurement. */
  public static final class Clock {
    private final Instant start;
    private final long startNanos;
    private final long startCpu;

    private Clock(Instant start, long startNanos, long startCpu) {
      this.start = start;
      this.startNanos = startNanos;
      this.startCpu = startCpu;
    }

    /** Times from the start until now (may be called more than once, e.g. for checkpoints). */
    public RunTimes stop() {
      long cpu = processCpuNanos();
      double cpuSeconds = cpu < 0 || startCpu < 0 ? -1 : (cpu - startCpu) / 1e9;
      return new RunTimes(start.toString(), Instant.now().toString(), (System.nanoTime() - startNanos) / 1e9,
          cpuSeconds);
    }
  }

  private static long processCpuNanos() {
    OperatingSystemMXBean os = ManagementFactory.getOperatingSystemMXBean();
    if (os instanceof com.sun.management.OperatingSystemMXBean sun) {
      return sun.getProcessCpuTime();
    }
    return -1;
  }
}
