package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.optimize.cli.DebugOption;
import org.swim2d.optimize.cli.ErrorPolicy;
import org.swim2d.optimize.cli.VersionInfo;
import org.swim2d.optimize.report.StrokePlots;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ScopeType;
import picocli.CommandLine.Spec;
import picocli.CommandLine;

/**
 * {@code swim-report.jar}: the project's documents from the sweep folders of its studies (docs/sweeps.md): the
 * paper's (docs/results.md with its figures), the corrections', the morphology's, the gallery's, the benchmark's,
 * and the bar of the swimming humans.
 *
 * <pre>
 * java -jar dist/swim-report.jar best runs/paper/tadpole_highIters        # prints the best seed's run folder
 * java -jar dist/swim-report.jar report --runs runs/paper --params params --docs docs
 * java -jar dist/swim-report.jar corrections --runs runs/corrections --out docs/data/corrections.csv
 * java -jar dist/swim-report.jar morphology --runs runs/morphology --pair tadpoleEnergy:tadpoleBody --docs docs
 * java -jar dist/swim-report.jar goal runs/bench-tadpole-highIters        # which seeds end at the 5 m goal
 * java -jar dist/swim-report.jar human-bar runs/human-repro humanFlySwim  # the bar of docs/human.md
 * java -jar dist/swim-report.jar gallery --runs runs/gallery --docs docs   # the table of docs/gallery.md
 * </pre>
 */
// INHERIT: every subcommand gets -h/--help and -V too (a required option must not make --help bad input).
@Command(name = "swim-report", scope = ScopeType.INHERIT, mixinStandardHelpOptions = true,
    versionProvider = SwimReport.Version.class,
    subcommands = {SwimReport.Best.class, SwimReport.Report.class, SwimReport.Corrections.class,
        SwimReport.Morphology.class, SwimReport.Goal.class, SwimReport.HumanBarCommand.class,
        SwimReport.Gallery.class},
    description = "The documents of the project's studies from their sweep or run folders: docs/results.md and its "
        + "figures, the corrections table, docs/morphology.md, docs/gallery.md, the benchmark's table, the swimming "
        + "bar, the pictures of docs/human.md (stroke-plots).")
public final class SwimReport implements Runnable {
  /**
   * The one error policy; the report's inputs are run folders, so a file that cannot be read or parsed
   * ({@code IOException}) and a malformed value ({@code IllegalArgumentException}) are bad input too.
   */
  static final ErrorPolicy POLICY = ErrorPolicy.alsoBadInput(IOException.class, IllegalArgumentException.class);

  @Spec CommandSpec spec;

  @Mixin DebugOption debug;

  public static void main(String[] args) {
    ErrorPolicy.exit(run(args));
  }

  /** Runs the command line; returns the exit status ({@link ErrorPolicy}: 0 ok, 2 bad input, 1 failure). */
  public static int run(String... args) {
    return execute(System.out, System.err, args);
  }

  /** The same with the given streams (tests). */
  public static int execute(java.io.PrintStream stdout, java.io.PrintStream stderr, String... args) {
    CommandLine cl = new CommandLine(new SwimReport());
    // also its own main, as it always was; here its usage line names it by its word
    CommandLine strokePlots = new CommandLine(new StrokePlots());
    strokePlots.getCommandSpec().name("stroke-plots");
    cl.addSubcommand("stroke-plots", strokePlots);
    return POLICY.execute(cl, stdout, stderr, args);
  }

  @Override
  public void run() {
    throw new ParameterException(spec.commandLine(), "name a command: "
        + String.join(", ", spec.subcommands().keySet()));
  }

  /** {@code -V}: the version lines of swim-optimize's, for swim-report. */
  public static final class Version extends VersionInfo {
    public Version() {
      super("swim-report");
    }
  }

  /** Prints the run folder of the best seed of one group folder. */
  @Command(name = "best", description = "Print the run folder of the best seed (lowest replayed cost).")
  static final class Best implements Callable<Integer> {
    @Spec CommandSpec spec;

    @Mixin DebugOption debug;

