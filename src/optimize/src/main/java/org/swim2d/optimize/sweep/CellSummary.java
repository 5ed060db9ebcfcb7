package org.swim2d.optimize.sweep;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * One cell of a sweep's grid (every setting but the seed) over its seeds: how many tasks completed, and the
 * quartiles of the cost and the main statistics.
 *
 * @param cell the cell's folder name
 * @param words the cell named for a reader
 * @param results its tasks, by ID
 * @param stats per {@link #METRICS} column, its quartiles over the completed tasks
 * @param convergence the median best-so-far over the completed tasks; null if none completed
 */
record CellSummary(String cell, String words, List<TaskResult> results, Map<String, Quartiles> stats,
    Convergence convergence) {
  /** The results.csv columns summarised per cell. */
  public static final List<String> METRICS = List.of("cost", "mean_speed", "final_x", "energy",
      "max_abs_angle_deviation", "evaluations", "wall_seconds", "cpu_seconds");

  /** The cells of {@code results}, in the order of their first task. */
  public static List<CellSummary> of(List<TaskResult> results) {
    Map<String, List<TaskResult>> byCell = new LinkedHashMap<>();
    for (TaskResult r : results) {
      byCell.computeIfAbsent(r.task().cell(), c -> new ArrayList<>()).add(r);
    }
    List<CellSummary> cells = new ArrayList<>();
    byCell.forEach((cell, rs) -> {
      List<TaskResult> done = rs.stream().filter(TaskResult::completed).toList();
      Map<String, Quartiles> stats = new LinkedHashMap<>();
      for (String m : METRICS) {
        stats.put(m, Quartiles.of(done.stream().mapToDouble(r -> r.number(m)).toArray()));
      }
      Convergence median = done.isEmpty() ? null
          : Convergence.median(done.stream().map(TaskResult::convergence).toList());
      cells.add(new CellSummary(cell, rs.get(0).task().cellWords(), rs, stats, median));
    });
    return cells;
  }

  public String character() {
    return results.get(0).task().columns().get("character");
  }

  public long completed() {
    return results.stream().filter(TaskResult::completed).count();
  }

  /** How many completed tasks have {@code true} in {@code column} (a requirement held, every one held). */
  public long count(String column) {
    return results.stream().filter(TaskResult::completed).filter(r -> r.value(column).equals("true")).count();
  }

  /** The quartiles of a numeric column over the completed tasks that have a value in it. */
  public Quartiles quartiles(String column) {
    return Quartiles.of(results.stream().filter(TaskResult::completed).mapToDouble(r -> r.number(column))
        .filter(v -> !Double.isNaN(v)).toArray());
  }

  /** The costs of the completed tasks. */
  public double[] costs() {
    return results.stream().filter(TaskResult::completed).mapToDouble(r -> r.number("cost")).toArray();
  }
}
