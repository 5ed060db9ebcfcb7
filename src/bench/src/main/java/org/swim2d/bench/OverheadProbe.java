package org.swim2d.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.spec.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.search.CmaesSearch;
import org.swim2d.optimize.search.SearchResult;
import org.swim2d.optimize.search.SearchSettings;

/**
 * The optimizer's overhead: runs CmaesSearch on a character's experiment in this JVM and times the objective
 * calls (episodes) against the whole search. Overhead = 1 - time inside episodes / search wall time, measured on
 * the first (cold) search and on a second, warm one with the same seed; and by CPU time of the search threads
 * between their first and last evaluation (CMA-ES's own work, immune to the machine's other load).
 *
 * <p>Usage: {@code OverheadProbe <character> [experiment|-] [iterations] [restarts] [threads]}; prints
 * {@code OVERHEAD character experiment run evaluations wall_s inside_s overhead_wall overhead_cpu best}.
 */
public final class OverheadProbe {
  private OverheadProbe() {}

  public static void main(String[] args) {
    String id = args[0];
    String expName = args.length > 1 && !args[1].equals("-") ? args[1] : null;
    CharacterSpec spec = CharacterLibrary.locate().load(id);
    ExperimentSpec exp = spec.experiment(expName);
    int iterations = args.length > 2 ? Integer.parseInt(args[2]) : exp.iterations();
    int restarts = args.length > 3 ? Integer.parseInt(args[3]) : 1;
    int threads = args.length > 4 ? Integer.parseInt(args[4]) : 1;
    Evaluator evaluator = new Evaluator(spec, exp, EpisodeSettings.defaults());
    SearchSettings settings = SearchSettings.original(iterations, exp.stopCost()).withSeed(1).withRestarts(restarts)
        .withThreads(threads);
    ThreadMXBean cpu = ManagementFactory.getThreadMXBean();
    for (String run : new String[] {"cold", "warm"}) {
      AtomicLong inside = new AtomicLong();
      AtomicLong insideCpu = new AtomicLong();
      AtomicLong spanCpu = new AtomicLong();
      ThreadLocal<long[]> span = ThreadLocal.withInitial(() -> new long[] {-1, 0}); // first entry, last exit
      long t0 = System.nanoTime();
      SearchResult r = new CmaesSearch(settings, spec.layout().size()).run(x -> {
        long[] sp = span.get();
        long c0 = cpu.getCurrentThreadCpuTime();
        long s = System.nanoTime();
        double c = evaluator.cost(x);
        inside.addAndGet(System.nanoTime() - s);
        long c1 = cpu.getCurrentThreadCpuTime();
        insideCpu.addAndGet(c1 - c0);
        if (sp[0] < 0) {
          sp[0] = c0;
        } else {
          spanCpu.addAndGet(c1 - sp[1]); // CPU since the last exit: the CMA-ES work in between, plus this call
        }
        if (sp[0] == c0) {
          spanCpu.addAndGet(c1 - c0);
        }
        sp[1] = c1;
        return c;
      });
      double wall = (System.nanoTime() - t0) / 1e9;
      double in = inside.get() / 1e9 / threads;
      double cpuShare = 1 - (double) insideCpu.get() / spanCpu.get();
      System.out.printf(Locale.ROOT, "OVERHEAD\t%s\t%s\t%s\t%d\t%.3f\t%.3f\t%.5f\t%.5f\t%.6g%n", id, exp.name(),
          run, r.evaluations(), wall, in, 1 - in / wall, cpuShare, r.bestCost());
    }
  }
}
