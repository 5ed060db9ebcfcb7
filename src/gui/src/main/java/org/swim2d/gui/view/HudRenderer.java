package org.swim2d.gui.view;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.RoundRectangle2D;
import java.util.ArrayList;
import java.util.List;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.control.Episode;
import org.swim2d.control.StrokeMetrics;
import org.swim2d.control.Swimmer;
import org.swim2d.control.cost.CostTerm;
import org.swim2d.control.cost.Terms;
import org.swim2d.control.measure.Constraint;
import org.swim2d.control.measure.GoalResult;
import org.swim2d.control.measure.Measures;
import org.swim2d.control.measure.ObjectiveResult;
import org.swim2d.control.measure.RequirementResult;
import org.swim2d.control.measure.Side;
import org.swim2d.control.spec.BodyPlan;
import org.swim2d.control.spec.Morphology;
import org.swim2d.gui.scene.Palette;
import org.swim2d.gui.sim.HudState;
import org.swim2d.gui.sim.Simulation;
import org.swim2d.gui.sim.SteeringHud;
import org.swim2d.gui.sim.SwimmerStats;
import org.swim2d.optimize.cost.EpisodeResult;

/**
 * The text over the world: the heads-up display (time, x, speed, mean speed, energy, cost so far and its terms),
 * the pause banner, the stats text (frame rate, counts, and the original's per-character statistics, facts
 * section 11), the recording mark and the help overlay.
 */
final class HudRenderer {
  private static final Font MONO = new Font(Font.MONOSPACED, Font.PLAIN, 12);
  private static final Font BOLD = new Font(Font.SANS_SERIF, Font.BOLD, 13);
  private static final Font BANNER = new Font(Font.SANS_SERIF, Font.BOLD, 22);

  /** One text line and its colour. */
  record Line(String text, Color color) {}

  /** The marks of a requirement that holds and one that does not (text, so any font draws them). */
  static final String HELD = "[ok]";
  static final String NOT_HELD = "[NO]";

  public void draw(Graphics2D g, Simulation sim, Camera cam, DrawOptions opt, Overlay ov) {
    if (opt.hud) {
      drawHud(g, sim, ov);
    }
    if (opt.stats) {
      drawStats(g, sim, cam, ov);
    }
    if (ov.paused()) {
      banner(g, cam, "PAUSED", Palette.WARN);
    }
    if (ov.recording()) {
      g.setFont(BOLD);
      g.setColor(new Color(255, 70, 70));
      g.fillOval(cam.width() - 78, 14, 12, 12);
      g.drawString("REC", cam.width() - 60, 25);
    }
    if (opt.help) {
      drawHelp(g, cam);
    }
  }

