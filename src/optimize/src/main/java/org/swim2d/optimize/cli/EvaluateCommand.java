package org.swim2d.optimize.cli;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.StepObserver;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.spec.BodyPlan;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.ImpossibleBodyException;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.AtomicFiles;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.io.ParameterSet;
import org.swim2d.optimize.replay.Replay;
import org.swim2d.optimize.replay.Statistics;
import org.swim2d.optimize.replay.TraceWriter;
import org.swim2d.optimize.run.EvaluationRecord;
import org.swim2d.optimize.run.FluidLine;
import org.swim2d.optimize.run.StartChecks;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code evaluate <character> [<experiment>] <params.csv>}: replays a parameter file for one episode and prints
 * its cost, terms and statistics (docs/formats.md, "evaluate --json").
 */
@Command(
    name = "evaluate",
    mixinStandardHelpOptions = true,
    versionProvider = VersionInfo.class,
    sortOptions = false,
    usageHelpAutoWidth = true,
    description = {
      "Replay a parameter file for one episode; print its cost and statistics.",
      "",
      "Replays a parameter file for one episode and prints its cost (paper eq. 9), each weighted term and the "
          + "root body's statistics.",
      "",
      "The experiment is the one named, else the one the file's '# experiment:' line records (if the character "
          + "has it), else the character's default. The cost always uses that experiment's weights and goals, "
          + "summed over the simulated length (--seconds, default the experiment's episode).",
      "Reads the swim2d format and the original program's one-value-a-line format (a 24-value original "
          + "ref-trajectory human file is read by dropping its unused slots)."
    },
    footer = {"", "Examples:",
      "  swim-optimize evaluate tadpole params/tadpole.csv",
      "  swim-optimize evaluate paddle speed2 params/paddle_speed2.csv --seconds 30 --json",
      "  swim-optimize evaluate tadpole runs/tadpole-20261213-101500/params.csv --trace trace.csv"})
final class EvaluateCommand implements Callable<Integer> {
  @Spec CommandSpec spec;

  @Mixin ReplayOptions what;

  @Option(names = "--json", description = "Print one JSON object instead of the table.")
  boolean json;

  @Option(names = "--trace", paramLabel = "FILE",
      description = "Also write a per-step CSV: time, root x, y, angle, vx, vy, omega, then per joint its "
          + "angle, target and torque. FILE must not exist (it is never replaced).")
  Path trace;

  @Mixin FluidOptions fluid;

  @Mixin DebugOption debug;

  @Override
  public Integer call() {
    Replay replay = what.replay(spec, fluid);
    EpisodeSettings settings = replay.settings();
    CharacterSpec character = replay.character();
    ExperimentSpec experiment = replay.experiment();
    Path file = replay.file();
    ParameterSet params = replay.params();
    double length = what.seconds(experiment.seconds());
    StartChecks.atLeastOneStep(length, settings, what.seconds() != null, character.id() + " " + experiment.name());
    if (trace != null) {
      checkNewFile(trace, file, "--trace");
    }
    double[] x = params.toArray();
    BodyPlan plan = bodyPlan(character, params, file);
    Evaluator evaluator = new Evaluator(character, experiment, settings);
    EpisodeResult result = run(evaluator, x, length);
    PrintWriter out = spec.commandLine().getOut();
    if (json) {
      out.println(EvaluationRecord.of(character, experiment, file, settings, result, plan).toJson());
    } else {
      print(out, character, experiment, file, settings, result);
      if (character.morphology().active()) {
        printBody(out, character, plan);
      }
    }
    out.flush();
    return 0;
  }

  /**
   * The body the file's vector gives, or the one-line reason it cannot be built, naming the file, the line of the
   * slot to blame and the slot ({@code p.csv:27: body.tail2.length: 1.93 is outside its bounds [0.1, 1.5]}).
   */
  static BodyPlan bodyPlan(CharacterSpec character, ParameterSet params, Path file) {
    try {
      return character.bodyPlan(params.toArray());
    } catch (ImpossibleBodyException e) {
      throw new InputException(params.where(file, character.morphologyIndex(e.slot())) + ": " + e.getMessage(), e);
    }
  }

  private static void printBody(PrintWriter out, CharacterSpec character, BodyPlan plan) {
    double[] v = plan.values();
    List<String> names = character.morphology().names();
    for (int k = 0; k < v.length; k++) {
      out.printf("  %-22s %s%n", names.get(k), Numbers.brief(v[k]));
    }
    out.printf("  %-22s %s m², mass %s kg%n", "body area", Numbers.brief(plan.area()), Numbers.brief(plan.mass()));
  }

  private EpisodeResult run(Evaluator evaluator, double[] x, double length) {
    if (trace == null) {
      return evaluator.evaluate(x, length, List.of());
    }
    EpisodeResult[] result = new EpisodeResult[1];
    try {
      AtomicFiles.writeText(trace, w -> {
        List<StepObserver> extra = List.of(new TraceWriter(w));
        result[0] = evaluator.evaluate(x, length, extra);
      });
    } catch (UncheckedIOException e) {
      throw new InputException(e.getMessage(), e);
    }
    return result[0];
  }

  /**
   * A new output file's problems found before anything runs, so a bad path writes nothing: it must not be the
   * command's input, and must not exist (an output replaces no file: the program did not write it in this run).
   */
  static void checkNewFile(Path target, Path input, String option) {
    if (Files.isDirectory(target)) {
      throw new InputException(target + ": is a folder, expected a file name");
    }
    if (Files.exists(target)) {
      boolean same;
      try {
        same = Files.isSameFile(target, input);
      } catch (java.io.IOException e) {
        same = false;
      }
      throw new InputException(target + (same ? ": is the parameter file this command reads; " + option
          + " needs a file of its own" : ": exists; " + option + " writes a new file and never replaces one (remove "
          + "it, or choose another name)"));
    }
    checkWritable(target);
  }

  /** A target file's problems found before anything runs, so a bad path writes nothing. */
  static void checkWritable(Path target) {
    if (Files.isDirectory(target)) {
      throw new InputException(target + ": is a folder, expected a file name");
    }
    for (Path p = target.toAbsolutePath().getParent(); p != null; p = p.getParent()) {
      if (Files.exists(p)) {
        if (!Files.isDirectory(p)) {
          throw new InputException(target + ": cannot write (" + p + " is a file, not a folder)");
        }
        if (!Files.isWritable(p)) {
          throw new InputException(target + ": cannot write (" + p + " is not writable)");
        }
        return;
      }
    }
  }

  /** Seconds actually simulated: steps times dt (a blown-up episode stops early). */
  static double simulatedSeconds(EpisodeResult r, EpisodeSettings settings) {
    return r.steps() / settings.world().hz();
  }

  static void print(PrintWriter out, CharacterSpec character, ExperimentSpec experiment, Path file,
      EpisodeSettings settings, EpisodeResult r) {
    out.printf("%s %s: %s%n", character.id(), experiment.name(), file);
    out.printf("  legacy %s, %s%n", Legacy.format(settings.legacy()), FluidLine.describe(settings));
    Statistics.print(out, r, simulatedSeconds(r, settings));
  }
}
