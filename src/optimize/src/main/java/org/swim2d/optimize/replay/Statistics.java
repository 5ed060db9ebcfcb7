package org.swim2d.optimize.replay;

import java.io.PrintWriter;
import org.swim2d.control.PowerMeter;
import org.swim2d.control.StrokeMetrics;
import org.swim2d.control.cost.CostTerm;
import org.swim2d.control.cost.Terms;
import org.swim2d.control.measure.Constraint;
import org.swim2d.control.measure.GoalResult;
import org.swim2d.control.measure.Measures;
import org.swim2d.control.measure.ObjectiveResult;
import org.swim2d.control.measure.RequirementResult;
import org.swim2d.control.measure.Side;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.io.Numbers;

/** The statistics table that {@code evaluate} and the end of an optimization print. */
public final class Statistics {
  private Statistics() {}

  public static void print(PrintWriter out, EpisodeResult r, double seconds) {
    line(out, "cost", Numbers.brief(r.cost()) + (r.blownUp() ? "  (" + blewUp(r, "") + ": penalty)" : ""));
    if (!r.blownUp() && r.tolerated() != null) {
      line(out, "blow-up", r.tolerated().id() + " seen, tolerated: an experiment of eq.-9 weights ends only on "
          + "non-finite or runaway (docs/physics.md)");
    }
    for (int k = 0; k < Terms.ALL.size(); k++) { // eq. 9's four always, the others when they count
      CostTerm t = Terms.ALL.get(k);
      if (t.shown() == CostTerm.Shown.ALWAYS || r.terms().get(k) != 0) {
        line(out, "  " + t.name() + " term", Numbers.brief(r.terms().get(k)));
      }
    }
    line(out, "seconds", Numbers.brief(seconds) + " (" + r.steps() + " steps)");
    line(out, "mean speed", Numbers.brief(r.meanSpeed()) + " m/s");
    line(out, "final x", Numbers.brief(r.finalX()) + " m from the start");
    if (seconds > 0) {
      line(out, "net speed", Numbers.brief(r.finalX() / seconds) + " m/s (final x over the time)");
    }
    line(out, "final y", Numbers.brief(r.finalY()) + " m (world y)");
    line(out, "final angle", Numbers.brief(r.finalAngle()) + " rad");
    line(out, "max |angle - start|", Numbers.brief(r.maxAbsAngleDeviation()) + " rad (unwrapped)");
    line(out, "slowest 2-s window", Double.isNaN(r.minWindowSpeed2s()) ? "n/a (episode under 4 s)"
        : Numbers.brief(r.minWindowSpeed2s()) + " m/s");
    line(out, "max depth", Numbers.brief(r.maxDepth()) + " m below the surface");
    line(out, "energy", Numbers.brief(r.energy()) + " N·m (sum over steps and joints of |tau|)");
    stroke(out, r.stroke());
    if (!r.goals().isEmpty()) {
      requirements(out, r);
    }
  }

  /**
   * The stroke's power per kg and kinematics (docs/formats.md, "The stroke object"), as evaluate and
   * follow print them.
   */
  public static void stroke(PrintWriter out, StrokeMetrics s) {
    line(out, "power", brief(s.meanPower()) + " W/kg mean, " + brief(s.peakPower()) + " W/kg peak over "
        + Numbers.brief(PowerMeter.PEAK_WINDOW) + " s (positive joint work per kg of " + brief(s.mass()) + " kg)");
    line(out, "stroke frequency", brief(s.frequency()) + " Hz (" + (Double.isNaN(s.gaitFrequency()) ? "the tail's"
        : "the gait clock's; the tail's crossings " + brief(s.tailFrequency()) + " Hz") + "), tail amplitude "
        + brief(s.tailAmplitude()) + " m peak to peak");
    line(out, "Strouhal St", brief(s.strouhal()) + " (f A / U; cruising animals 0.2 to 0.4)");
    line(out, "Reynolds Re", brief(s.reynolds()) + ", swimming number Sw " + brief(s.swimmingNumber()) + " (nu "
        + Numbers.brief(s.viscosity()) + " m²/s)");
    line(out, "stroke speed", brief(s.speed()) + " m/s, " + brief(s.bodyLengthsPerSecond()) + " body lengths/s (L "
        + brief(s.bodyLength()) + " m)");
  }

  private static String brief(double v) {
    return Numbers.brief(v);
  }

  /**
   * {@code prefix} + "the simulation blew up (joint)" and the like for a result that blew up (docs/physics.md,
   * "Blow-ups"), or "a blow-up (cap) tolerated" for one whose experiment ends only on the original's two;
   * empty otherwise.
   */
  public static String blewUp(EpisodeResult r, String prefix) {
    if (r.blownUp()) {
      return prefix + "the simulation blew up" + (r.blowUp() == null ? "" : " (" + r.blowUp().id() + ")");
    }
    return r.tolerated() == null ? "" : prefix + "a blow-up (" + r.tolerated().id() + ") tolerated";
  }

  /** Per requirement: value, bound, held or not and by how much; then the objective. */
  private static void requirements(PrintWriter out, EpisodeResult r) {
    GoalResult g = r.goals();
    long held = g.requirements().stream().filter(RequirementResult::holds).count();
    line(out, "requirements", held + " of " + g.requirements().size() + " hold"
        + (r.success() ? ": success" : r.blownUp() ? ": " + blewUp(r, "") : ""));
    for (RequirementResult q : g.requirements()) {
      Constraint c = q.constraint();
      String unit = Measures.get(c.quantity()).unit();
      line(out, "  " + c.name(), Numbers.brief(q.value()) + " " + unit + (q.holds() ? "  held" : "  NOT held")
          + " (" + (c.side() == Side.AT_LEAST ? ">= " : "<= ") + Numbers.brief(c.bound()) + ", margin "
          + Numbers.brief(q.margin()) + ", g " + Numbers.brief(q.g()) + ")");
    }
    ObjectiveResult o = g.objective();
    line(out, "objective", o.objective().sense() + " " + o.objective().quantity() + ": "
        + Numbers.brief(o.value()) + " " + Measures.get(o.objective().quantity()).unit() + " (f "
        + Numbers.brief(o.f()) + ")");
  }

  private static void line(PrintWriter out, String label, String value) {
    out.printf("  %-22s %s%n", label, value);
  }
}