    @Parameters(paramLabel = "GROUP", description = "a <character>_<experiment> folder of seed<S> run folders")
    Path group;

    @Override
    public Integer call() throws IOException {
      spec.commandLine().getOut().println(RunGroup.read(group).best().dir());
      return 0;
    }
  }

  /** Writes docs/results.md and docs/images/. */
  @Command(name = "report", description = "Write <docs>/results.md and <docs>/images/*.png.")
  static final class Report implements Callable<Integer> {
    @Spec CommandSpec spec;

    @Mixin DebugOption debug;

    @Option(names = "--runs", required = true, description = "folder of group folders (runs/paper)")
    Path runs;

    @Option(names = "--params", defaultValue = "params", description = "curated parameter files")
    Path params;

    @Option(names = "--docs", defaultValue = "docs", description = "where results.md and images/ go")
    Path docs;

    @Option(names = "--started", description = "epoch seconds the script started: its timing is measured and kept "
        + "in <docs>/data/timing.md (without it, that file's sentence is used)")
    Long started;

    @Option(names = "--runs-seconds", description = "seconds the build and runs took")
    Long runsSeconds;

    @Option(names = "--jobs", defaultValue = "1", description = "job pool size the runs used")
    int jobs;

    @Option(names = "--no-pictures", description = "leave out the rendered strips and the GIF (tests)")
    boolean noPictures;

    @Override
    public Integer call() throws IOException {
      // Before anything is written: results.md and data/timing.md are replaced only if they are this command's.
      Own.check(docs.resolve("results.md"), ResultsDocument.TITLE, "results document", "--docs");
      if (started != null) {
        Own.check(docs.resolve("data/timing.md"), ResultsDocument.TIMING_PREFIXES, "timing sentence", "--docs");
      }
      Map<String, RunGroup> groups = ResultsDocument.byKey(RunGroup.readAll(runs));
      Path images = docs.resolve("images");
      Files.createDirectories(images);
      Figures fig = new Figures(groups, params, images, CharacterLibrary.locate());
      Map<String, String> figures = new LinkedHashMap<>();
      for (String family : List.of("speed", "energy", "orientation")) {
        put(figures, "x-" + family, fig.paddleTraces(family));
      }
      put(figures, "seeds", fig.paddleSeeds(OriginalFacts.load()));
      if (!noPictures) {
        put(figures, "fig5", fig.figureFive());
        put(figures, "tadpole", fig.tadpoleIterations());
        put(figures, "human", fig.humanStroke("humanFlyRefTraj"));
        put(figures, "humanTime", fig.humanStroke("humanFlyTimePhase"));
        put(figures, "gif", fig.tadpoleGif());
      }
      Map<String, String> convergence = fig.convergence();
      List<CorrectionTable.Row> corrections = CorrectionTable.read(docs.resolve("data/corrections.csv"));
      Path timingFile = docs.resolve("data/timing.md");
      String timing;
      if (started != null) {
        timing = timing(groups);
        Files.createDirectories(timingFile.getParent());
        Files.writeString(timingFile, timing + "\n");
      } else if (Files.isRegularFile(timingFile)) {
        timing = Files.readString(timingFile).strip();
      } else {
        timing = timing(groups);
      }
      ResultsDocument doc = new ResultsDocument(groups, OriginalFacts.load(),
          Commentary.read(docs.resolve("data/commentary.md")), params);
      Files.writeString(docs.resolve("results.md"), doc.render(new ResultsDocument.Inputs(runs.toString(), timing,
          figures, convergence, corrections)));
      spec.commandLine().getOut().println("wrote " + docs.resolve("results.md") + " and "
          + (figures.size() + convergence.size()) + " figures in " + images);
      return 0;
    }

