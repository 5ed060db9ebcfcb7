package org.swim2d.optimize.cli;

import java.io.PrintWriter;
import org.swim2d.optimize.cost.EpisodeResult;

/** The statistics table that {@code evaluate} and the end of an optimization print. */
final class Statistics {
  private Statistics() {}

  static void print(PrintWriter out, EpisodeResult r, double seconds) {
    line(out, "cost", Values.brief(r.cost()) + (r.blownUp() ? "  (the simulation blew up: penalty)" : ""));
    line(out, "  speed term", Values.brief(r.terms().speed()));
    line(out, "  displacement term", Values.brief(r.terms().displacement()));
    line(out, "  energy term", Values.brief(r.terms().energy()));
    line(out, "  orientation term", Values.brief(r.terms().orientation()));
    if (r.terms().depth() != 0) {
      line(out, "  depth term", Values.brief(r.terms().depth()));
    }
    line(out, "seconds", Values.brief(seconds) + " (" + r.steps() + " steps)");
    line(out, "mean speed", Values.brief(r.meanSpeed()) + " m/s");
    line(out, "final x", Values.brief(r.finalX()) + " m from the start");
    line(out, "final y", Values.brief(r.finalY()) + " m (world y)");
    line(out, "final angle", Values.brief(r.finalAngle()) + " rad");
    line(out, "max |angle - start|", Values.brief(r.maxAbsAngleDeviation()) + " rad (unwrapped)");
    line(out, "slowest 2-s window", Double.isNaN(r.minWindowSpeed2s()) ? "n/a (episode under 4 s)"
        : Values.brief(r.minWindowSpeed2s()) + " m/s");
    line(out, "max depth", Values.brief(r.maxDepth()) + " m below the surface");
    line(out, "energy", Values.brief(r.energy()) + " N·m (sum over steps and joints of |tau|)");
  }

  private static void line(PrintWriter out, String label, String value) {
    out.printf("  %-22s %s%n", label, value);
  }
}
