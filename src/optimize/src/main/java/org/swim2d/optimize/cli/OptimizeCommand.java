package org.swim2d.optimize.cli;

import java.io.PrintStream;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.swim2d.optimize.launch.Optimization;
import org.swim2d.optimize.launch.OptimizationRequest;
import org.swim2d.optimize.setting.Setting;
import org.swim2d.optimize.setting.SettingValues;
import org.swim2d.search.SearchListener;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;
import picocli.CommandLine.Spec;

/**
 * {@code optimize <character> [<experiment>...]}: optimizes each character-experiment pair with CMA-ES into its
 * run folder. The top-level {@link SwimOptimize} is the same command under its bare form
 * ({@code swim-optimize tadpole}), kept as an alias.
 */
@Command(
    name = "optimize",
    mixinStandardHelpOptions = true,
    versionProvider = VersionInfo.class,
    sortOptions = false,
    usageHelpAutoWidth = true,
    description = {
      "Optimize characters' controllers with CMA-ES, one run folder per pair.",
      "",
      "Optimizes the controller of a 2-D swimmer with CMA-ES (Humberston 2011, paper eq. 9 as the cost).",
      "",
      "Words after the command are characters and experiments: the first is a character (an ID from "
          + "characters/ or a path to a .json file); a later word that names a character starts a new group, "
          + "unless the current character has an experiment of that name; the other words are experiments of "
          + "the current character (none: its default experiment). All pairs run in parallel.",
      "",
      "Each pair writes a run folder: runs/<character>[_<experiment>]-<yyyyMMdd-HHmmss>/ in the working "
          + "directory, or --out DIR (DIR is the run folder itself; with several pairs, DIR/<character>"
          + "[_<experiment>]/). It holds params.csv (the best vector), history.csv, run.json and "
          + "convergence.png. Nothing is written to params/: that folder holds curated files, copied there "
          + "by hand or by scripts.",
      "",
      "Search settings default to the experiment's (the original's: start 0.05 everywhere, sigma 0.2, "
          + "population 4 + floor(3 ln n), diagonal covariance, the experiment's iteration cap and stop "
          + "cost), run by Hansen's CMA-ES 0.99.40 as the original did. The result is bit-identical for a given "
          + "seed whatever --threads is. The run folder is a checkpoint after every generation: after Ctrl-C "
          + "(run.json: interrupted) or a kill, --resume DIR continues the run to the same result."
    },
    footer = {"", "Examples:",
      "  swim-optimize optimize tadpole",
      "      the tadpole's default experiment (300 iterations), seed 1",
      "  swim-optimize optimize paddle speed1 speed2 speed3 --seed 7",
      "      three experiments in parallel",
      "  swim-optimize optimize paddle speed2 tadpole highIters --out runs/both",
      "      two characters in parallel, into runs/both/paddle_speed2 and runs/both/tadpole_highIters",
      "  swim-optimize optimize tadpole highIters --restarts 4 --ipop --out runs/t4",
      "  swim-optimize optimize --resume runs/t4",
      "      continue an interrupted run",
      "",
      "Exit status: 0 ok, 1 internal error, 2 bad input (nothing written), 130 interrupted."})
class OptimizeCommand implements Callable<Integer> {
  static final int MAX_THREADS = OptimizationRequest.MAX_THREADS;

  /**
   * Sees every search after the run folder's journal ({@link Optimization#run(PrintWriter, PrintStream,
   * SearchListener)}). Nothing in the product sets it: a test's main sets it to pause a real process at a chosen
   * generation and kill it there, a step count instead of a clock (InterruptResumeTest).
   */
  static volatile SearchListener watcher = SearchListener.NONE;

  @Spec CommandSpec spec;

  /**
   * The raw streams, for the progress display (picocli's writers wrap the same ones): this command's own as the
   * top-level command, else the top-level command's.
   */
  private final PrintStream stdout;
  private final PrintStream stderr;

  @ParentCommand SwimOptimize parent;

  /** The {@code optimize} subcommand, made by picocli: its streams are the top-level command's. */
  OptimizeCommand() {
    this(null, null);
  }

  OptimizeCommand(PrintStream stdout, PrintStream stderr) {
    this.stdout = stdout;
    this.stderr = stderr;
  }

  PrintStream stderr() {
    return parent != null ? parent.stderr() : stderr;
  }

  @Parameters(arity = "0..*", paramLabel = "<character> [<experiment>...]",
      hideParamSyntax = true,
      description = "What to optimize, e.g. 'tadpole', 'paddle speed1 speed2', 'paddle speed2 tadpole highIters'.")
  List<String> words = new ArrayList<>();

  /** The table's search settings ({@link Setting}): strategy, budget, restarts, start, stop cost, seed. */
  @Mixin SearchOptions search;

  @Option(names = "--max-seconds", order = SettingOptions.ORDER + 50, paramLabel = "S",
      description = "Wall-time budget of the whole search, checked at each generation; not reproducible. Default "
          + "none.")
  Double maxSeconds;

  @Option(names = "--threads", order = SettingOptions.ORDER + 51, paramLabel = "T",
      description = "Worker threads, >= 1 (default: all cores), shared by the pairs, their restarts and the "
          + "candidates of each generation. Does not change results.")
  Integer threads;

  @Option(names = "--out", order = SettingOptions.ORDER + 52, paramLabel = "DIR",
      description = "Run folder (created if missing; must not hold a run already). With several pairs, the "
          + "parent of one folder per pair.")
  Path out;

  @Option(names = "--quiet", order = SettingOptions.ORDER + 53, description = "No progress display; print only the results.")
  boolean quiet;

  @Option(names = "--resume", order = SettingOptions.ORDER + 54, paramLabel = "DIR",
      description = "Continue the run in DIR (after Ctrl-C or a kill) with the settings of DIR/run.json: "
          + "completed restarts are kept, an interrupted one continues from its last complete generation (Commons "
          + "Math: from its seed); the result equals the uninterrupted run's. Only --threads and --quiet may be "
          + "given with it.")
  Path resume;

  @Mixin FluidOptions fluid;

  @Mixin DebugOption debug;

  @Override
  public Integer call() {
    return Optimization.of(request()).run(out(), stderr(), watcher);
  }

  /** What the words and options ask for, as a value the optimizer runs without this command. */
  OptimizationRequest request() {
    return new OptimizationRequest(words, SettingValues.copyOf(search.values(), fluid.values()), maxSeconds,
        threads, out, resume, quiet);
  }

  PrintWriter out() {
    return spec.commandLine().getOut();
  }

  PrintWriter err() {
    return spec.commandLine().getErr();
  }

  static int range(String option, int v, int min, int max) {
    return OptimizationRequest.range(option, v, min, max);
  }
}