  private void drawHud(Graphics2D g, Simulation sim, Overlay ov) {
    HudState h = sim.hud();
    List<Line> lines = new ArrayList<>();
    if (ov.fileError() != null) {
      lines.add(new Line(clip(ov.fileError(), 110), Palette.ERROR));
      lines.add(new Line("the file no longer loads: showing its last good version", Palette.ERROR));
    }
    lines.add(new Line(String.format("t = %6.2f s  / %.0f s    %sx", h.time(), h.episodeSeconds(), speed(ov.speed())),
        Palette.TEXT));
    for (SwimmerStats s : h.swimmers()) {
      lines.add(new Line(String.format("%-18s x %7.3f m  v %6.3f m/s", clip(s.name(), 18), s.x(), s.speed())
          + (Double.isNaN(s.deepGait()) ? "" : String.format("  deep gait %3.0f %%", 100 * s.deepGait())),
          s.color()));
      lines.add(new Line(String.format("%-18s mean v %6.3f m/s  energy %9.2f", "", s.meanSpeed(), s.energy())
          + (h.swimmers().size() > 1 ? String.format("  cost %.5g", s.cost()) : ""), Palette.TEXT_DIM));
      for (String l : strokeLines(s.stroke())) {
        lines.add(new Line(l, Palette.TEXT_DIM));
      }
    }
    scoreLines(h, lines);
    EpisodeResult end = h.atEnd();
    if (h.steering() != null) {
      SteeringHud st = h.steering();
      String where = st.done() ? String.format("all %d reached by %.2f s", st.count(), st.finishedAt())
          : String.format("waypoint %d of %d  distance %6.2f m  cross-track %+6.2f m", st.reached() + 1, st.count(),
              st.distance(), st.crossTrack());
      if (st.stroke() != null) {
        where += "  stroke " + st.stroke();
      }
      lines.add(new Line(String.format("steering %-10s %s", clip(st.path(), 10), where),
          st.done() ? Palette.GOOD : Palette.PATH));
    }
    bodyLines(sim, lines);
    if (end != null) {
      String tail = h.pristine() ? "= swim-optimize evaluate" : "fluid/settings/hands changed it";
      if (sim.fluidsScored() > 1) {
        tail = "mean over " + sim.fluidsScored() + " fluids, " + tail;
      }
      lines.add(new Line(String.format("cost at %.4g s: %.9g  (%s)", end.seconds(), end.cost(), tail),
          h.pristine() ? Palette.GOOD : Palette.WARN));
    }
    if (h.blownUp()) {
      lines.add(new Line("simulation blew up" + (h.blowUp() == null ? "" : " (" + h.blowUp().id() + ")")
          + ": stopped (penalty cost)", Palette.WARN));
    } else if (h.tolerated() != null) {
      lines.add(new Line("blow-up seen (" + h.tolerated().id() + "), tolerated: the original's rules",
          Palette.WARN));
    }
    if (ov.status() != null) {
      lines.add(new Line(ov.status(), Palette.PHASE));
    }
    panel(g, 10, 10, ov.title(), lines);
  }

  /**
   * A swimmer's stroke so far (docs/formats.md, "The stroke object"): power per kg, mean and peak,
   * tail-beat frequency and amplitude, St, Re, Sw and body lengths per second; "-" for what is not measured yet.
   */
  static List<String> strokeLines(StrokeMetrics s) {
    return List.of(
        String.format("%-18s power %s W/kg, peak %s  tail f %s Hz, A %s m", "", brief(s.meanPower()),
            brief(s.peakPower()), brief(s.frequency()), brief(s.tailAmplitude())),
        String.format("%-18s St %s  Re %s  Sw %s  %s L/s", "", brief(s.strouhal()), brief(s.reynolds()),
            brief(s.swimmingNumber()), brief(s.bodyLengthsPerSecond())));
  }

  private static String brief(double v) {
    return Double.isFinite(v) ? String.format("%.3g", v) : "-";
  }

  /**
   * The scored experiment's numbers: while it settles, that nothing is scored yet (a speed over no window is NaN and
   * every window requirement unmet, which a "cost so far" of 100 per requirement would show as a verdict); then the
   * cost so far and its terms and the requirements so far; past the episode's end the requirements at the end,
   * beside the end's cost (drawn below), not a count that goes on.
   */
  static void scoreLines(HudState h, List<Line> lines) {
    EpisodeResult end = h.atEnd();
    boolean settling = h.settling() && !h.goals().isEmpty(); // an experiment of weights shows its zeros as before
    if (h.terms() != null && settling && end == null) {
      // Nothing is scored before the settle time: a speed over no window is NaN, every window requirement unmet.
      lines.add(new Line(String.format("settling until %s s: nothing scored yet  (%s)",
          org.swim2d.optimize.io.Numbers.brief(h.settle()), h.experiment()), Palette.TEXT_DIM));
    } else if (h.terms() != null && end == null) {
      lines.add(new Line(String.format("cost so far %12.6g  (%s)", h.cost(), h.experiment()), Palette.TEXT));
      StringBuilder terms = new StringBuilder(); // eq. 9's four always, the others when they count
      for (int k = 0; k < Terms.ALL.size(); k++) {
        CostTerm t = Terms.ALL.get(k);
        if (t.shown() == CostTerm.Shown.ALWAYS || h.terms().get(k) != 0) {
          terms.append(String.format("  %s %.4g", t.label(), h.terms().get(k)));
        }
      }
      lines.add(new Line(terms.toString(), Palette.TEXT_DIM));
    }
    if (end != null) {
      // Past the episode's end what holds is the end's result (beside it below), not a count that goes on.
      goalLines(end.goals(), "at the end (" + org.swim2d.optimize.io.Numbers.brief(end.seconds()) + " s)", lines);
    } else if (!settling) {
      goalLines(h.goals(), "so far", lines);
    }
  }