    private String timing(Map<String, RunGroup> groups) {
      int runsCount = groups.values().stream().mapToInt(g -> g.runs().size()).sum();
      String s = runsCount + " optimizer runs in " + groups.size() + " groups, on "
          + Runtime.getRuntime().availableProcessors() + " cores, a pool of " + jobs + " jobs (`--threads 1` each)";
      if (started != null) {
        long total = Instant.now().getEpochSecond() - started;
        s = "Time: the script took " + minutes(total) + " up to this report (" + s
            + (runsSeconds != null ? "; building and running took " + minutes(runsSeconds) : "") + ").";
      } else {
        s = "Runs: " + s + ".";
      }
      return s;
    }

    private static String minutes(long seconds) {
      return String.format(Locale.ROOT, "%d min %02d s", seconds / 60, seconds % 60);
    }

    private static void put(Map<String, String> m, String key, String file) {
      if (file != null) {
        m.put(key, file);
      }
    }
  }

  /** Prints the morphology comparison and writes it into docs/morphology.md with its pictures. */
  @Command(name = "morphology",
      description = {"Compare fixed and free bodies; write docs/morphology.md.", "",
        "Fixed body against free body, seed by seed: print the comparison and "
      + "write it into <docs>/morphology.md (between its markers) with the pictures in <docs>/images/."})
  static final class Morphology implements Callable<Integer> {
    @Spec CommandSpec spec;

    @Mixin DebugOption debug;

    @Option(names = "--runs", required = true, description = "folder of <character>_default/seed<S>/ run folders")
    Path runs;

    @Option(names = "--pair", required = true, paramLabel = "FIXED:FREE",
        description = "a fixed-body character and its free-body twin, e.g. tadpoleEnergy:tadpoleBody (repeatable)")
    List<String> pairs;

    @Option(names = "--docs", defaultValue = "docs", description = "where morphology.md and images/ are")
    Path docs;

    @Option(names = "--no-pictures", description = "leave out the pictures (tests)")
    boolean noPictures;

    @Override
    public Integer call() throws IOException {
      List<MorphologyReport.Pair> p = pairs.stream().map(MorphologyReport.Pair::parse).toList();
      String block = new MorphologyReport(CharacterLibrary.locate(), runs, docs.resolve("images"), !noPictures)
          .render(p);
      MorphologyReport.writeInto(docs.resolve("morphology.md"), block);
      spec.commandLine().getOut().print(block);
      spec.commandLine().getOut().println("wrote " + docs.resolve("morphology.md"));
      return 0;
    }
  }

  /** Writes the gallery table, its failures and pictures into docs/gallery.md (between its markers). */
  @Command(name = "gallery",
      description = {"Tabulate the gallery sweep; write docs/gallery.md.", "",
        "The gallery sweep in a table: per creature its successes, time and "
      + "evaluations to success, speed and work, the seeds that failed and why, a GIF and a strip of its best seed; "
      + "printed and written into <docs>/gallery.md (between its markers), the pictures into <docs>/images/."})
  static final class Gallery implements Callable<Integer> {
    @Spec CommandSpec spec;

    @Mixin DebugOption debug;

    @Option(names = "--runs", required = true, description = "a sweep folder collected by swim-optimize collect")
    Path runs;

    @Option(names = "--docs", defaultValue = "docs", description = "where gallery.md and images/ are")
    Path docs;

    @Option(names = "--no-pictures", description = "leave out the pictures (tests)")
    boolean noPictures;

    @Override
    public Integer call() throws IOException {
      GalleryReport report = new GalleryReport(CharacterLibrary.locate());
      String block = report.render(runs, report.read(runs), noPictures ? null : docs.resolve("images"));
      MorphologyReport.writeInto(docs.resolve("gallery.md"), GalleryReport.BEGIN, GalleryReport.END, block);
      spec.commandLine().getOut().print(block);
      spec.commandLine().getOut().println("wrote " + docs.resolve("gallery.md"));
      return 0;
    }
  }

  /** Writes docs/data/corrections.csv from groups run with and without a legacy switch. */
  @Command(name = "corrections", description = "Median costs with and without each legacy switch, as CSV.")
  static final class Corrections implements Callable<Integer> {
    @Spec CommandSpec spec;

    @Mixin DebugOption debug;

    @Option(names = "--runs", required = true, description = "folder of group folders (runs/corrections)")
    Path runs;

