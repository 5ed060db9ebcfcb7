package org.swim2d.report;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.Color;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.ToDoubleFunction;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.BodyPlan;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.gui.SwimGui;
import org.swim2d.optimize.io.ParameterFile;

/**
 * The comparison of scripts/morphology.sh: for each pair of characters, the fixed body and the same creature with
 * body slots, optimized with the same experiment, budget and seeds, the costs, energies and speeds seed by seed,
 * the bodies that were found, and the pictures (the bodies at rest beside the file's, a strip of the best of each
 * swimming side by side, a GIF of the best free body). Everything comes from the run folders and their
 * {@code eval.json}.
 */
final class MorphologyReport {
  /** Marks the generated part of docs/morphology.md. */
  public static final String BEGIN = "<!-- morphology.sh: generated from here -->";
  public static final String END = "<!-- morphology.sh: generated up to here -->";

  private static final ObjectMapper JSON = new ObjectMapper();
  private static final Color FIXED = TraceChart.COLORS[0];
  private static final Color FREE = TraceChart.COLORS[1];

  /**
   * A pair: the fixed-body character and its free-body twin.
   *
   * @param fixed id of the fixed-body character
   * @param free id of the character whose body slots are free
   */
  public record Pair(String fixed, String free) {
    /** {@code tadpoleEnergy:tadpoleBody}. */
    public static Pair parse(String text) {
      int colon = text.indexOf(':');
      if (colon <= 0 || colon == text.length() - 1) {
        throw new IllegalArgumentException("a pair is FIXED:FREE (two character ids), was '" + text + "'");
      }
      return new Pair(text.substring(0, colon), text.substring(colon + 1));
    }
  }

  private final CharacterLibrary library;
  private final Path runs;
  private final Path images;
  private final boolean pictures;

  /**
   * @param runs the folder of {@code <character>_default/seed<S>/} run folders
   * @param images where the pictures go
   * @param pictures false leaves the pictures out (tests)
   */
  public MorphologyReport(CharacterLibrary library, Path runs, Path images, boolean pictures) {
    this.library = library;
    this.runs = runs;
    this.images = images;
    this.pictures = pictures;
  }

  /** The Markdown of every pair (and the pictures, written on the way). */
  public String render(List<Pair> pairs) throws IOException {
    StringBuilder md = new StringBuilder();
    md.append(BEGIN).append("\n\n");
    md.append("Written by `scripts/morphology.sh` (`swim-report morphology --runs ").append(runs)
        .append("`); every number below is from the run folders and the `evaluate --json` of their best vectors.\n");
    for (Pair p : pairs) {
      md.append("\n").append(pair(p));
    }
    md.append("\n").append(END).append("\n");
    return md.toString();
  }