  /**
   * For an experiment of requirements, one line per requirement: held or not (a mark and its colour), the value
   * {@code when} (so far, or at the end) against its bound; then the objective. A requirement on the whole window (speed, pitch, a band of
   * depth) is only settled at the episode's end.
   */
  static void goalLines(GoalResult g, String when, List<Line> lines) {
    if (g.isEmpty()) {
      return;
    }
    long held = g.requirements().stream().filter(RequirementResult::holds).count();
    lines.add(new Line(String.format("requirements: %d of %d held %s", held, g.requirements().size(), when),
        held == g.requirements().size() ? Palette.GOOD : Palette.WARN));
    for (RequirementResult r : g.requirements()) {
      Constraint c = r.constraint();
      String unit = Measures.get(c.quantity()).unit();
      lines.add(new Line(String.format("  %s %s %.4g %s (%s %.4g)", r.holds() ? HELD : NOT_HELD, c.name(),
          r.value(), unit, c.side() == Side.AT_LEAST ? ">=" : "<=", c.bound()),
          r.holds() ? Palette.GOOD : Palette.WARN));
    }
    ObjectiveResult o = g.objective();
    lines.add(new Line(String.format("  %s %s %.4g %s (f %.4g)", o.objective().sense(), o.objective().quantity(),
        o.value(), Measures.get(o.objective().quantity()).unit(), o.f()), Palette.TEXT_DIM));
  }

  /**
   * For an optimized body (the first character's morphology slots), the values it was built with, a few to a line,
   * and its total area and mass.
   */
  private static void bodyLines(Simulation sim, List<Line> lines) {
    if (sim.episode().swimmerCount() == 0) {
      return;
    }
    Swimmer s = sim.episode().swimmer(0);
    Morphology m = s.spec().morphology();
    if (!m.active()) {
      return;
    }
    BodyPlan plan = s.plan();
    double[] v = plan.values();
    StringBuilder line = new StringBuilder("body");
    for (int k = 0; k < v.length; k++) {
      String item = String.format("  %s %.4g", m.slots().get(k).name().replaceFirst("^(body|joint)\\.", ""), v[k]);
      if (line.length() + item.length() > 72) {
        lines.add(new Line(line.toString(), Palette.PHASE));
        line = new StringBuilder("    ");
      }
      line.append(item);
    }
    lines.add(new Line(line.toString(), Palette.PHASE));
    lines.add(new Line(String.format("    area %.4g m²  mass %.4g kg%s", plan.area(), plan.mass(),
        m.hold() == null ? "" : "  (" + m.hold().quantity().key() + " held, " + m.hold().method().name()
            .toLowerCase(java.util.Locale.ROOT) + ")"), Palette.PHASE));
  }

  private static String speed(double s) {
    return s == Math.rint(s) ? Long.toString((long) s) : Double.toString(s);
  }

  private static String clip(String s, int n) {
    return s.length() <= n ? s : s.substring(0, n - 1) + "~";
  }