    @Option(names = "--out", required = true, description = "the CSV to write (docs/data/corrections.csv)")
    Path out;

    @Override
    public Integer call() throws IOException {
      Own.check(out, List.of(CorrectionTable.HEADER), "corrections table", "--out");
      List<CorrectionTable.Row> rows = CorrectionTable.rows(ResultsDocument.byKey(RunGroup.readAll(runs)));
      CorrectionTable.write(rows, out);
      spec.commandLine().getOut().println("wrote " + out + " (" + rows.size() + " rows)");
      return 0;
    }
  }

  /** Prints the benchmark table of a sweep of one experiment: which seeds end at the goal. */
  @Command(name = "goal",
      description = {"Check each seed of a sweep against a goal distance.", "",
        "Seed by seed: replayed cost, final x, mean speed, the optimizer's wall "
      + "time, and whether the run ends within --within m of the goal --x; then how many do (the sweep "
      + "sweeps/tadpole-highiters.json, scripts/tadpole-highiters.sh)."})
  static final class Goal implements Callable<Integer> {
    @Spec CommandSpec spec;

    @Mixin DebugOption debug;

    @Parameters(paramLabel = "DIR", description = "a sweep folder (collected or not) or a folder of group folders")
    Path runs;

    @Option(names = "--x", defaultValue = "5", paramLabel = "M", description = "the goal, m (default 5)")
    double x;

    @Option(names = "--within", defaultValue = "0.01", paramLabel = "M",
        description = "how close to the goal a run must end, m (default 0.01)")
    double within;

    @Override
    public Integer call() throws IOException {
      if (!Double.isFinite(x) || !(within >= 0) || Double.isInfinite(within)) {
        throw new org.swim2d.control.base.InputException("--x must be finite and --within finite and >= 0");
      }
      spec.commandLine().getOut().print(GoalTable.render(RunGroup.readAll(runs), x, within));
      spec.commandLine().getOut().flush();
      return 0;
    }
  }

  /** Checks the bar a swimming human must meet, for each run folder of DIR. */
  @Command(name = "human-bar",
      description = {"Check swimming humans against the bar of docs/human.md.", "",
        "Replays DIR/<character>/params.csv for 10 s in the default fluid and "
      + "eight others and checks the bar of docs/human.md, PASS/FAIL per criterion. Exit status 0 only if every "
      + "criterion passes, 1 if one fails, 2 bad input."})
  static final class HumanBarCommand implements Callable<Integer> {
    @Spec CommandSpec spec;

    @Mixin DebugOption debug;

    @Parameters(index = "0", paramLabel = "DIR", description = "a folder of <character>/params.csv (run folders)")
    Path dir;

    @Parameters(index = "1..*", arity = "0..*", paramLabel = "CHARACTER",
        description = "the characters to check (default: every folder of DIR with a params.csv)")
    List<String> characters = new java.util.ArrayList<>();

    @Override
    public Integer call() throws IOException {
      List<String> which = characters;
      if (which.isEmpty()) {
        try (java.util.stream.Stream<Path> s = Files.list(dir)) {
          which = s.filter(p -> Files.isRegularFile(p.resolve("params.csv"))).map(p -> p.getFileName().toString())
              .sorted().toList();
        }
        if (which.isEmpty()) {
          throw new org.swim2d.control.base.InputException(dir + ": no <character>/params.csv in it");
        }
      }
      for (String c : which) {
        Path params = dir.resolve(c).resolve("params.csv");
        if (!Files.isRegularFile(params)) {
          throw new org.swim2d.control.base.InputException(params + ": no such file");
        }
      }
      java.io.PrintWriter out = spec.commandLine().getOut();
      int fails = 0;
      for (String c : which) {
        for (HumanBar.Result r : HumanBar.check(c, dir.resolve(c).resolve("params.csv"), HumanBar::evaluate)) {
          out.println(r.line());
          fails += r.pass() ? 0 : 1;
        }
      }
      out.println("== " + fails + " criteria failed");
      return fails == 0 ? 0 : 1;
    }
  }
}