  private String pair(Pair pair) throws IOException {
    RunGroup fixed = RunGroup.read(runs.resolve(pair.fixed() + "_default"));
    RunGroup free = RunGroup.read(runs.resolve(pair.free() + "_default"));
    CharacterSpec fc = library.load(pair.fixed());
    CharacterSpec bc = library.load(pair.free());
    ExperimentSpec e = bc.experiment(null);
    RunFacts ff = RunFacts.read(fixed.runs().get(0).dir());
    RunFacts bf = RunFacts.read(free.runs().get(0).dir());
    StringBuilder md = new StringBuilder();
    md.append("### ").append(pair.free()).append(" against ").append(pair.fixed()).append("\n\n");
    md.append(String.format(Locale.ROOT, "Experiment: %s. `%s`: %d parameters, `%s`: %d (%s). Budget: %d "
            + "evaluations a run for `%s` (population %d, %d iterations), %d for `%s` (population %d, %d "
            + "iterations); search `%s`; seeds %s.%n%n",
        e.description(), pair.fixed(), fc.layout().size(), pair.free(), bc.layout().size(),
        String.join(", ", bc.morphology().names()), ff.evaluations, pair.fixed(), ff.population, ff.iterations,
        bf.evaluations, pair.free(), bf.population, bf.iterations, bf.strategy, seeds(fixed, free)));
    md.append("| seed | cost, fixed body | cost, free body | energy (N·m), fixed | energy, free | mean speed (m/s), "
        + "fixed | mean speed, free | final x (m), fixed | final x, free |\n");
    md.append("|---|---|---|---|---|---|---|---|---|\n");
    int wins = 0;
    int n = Math.min(fixed.runs().size(), free.runs().size());
    for (int k = 0; k < n; k++) {
      Evaluation a = fixed.runs().get(k).evaluation();
      Evaluation b = free.runs().get(k).evaluation();
      if (b.cost() < a.cost()) {
        wins++;
      }
      md.append("| ").append(fixed.runs().get(k).seed()).append(" | ").append(Numbers.format(a.cost()))
          .append(" | ").append(bold(Numbers.format(b.cost()), b.cost() < a.cost())).append(" | ")
          .append(Numbers.format(a.energy())).append(" | ").append(Numbers.format(b.energy())).append(" | ")
          .append(Numbers.format(a.meanSpeed())).append(" | ").append(Numbers.format(b.meanSpeed())).append(" | ")
          .append(Numbers.format(a.finalX())).append(" | ").append(Numbers.format(b.finalX())).append(" |\n");
    }
    Summary fc1 = fixed.summary(Evaluation::cost);
    Summary bc1 = free.summary(Evaluation::cost);
    Summary fe = fixed.summary(Evaluation::energy);
    Summary be = free.summary(Evaluation::energy);
    md.append("| median | ").append(Numbers.format(fc1.median())).append(" | ").append(Numbers.format(bc1.median()))
        .append(" | ").append(Numbers.format(fe.median())).append(" | ").append(Numbers.format(be.median()))
        .append(" | ").append(Numbers.format(fixed.summary(Evaluation::meanSpeed).median())).append(" | ")
        .append(Numbers.format(free.summary(Evaluation::meanSpeed).median())).append(" | ")
        .append(Numbers.format(fixed.summary(Evaluation::finalX).median())).append(" | ")
        .append(Numbers.format(free.summary(Evaluation::finalX).median())).append(" |\n\n");
    md.append(String.format(Locale.ROOT, "**The free body has the lower cost in %d of %d seeds**: median %s against "
            + "%s (%s), median energy %s N·m against %s (%s). Penalised evaluations per run (impossible bodies "
            + "and blow-ups together): `%s` %s of %d, `%s` %s of %d.%n%n",
        wins, n, Numbers.format(bc1.median()), Numbers.format(fc1.median()), change(bc1.median(), fc1.median()),
        Numbers.format(be.median()), Numbers.format(fe.median()), change(be.median(), fe.median()), pair.free(),
        penalised(free), bf.evaluations, pair.fixed(), penalised(fixed), ff.evaluations));
    md.append(bodies(bc, free));
    if (pictures) {
      md.append(pictures(pair, fixed, free, bc));
    }
    return md.toString();
  }

  private static String penalised(RunGroup g) throws IOException {
    List<String> p = new ArrayList<>();
    for (SeedRun r : g.runs()) {
      p.add(Long.toString(RunFacts.read(r.dir()).penalised));
    }
    return String.join(", ", p);
  }

  private static String seeds(RunGroup a, RunGroup b) {
    return a.seeds().equals(b.seeds()) ? a.seeds().toString().replaceAll("[\\[\\]]", "")
        : a.seeds() + " and " + b.seeds();
  }

  private static String bold(String s, boolean b) {
    return b ? "**" + s + "**" : s;
  }

  private static String change(double now, double before) {
    return String.format(Locale.ROOT, "%+.1f %%", 100 * (now - before) / Math.abs(before));
  }

  /** The body slots' values of each seed's best vector, as built, beside the file's. */
  private String bodies(CharacterSpec c, RunGroup free) {
    List<String> names = c.morphology().names();
    List<BodyPlan> plans = new ArrayList<>();
    for (SeedRun r : free.runs()) {
      plans.add(c.bodyPlan(ParameterFile.read(r.params(), c.layout()).toArray()));
    }
    StringBuilder md = new StringBuilder("The bodies found (each seed's best vector, as built):\n\n| slot | file |");
    for (SeedRun r : free.runs()) {
      md.append(" seed ").append(r.seed()).append(" |");
    }
    md.append("\n|---|---|").append("---|".repeat(free.runs().size())).append("\n");
    for (int k = 0; k < names.size(); k++) {
      md.append("| `").append(names.get(k)).append("` | ")
          .append(Numbers.format(c.morphology().slots().get(k).fileValue())).append(" |");
      for (BodyPlan p : plans) {
        md.append(" ").append(Numbers.format(p.values()[k])).append(" |");
      }
      md.append("\n");
    }
    BodyPlan file = BodyPlan.of(c.bodies(), c.joints());
    row(md, "total area (m²)", file.area(), plans, BodyPlan::area);
    row(md, "total mass (kg)", file.mass(), plans, BodyPlan::mass);
    return md.append("\n").toString();
  }

  private static void row(StringBuilder md, String label, double file, List<BodyPlan> plans,
      ToDoubleFunction<BodyPlan> what) {
    md.append("| ").append(label).append(" | ").append(total(file)).append(" |");
    for (BodyPlan p : plans) {
      md.append(" ").append(total(what.applyAsDouble(p))).append(" |");
    }
    md.append("\n");
  }