  private void drawStats(Graphics2D g, Simulation sim, Camera cam, Overlay ov) {
    var w = sim.world().world();
    Episode e = sim.episode();
    List<Line> lines = new ArrayList<>();
    int n = e.world().substeps(); // the physics rate is the control rate times the sub-steps
    lines.add(new Line(String.format("%.1f fps   %d Hz", ov.fps(), Math.round(1 / e.dt()))
        + (n > 1 ? " x " + n + " substeps" : "")
        + (e.world().settings().integration() == Integration.IMPLICIT ? ", implicit drag" : "")
        + (n > 1 && e.world().settings().drive() == DriveUpdate.SUBSTEP ? ", substep drive" : ""), Palette.TEXT));
    lines.add(new Line(String.format("bodies %d  contacts %d  joints %d  proxies %d", w.getBodyCount(),
        w.getContactCount(), w.getJointCount(), w.getProxyCount()), Palette.TEXT));
    HudState h = sim.hud();
    for (SwimmerStats s : h.swimmers()) {
      lines.add(new Line(s.name(), s.color()));
      lines.add(new Line(String.format("  Sim Time:                    %.1f", h.time()), Palette.TEXT_DIM));
      lines.add(new Line(String.format("  Avg speed:                   %.3f", s.meanSpeed()), Palette.TEXT_DIM));
      lines.add(new Line(String.format("  Total torques:               %.1f", s.energy()), Palette.TEXT_DIM));
      lines.add(new Line(String.format("  Total Root Angle Deviation:  %.3f", s.maxAngleDeviation()),
          Palette.TEXT_DIM));
    }
    int width = panelWidth(g, "Stats", lines);
    panel(g, cam.width() - width - 10, 60, "Stats", lines);
  }

  private void drawHelp(Graphics2D g, Camera cam) {
    List<Line> lines = new ArrayList<>();
    for (Keys.Binding b : Keys.ALL) {
      lines.add(new Line(String.format("%-22s %s", b.keys(), b.action()), Palette.TEXT));
    }
    int width = panelWidth(g, "Keys and mouse", lines);
    int height = 30 + 16 * lines.size();
    int x = (cam.width() - width) / 2;
    int y = Math.max(10, (cam.height() - height) / 2);
    g.setColor(Palette.SKY);
    g.fill(new RoundRectangle2D.Double(x, y, width, height, 10, 10)); // opaque: the help must be readable
    panel(g, x, y, "Keys and mouse", lines);
  }

  /** A banner in the top-right corner (the HUD has the top-left). */
  private static void banner(Graphics2D g, Camera cam, String text, Color color) {
    g.setFont(BANNER);
    FontMetrics fm = g.getFontMetrics();
    int w = fm.stringWidth(text) + 28;
    int x = cam.width() - w - 12;
    g.setColor(Palette.PANEL);
    g.fill(new RoundRectangle2D.Double(x, 12, w, 36, 12, 12));
    g.setColor(color);
    g.drawString(text, x + 14, 38);
  }

  private static int panelWidth(Graphics2D g, String title, List<Line> lines) {
    g.setFont(MONO);
    FontMetrics fm = g.getFontMetrics();
    int w = 0;
    for (Line l : lines) {
      w = Math.max(w, fm.stringWidth(l.text()));
    }
    g.setFont(BOLD);
    w = Math.max(w, g.getFontMetrics().stringWidth(title));
    return w + 20;
  }

  private static void panel(Graphics2D g, int x, int y, String title, List<Line> lines) {
    int w = panelWidth(g, title, lines);
    int h = 30 + 16 * lines.size();
    g.setColor(Palette.PANEL);
    g.fill(new RoundRectangle2D.Double(x, y, w, h, 10, 10));
    g.setFont(BOLD);
    g.setColor(Palette.TEXT);
    g.drawString(title, x + 10, y + 19);
    g.setFont(MONO);
    int ty = y + 36;
    for (Line l : lines) {
      g.setColor(l.color());
      g.drawString(l.text(), x + 10, ty);
      ty += 16;
    }
  }
}
