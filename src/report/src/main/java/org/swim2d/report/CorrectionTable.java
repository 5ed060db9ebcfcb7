package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The with-and-without table of the corrections (scripts/corrections.sh): for every group run under
 * {@code --legacy <switch>}, its corrected twin, compared by median cost, displacement and mean speed over the
 * seeds. Kept as {@code docs/data/corrections.csv} so the results document can be regenerated without them.
 */
final class CorrectionTable {
  /**
   * One line: an experiment with and without one legacy switch, medians over {@code seeds}.
   *
   * @param experiment {@code character_experiment}
   * @param legacy the switch(es)
   */
  public record Row(String experiment, String legacy, int seeds, double correctedCost, double legacyCost,
      double correctedX, double legacyX, double correctedSpeed, double legacySpeed) {}

  /** The table's first line, by which {@code corrections --out} knows a file it wrote. */
  static final String HEADER = "experiment,legacy,seeds,corrected_cost,legacy_cost,corrected_x,legacy_x,"
      + "corrected_speed,legacy_speed";

  private CorrectionTable() {}

  /** Rows for every legacy group in {@code groups} whose corrected twin is there too, in key order. */
  public static List<Row> rows(Map<String, RunGroup> groups) {
    List<Row> rows = new ArrayList<>();
    groups.values().stream().filter(g -> !g.legacy().isEmpty()).forEach(l -> {
      RunGroup c = groups.get(l.character() + "_" + l.experiment());
      if (c != null) {
        rows.add(new Row(l.character() + "_" + l.experiment(), l.legacy(), Math.min(c.runs().size(),
            l.runs().size()), c.summary(Evaluation::cost).median(), l.summary(Evaluation::cost).median(),
            c.summary(Evaluation::finalX).median(), l.summary(Evaluation::finalX).median(),
            c.summary(Evaluation::meanSpeed).median(), l.summary(Evaluation::meanSpeed).median()));
      }
    });
    return rows;
  }

  public static void write(List<Row> rows, Path file) throws IOException {
    List<String> lines = new ArrayList<>();
    lines.add(HEADER);
    for (Row r : rows) {
      lines.add(String.join(",", r.experiment(), r.legacy(), Integer.toString(r.seeds()), d(r.correctedCost()),
          d(r.legacyCost()), d(r.correctedX()), d(r.legacyX()), d(r.correctedSpeed()), d(r.legacySpeed())));
    }
    Files.createDirectories(file.toAbsolutePath().getParent());
    Files.write(file, lines);
  }

  public static List<Row> read(Path file) throws IOException {
    List<Row> rows = new ArrayList<>();
    if (!Files.isRegularFile(file)) {
      return rows;
    }
    List<String> lines = Files.readAllLines(file);
    for (String line : lines.subList(Math.min(1, lines.size()), lines.size())) {
      if (line.isBlank()) {
        continue;
      }
      String[] f = line.split(",");
      if (f.length != 9) {
        throw new IOException(file + ": expected 9 columns: " + line);
      }
      rows.add(new Row(f[0], f[1], Integer.parseInt(f[2]), p(f[3]), p(f[4]), p(f[5]), p(f[6]), p(f[7]),
          p(f[8])));
    }
    return rows;
  }

  /** The markdown table. */
  public static String markdown(List<Row> rows) {
    StringBuilder b = new StringBuilder();
    b.append("| experiment | `--legacy` | seeds | corrected: median cost | legacy: median cost | difference "
        + "| corrected / legacy: median x (m) | corrected / legacy: median mean speed (m/s) |\n");
    b.append("|---|---|---|---|---|---|---|---|\n");
    for (Row r : rows) {
      double diff = r.legacyCost() - r.correctedCost();
      String rel = r.correctedCost() != 0
          ? " (" + Claims.signed(diff / Math.abs(r.correctedCost()) * 100) + " %)" : "";
      b.append(String.format(Locale.ROOT, "| %s | `%s` | %d | %s | %s | %s%s | %s / %s | %s / %s |%n",
          r.experiment(), r.legacy(), r.seeds(), Numbers.format(r.correctedCost()), Numbers.format(r.legacyCost()),
          Claims.signed(diff), rel, Numbers.format(r.correctedX()), Numbers.format(r.legacyX()),
          Numbers.format(r.correctedSpeed()), Numbers.format(r.legacySpeed())));
    }
    return b.toString();
  }

  private static String d(double v) {
    return Double.toString(v);
  }

  private static double p(String s) {
    return Double.parseDouble(s);
  }
}
