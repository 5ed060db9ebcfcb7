package org.swim2d.optimize.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Messages;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.optimize.io.InputPaths;
import org.swim2d.optimize.launch.LocalSweep;
import org.swim2d.optimize.launch.Optimization;
import org.swim2d.optimize.launch.TaskCommands;
import org.swim2d.optimize.launch.TaskRun;
import org.swim2d.optimize.run.RunMatch;
import org.swim2d.optimize.run.Versions;
import org.swim2d.optimize.sweep.SweepFolder;
import org.swim2d.optimize.sweep.SweepKey;
import org.swim2d.optimize.sweep.SweepSpec;
import org.swim2d.optimize.sweep.SweepTask;
import org.swim2d.search.SearchSettings;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code sweep SPEC.json [--list | --count | --out DIR [--task I|auto]]}: a study of many runs (docs/sweeps.md).
 * Every task is one call of the optimize command into its own run folder under DIR; {@code --task} runs one (a
 * job array's element), without it every task not yet completed runs here, one child JVM per task.
 */
@Command(
    name = "sweep",
    mixinStandardHelpOptions = true,
    versionProvider = VersionInfo.class,
    sortOptions = false,
    usageHelpAutoWidth = true,
    description = {
      "Run a study of many optimizations from a sweep spec.",
      "",
      "Runs a study of many optimizations: the tasks of a sweep spec (docs/authoring.md, docs/sweeps.md), each "
          + "the optimize command into its own run folder DIR/<cell>/seed<S>/, then the replay of its best "
          + "vector (eval.json).",
      "",
      "Without --task, every task not yet completed runs on this machine, as many at once as there are "
          + "threads (one JVM each). A second call skips completed tasks, resumes interrupted ones "
          + "(--resume) and starts the others afresh. DIR records the spec (sweep.json) and refuses another. "
          + "Every task folder is checked against its task first (character file, every setting, engine, "
          + "version): a run of other settings is refused (--rerun-stale: run afresh beside it). One local sweep "
          + "per folder at a time; a task another process runs is left to it.",
      "With --task I only task I runs, in this process: the element of a job array (--task auto reads "
          + "SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX). Tasks write only their own folders, so any number "
          + "may run at once on a shared filesystem; the results do not depend on how they are spread.",
      "Then: swim-optimize collect DIR."
    },
    footer = {"", "Examples:",
      "  swim-optimize sweep sweeps/example.json --list",
      "  swim-optimize sweep sweeps/example.json --out runs/example",
      "  swim-optimize sweep sweeps/example.json --count          # the job array's size",
      "  swim-optimize sweep sweeps/example.json --out /shared/example --task auto",
      "",
      "Exit status: 0 every task completed, 1 a task failed (or another process runs one), 2 bad input or a "
          + "refusal (nothing written: a task whose folder holds a run of other settings, a folder of other files, "
          + "another sweep or process running it), 130 interrupted."})
final class SweepCommand implements Callable<Integer> {
  /**
   * The main class of each child JVM of a local sweep. Nothing in the product changes it: a test's main sets it so
   * that children pause at a chosen generation (SweepTasksTest), a step count instead of a clock.
   */
  static volatile String childMain = SwimOptimize.class.getName();

  @Spec CommandSpec spec;

  @Parameters(index = "0", paramLabel = "SPEC.json", description = "The sweep spec (docs/authoring.md).")
  Path specFile;

  @Option(names = "--list", description = "Print every task: ID, name and the optimize command it runs.")
  boolean list;

  @Option(names = {"--count", "--tasks"},
      description = "Print the number of tasks (a job array's size; --tasks is the old spelling).")
  boolean count;

  @Option(names = "--out", paramLabel = "DIR", description = "The sweep folder: run the tasks into it.")
  Path out;

  @Option(names = "--task", paramLabel = "I|auto",
      description = "Run task I only (0-based), or 'auto': I from SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX.")
  String task;

  @Option(names = "--threads", paramLabel = "T",
      description = "Cores to use (default: all). Without --task: that many tasks at once, each with "
          + "T / tasks threads; with --task: the task's --threads. Does not change results.")
  Integer threads;

  @Option(names = "--rerun-stale",
      description = "A task whose folder holds a run of other settings (another character file, option or "
          + "version) is refused; with this, that folder is moved aside to seed<S>.stale-<k>/ and the task runs "
          + "afresh.")
  boolean rerunStale;

  @Mixin DebugOption debug;

  @Override
  public Integer call() {
    int modes = (list ? 1 : 0) + (count ? 1 : 0) + (out != null ? 1 : 0);
    if (modes != 1) {
      throw new ParameterException(spec.commandLine(), "give one of --list, --count and --out DIR");
    }
    if (task != null && out == null) {
      throw new ParameterException(spec.commandLine(), "--task needs --out DIR");
    }
    int cores = threads == null ? SearchSettings.defaultThreads()
        : SwimOptimize.range("--threads", threads, 1, SwimOptimize.MAX_THREADS);
    InputPaths.existingFile("a sweep spec", specFile.toString());
    SweepSpec sweep = SweepSpec.read(specFile, CharacterLibrary.locate(), planCheck());
    PrintWriter o = spec.commandLine().getOut();
    if (count) {
      o.println(sweep.tasks().size());
      return 0;
    }
    if (list) {
      o.printf("sweep %s: %d tasks in %d cells (%s)%n", sweep.name(), sweep.tasks().size(), sweep.cells().size(),
          sweep.file());
      int width = sweep.tasks().stream().mapToInt(t -> t.name().length()).max().orElse(0);
      int idWidth = Integer.toString(sweep.tasks().size() - 1).length();
      for (SweepTask t : sweep.tasks()) {
        o.printf("%" + idWidth + "d  %-" + width + "s  swim-optimize %s%n", t.id(), t.name(),
            String.join(" ", t.optimizeArguments()));
      }
      return 0;
    }
    if (task != null) {
      SweepTask t = sweep.task(taskIndex(task, System.getenv()));
      SweepFolder.prepare(out, sweep);
      return TaskRun.run(t, out, cores, rerunStale, commands(), o, spec.commandLine().getErr());
    }
    SweepFolder.prepare(out, sweep);
    return new LocalSweep(sweep, specFile, out, cores, rerunStale, o, commands()).run();
  }

  /** swim-optimize as the tasks run it: in this process, the run each must hold, the children's main. */
  private static TaskCommands commands() {
    return new TaskCommands(SwimOptimize::execute, SweepCommand::expected, childMain);
  }

  /** The task of {@code --task}: a number, or {@code auto} from the scheduler's environment. */
  static int taskIndex(String task, Map<String, String> env) {
    String value = task;
    String from = "--task";
    if (task.equals("auto")) {
      for (String var : List.of("SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX")) {
        String v = env.get(var);
        if (v != null && !v.isBlank()) {
          value = v.trim();
          from = var;
          break;
        }
      }
      if (value.equals("auto")) {
        throw new InputException("--task auto: neither SLURM_ARRAY_TASK_ID (a Slurm job array) nor "
            + "JOB_COMPLETION_INDEX (a Kubernetes Indexed Job) is set; give --task I");
      }
    }
    try {
      return Integer.parseInt(value);
    } catch (NumberFormatException e) {
      throw new InputException(from + " must be a task number or 'auto', was '" + value + "'");
    }
  }

  /**
   * Each cell checked by the optimize command's own planning (seeds do not change what it accepts), so a spec
   * the optimizer would refuse is refused before anything runs.
   */
  static SweepSpec.TaskCheck planCheck() {
    Set<Map<SweepKey, String>> checked = new HashSet<>();
    return t -> {
      Map<SweepKey, String> cell = new java.util.TreeMap<>(t.values());
      cell.remove(SweepKey.SEED);
      if (!checked.add(cell)) {
        return;
      }
      plan(t);
    };
  }

  /** The optimize command's plan of task {@code t}, as the task would run it now (nothing is written). */
  private static Optimization.Job plan(SweepTask t) {
    List<String> args = new java.util.ArrayList<>(t.optimizeArguments());
    args.addAll(List.of("--threads", "1", "--quiet"));
    CommandLine cl = SwimOptimize.commandLine(System.out, System.err);
    try {
      cl.parseArgs(args.toArray(new String[0]));
    } catch (ParameterException e) {
      throw new InputException(Messages.oneLine(e.getMessage()));
    }
    return Optimization.plan(((SwimOptimize) cl.getCommand()).request()).jobs().get(0);
  }

  /**
   * What the run in task {@code t}'s folder must be: the subject and search settings the optimize command plans
   * for it now (the character file as it is now, every setting, the engine) and this build's versions.
   */
  static RunMatch expected(SweepTask t) {
    Optimization.Job job = plan(t);
    return new RunMatch(job.record().subject(), job.search(), Versions.all());
  }
}
