package org.swim2d.report;

import com.opencsv.CSVReader;
import com.opencsv.exceptions.CsvException;
import java.io.IOException;
import java.io.Reader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The groups of a sweep folder, from the table {@code swim-optimize collect} wrote (results.csv: one row per
 * task, with the evaluate statistics of its best vector) and each task's history.csv: a group is the tasks of one
 * character, experiment and legacy set, its seeds the runs. Every task must have completed.
 */
final class SweepTable {
  static final String RESULTS = "results.csv";

  private SweepTable() {}

  /** True if {@code root} holds a collected sweep. */
  static boolean isSweep(Path root) {
    return Files.isRegularFile(root.resolve(RESULTS));
  }

  /** The groups of the sweep in {@code root}, by key. */
  static List<RunGroup> read(Path root) throws IOException {
    Path file = root.resolve(RESULTS);
    List<String[]> rows;
    try (Reader r = Files.newBufferedReader(file); CSVReader csv = new CSVReader(r)) {
      rows = csv.readAll();
    } catch (CsvException e) {
      throw new IOException(file + ": malformed CSV (" + e.getMessage() + ")");
    }
    if (rows.isEmpty()) {
      throw new IOException(file + ": empty");
    }
    Map<String, Integer> col = new HashMap<>();
    for (int i = 0; i < rows.get(0).length; i++) {
      col.put(rows.get(0)[i], i);
    }
    Map<String, List<SeedRun>> runs = new LinkedHashMap<>();
    Map<String, String[]> names = new HashMap<>();
    for (int n = 1; n < rows.size(); n++) {
      String[] row = rows.get(n);
      Map<String, String> v = new HashMap<>();
      col.forEach((name, i) -> v.put(name, i < row.length ? row[i] : ""));
      if (!"completed".equals(v.get("status"))) {
        throw new IOException(file + ":" + (n + 1) + ": task " + v.get("task") + " " + v.get("name") + " is "
            + v.get("status") + " (" + v.get("detail") + "); run the sweep again to finish it");
      }
      String legacy = v.getOrDefault("legacy", "");
      legacy = legacy == null || legacy.equals("none") ? "" : legacy;
      String strategy = v.getOrDefault("strategy", "");
      strategy = strategy == null || !strategy.equals("commons") ? "" : strategy; // hansen, original: the default
      String[] key = {v.get("character"), v.get("experiment"), legacy, strategy};
      String k = String.join("#", key);
      names.put(k, key);
      Path dir = root.resolve(v.get("folder"));
      Evaluation e = new Evaluation(num(v, "cost"), num(v, "mean_speed"), num(v, "final_x"), num(v, "energy"),
          num(v, "final_angle"), num(v, "max_abs_angle_deviation"), "true".equals(v.get("blown_up")));
      runs.computeIfAbsent(k, x -> new ArrayList<>()).add(new SeedRun(Integer.parseInt(v.get("seed")), dir,
          History.read(dir.resolve("history.csv")), e));
    }
    List<RunGroup> groups = new ArrayList<>();
    runs.forEach((k, list) -> {
      String[] key = names.get(k);
      groups.add(new RunGroup(key[0], key[1], key[2], key[3], list));
    });
    groups.sort(Comparator.comparing(RunGroup::key));
    return groups;
  }

  private static double num(Map<String, String> v, String column) {
    String s = v.get(column);
    return s == null || s.isEmpty() ? Double.NaN : Double.parseDouble(s);
  }
}