  /** A total, to 6 significant digits (held totals must read as held). */
  private static String total(double v) {
    return String.format(Locale.ROOT, "%.6g", v);
  }

  private String pictures(Pair pair, RunGroup fixed, RunGroup free, CharacterSpec c) throws IOException {
    List<BodyGallery.Row> rows = new ArrayList<>();
    rows.add(new BodyGallery.Row("file's body\n(" + pair.fixed() + ")", BodyPlan.of(c.bodies(), c.joints()),
        FIXED));
    for (SeedRun r : free.runs()) {
      rows.add(new BodyGallery.Row("seed " + r.seed() + "\ncost " + Numbers.format(r.evaluation().cost())
          + "\nenergy " + Numbers.format(r.evaluation().energy()),
          c.bodyPlan(ParameterFile.read(r.params(), c.layout()).toArray()), FREE));
    }
    String bodies = "morphology-" + pair.free() + "-bodies.png";
    new BodyGallery(900, 90).write(pair.free() + ": the file's body (top) and the body of each seed's best vector",
        rows, images.resolve(bodies));

    SeedRun a = fixed.best();
    SeedRun b = free.best();
    String strip = "morphology-" + pair.free() + "-strip.png";
    new SceneStrip(library, 900, 230).write(String.format(Locale.ROOT, "%s seed %d (red, cost %s) and %s seed %d "
            + "(green, cost %s): the best of each", pair.fixed(), a.seed(), Numbers.format(a.evaluation().cost()),
            pair.free(), b.seed(), Numbers.format(b.evaluation().cost())),
        List.of(new SceneStrip.Part(pair.fixed(), "default", a.params(), FIXED, pair.fixed()),
            new SceneStrip.Part(pair.free(), "default", b.params(), FREE, pair.free())),
        new double[] {0, 2.5, 5, 7.5, 10}, images.resolve(strip));

    String gif = "morphology-" + pair.free() + ".gif";
    Files.deleteIfExists(images.resolve(gif)); // the report's own picture of an earlier call: render never replaces
    int status = SwimGui.render(pair.free(), b.params().toString(), "--out", images.resolve(gif).toString(),
        "--width", "480", "--height", "200", "--fps", "8", "--no-hud");
    if (status != 0) {
      throw new IOException("render " + gif + " failed with status " + status);
    }
    String dir = images.getFileName().toString();
    return "![" + pair.free() + " bodies](" + dir + "/" + bodies + ")\n\n"
        + "![" + pair.free() + " against " + pair.fixed() + "](" + dir + "/" + strip + ")\n\n"
        + "![" + pair.free() + " seed " + b.seed() + " swimming](" + dir + "/" + gif + ")\n";
  }

  /** Replaces the generated part of {@code doc} (or appends it) with {@code block}, through a temporary file. */
  public static void writeInto(Path doc, String block) throws IOException {
    writeInto(doc, BEGIN, END, block);
  }

  /**
   * Writes {@code block} into {@code doc} in place of the text from {@code begin} to {@code end} (the markers the
   * block carries), or appends it; atomically, through a temporary file beside it.
   */
  static void writeInto(Path doc, String begin, String end, String block) throws IOException {
    String text = Files.isRegularFile(doc) ? Files.readString(doc) : "";
    int b = text.indexOf(begin);
    int e = text.indexOf(end);
    String out;
    if (b >= 0 && e > b) {
      out = text.substring(0, b) + block.strip() + text.substring(e + end.length());
    } else {
      out = text + (text.isEmpty() || text.endsWith("\n") ? "" : "\n") + block;
    }
    Path tmp = doc.resolveSibling(doc.getFileName() + ".tmp");
    Files.createDirectories(doc.toAbsolutePath().getParent());
    Files.writeString(tmp, out);
    Files.move(tmp, doc, java.nio.file.StandardCopyOption.REPLACE_EXISTING,
        java.nio.file.StandardCopyOption.ATOMIC_MOVE);
  }

  /**
   * What run.json says about a run's budget and search, as it was run (tolerant of older and newer files: -1 for
   * what it does not say).
   */
  record RunFacts(long evaluations, long penalised, String strategy, long population, long iterations) {
    static RunFacts read(Path dir) throws IOException {
      JsonNode n = JSON.readTree(dir.resolve("run.json").toFile());
      return new RunFacts(n.path("outcome").path("evaluations").asLong(-1),
          n.path("outcome").path("penalisedEvaluations").asLong(-1),
          n.path("settings").path("strategy").asText("COMMONS").toLowerCase(Locale.ROOT),
          n.path("outcome").path("restarts").path(0).path("population").asLong(-1),
          n.path("settings").path("iterations").asLong(-1));
    }
  }
}
