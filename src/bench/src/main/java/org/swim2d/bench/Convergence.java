package org.swim2d.bench;

import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.swim2d.control.Episode;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.StepObserver;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.measure.RequirementResult;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.physics.FluidModel;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;

/**
 * The convergence study of docs/physics.md ("Convergence"): strokes replayed over step rates, sub-steps and solver
 * iterations, each in its experiment's own fluid, one line per stroke and world.
 *
 * <p>Usage: {@code Convergence [--model=MODEL] WORLD,WORLD,... SUBJECT...} (MODEL: the fluid model to replay in,
 * paper or hydrodynamic; default each experiment's own) where a world is
 * {@code hz:substeps[:velocity:position][:explicit|implicit][:held|substep]}
 * (e.g. {@code 60:1:8:3}, {@code 60:8}) and a subject {@code character[/experiment]=params.csv}. Output lines:
 * {@code character experiment hz substeps physicsHz vel pos integration blown meanSpeed work objective held req=value(ok|NO)...
 * ms}, a course's waypoints as their reach times (s). Work is the joints' mechanical work over the episode (the work measure's sum, J); a course's episode ends at
 * its last waypoint, as the evaluator runs it.
 */
public final class Convergence {
  private Convergence() {}

  /** Sums the joints' work of every step. */
  private static final class WorkSum implements StepObserver {
    double work;

    @Override
    public void afterStep(Episode e) {
      work += e.swimmer().stepWork();
    }
  }

  public static void main(String[] args) {
    Path root = Paths.get(System.getProperty("swim2d.root", "")).toAbsolutePath().normalize();
    FluidModel model = null;
    if (args.length > 0 && args[0].startsWith("--model=")) {
      model = FluidModel.valueOf(args[0].substring("--model=".length()).toUpperCase(Locale.ROOT));
      args = Arrays.copyOfRange(args, 1, args.length);
    }
    List<WorldSettings> worlds = new ArrayList<>();
    for (String w : args[0].split(",")) {
      String[] f = w.split(":");
      WorldSettings s = WorldSettings.defaults().withHz(Double.parseDouble(f[0]))
          .withSubsteps(Integer.parseInt(f[1]));
      int n = f.length;
      while (n > 2 && !Character.isDigit(f[n - 1].charAt(0))) {
        String word = f[--n];
        s = word.equals("held") || word.equals("substep") ? s.withDrive(DriveUpdate.of(word))
            : s.withIntegration(Integration.of(word));
      }
      if (n > 2) {
        s = s.withVelocityIterations(Integer.parseInt(f[2])).withPositionIterations(Integer.parseInt(f[3]));
      }
      worlds.add(s);
    }
    CharacterLibrary library = CharacterLibrary.locate();
    for (int a = 1; a < args.length; a++) {
      String[] sub = args[a].split("=", 2);
      String[] ce = sub[0].split("/", 2);
      CharacterSpec c = library.load(ce[0]);
      ExperimentSpec e = c.experiment(ce.length > 1 ? ce[1] : null);
      double[] x = ParameterFile.read(root.resolve(sub[1]), c.layout()).toArray();
      for (WorldSettings w : worlds) {
        EpisodeSettings s = EpisodeSettings.of(e).withWorld(w);
        if (model != null) {
          s = s.withFluid(s.fluid().withModel(model));
        }
        WorkSum work = new WorkSum();
        long t0 = System.nanoTime();
        EpisodeResult r = new Evaluator(c, e, s).evaluate(x, e.seconds(), List.of(work));
        long ms = (System.nanoTime() - t0) / 1_000_000;
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
            "%s %s %s %d %s %d %d %s %s %.4f %.2f %.4f %s", c.id(), e.name(), num(w.hz()), w.substeps(),
            num(w.physicsHz()), w.velocityIterations(), w.positionIterations(), w.integration().key() + (w.drive() == DriveUpdate.HELD ? "" : "/" + w.drive().key()), r.blownUp() ? "BLOWN:" + r.blowUp() : "ok",
            r.meanSpeed(), work.work, r.goals().isEmpty() ? Double.NaN : r.goals().objectiveValue(),
            r.goals().isEmpty() ? "-" : r.goals().success() ? "HOLD" : "FAIL"));
        int waypoint = 0;
        for (RequirementResult q : r.goals().requirements()) {
          double v = q.value();
          if (e.isCourse() && q.name().startsWith("waypoint") && waypoint < e.path().waypoints().size()) {
            // (t - limit) / limit once reached in time: the reach time itself
            double limit = e.path().waypoints().get(waypoint++).within();
            v = v <= 0 ? limit * (1 + v) : Double.NaN;
          }
          b.append(String.format(Locale.ROOT, " %s=%.4g(%s)", q.name(), v, q.holds() ? "ok" : "NO"));
        }
        b.append(' ').append(ms).append("ms");
        System.out.println(b);
      }
    }
  }

  private static String num(double v) {
    return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
  }
}
