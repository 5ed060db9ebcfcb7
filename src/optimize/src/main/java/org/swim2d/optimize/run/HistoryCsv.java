package org.swim2d.optimize.run;

import com.opencsv.CSVWriterBuilder;
import com.opencsv.ICSVWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.swim2d.control.InputException;
import org.swim2d.optimize.io.AtomicFiles;
import org.swim2d.optimize.search.GenerationStats;

/**
 * history.csv: one row per restart and generation ({@link GenerationStats}), doubles with
 * {@link Double#toString} so a resumed run can carry the rows over exactly.
 */
public final class HistoryCsv {
  public static final String HEADER = "restart,generation,evaluations,best,median,sigma,elapsed";

  private HistoryCsv() {}

  public static void write(Path file, List<GenerationStats> rows) {
    AtomicFiles.writeText(file, out -> {
      out.write(HEADER + "\n");
      ICSVWriter csv = new CSVWriterBuilder(out).withLineEnd("\n").build();
      for (GenerationStats g : rows) {
        csv.writeNext(new String[] {
            Integer.toString(g.restart()), Integer.toString(g.generation()), Long.toString(g.evaluations()),
            Double.toString(g.best()), Double.toString(g.median()), Double.toString(g.sigma()),
            Double.toString(g.elapsedSeconds())}, false);
      }
      csv.flush();
    });
  }

  public static List<GenerationStats> read(Path file) {
    List<String> lines;
    try {
      lines = Files.readAllLines(file, StandardCharsets.UTF_8);
    } catch (NoSuchFileException e) {
      throw new InputException(file + ": file not found");
    } catch (IOException e) {
      throw new InputException(file + ": cannot read (" + e.getMessage() + ")");
    }
    if (lines.isEmpty() || !lines.get(0).strip().equals(HEADER)) {
      throw new InputException(file + ":1: expected the header '" + HEADER + "'");
    }
    List<GenerationStats> rows = new ArrayList<>();
    for (int n = 2; n <= lines.size(); n++) {
      String line = lines.get(n - 1).strip();
      if (line.isEmpty()) {
        continue;
      }
      String[] f = line.split(",", -1);
      try {
        if (f.length != 7) {
          throw new NumberFormatException("expected 7 fields, found " + f.length);
        }
        rows.add(new GenerationStats(Integer.parseInt(f[0]), Integer.parseInt(f[1]), Long.parseLong(f[2]),
            Double.parseDouble(f[3]), Double.parseDouble(f[4]), Double.parseDouble(f[5]),
            Double.parseDouble(f[6])));
      } catch (NumberFormatException e) {
        throw new InputException(file + ":" + n + ": malformed history row (" + e.getMessage() + ")");
      }
    }
    return rows;
  }
}
