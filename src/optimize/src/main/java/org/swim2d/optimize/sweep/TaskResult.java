package org.swim2d.optimize.sweep;

import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.swim2d.control.base.Messages;
import org.swim2d.control.cost.Terms;
import org.swim2d.control.measure.RequirementResult;
import org.swim2d.optimize.run.EvaluationRecord;
import org.swim2d.optimize.run.FirstFeasible;
import org.swim2d.optimize.run.RunDirectory;
import org.swim2d.optimize.run.RunInfo;
import org.swim2d.optimize.run.RunJson;
import org.swim2d.optimize.run.RunMatch;

/**
 * What one task left in its run folder, as results.csv shows it: its state, and for a completed task the
 * replay of its best vector (eval.json), its run record and its convergence.
 *
 * @param task the task
 * @param state how far it got
 * @param values results.csv's columns after the axes, in {@link #COLUMNS} order, then for an experiment of
 *     requirements each constraint's {@code req_<name>} and {@code req_<name>_holds}, {@code objective},
 *     {@code success}, {@code feasible}, {@code firstFeasibleEvaluations} and {@code firstFeasibleSeconds}; empty
 *     strings when not completed
 * @param convergence best so far against evaluations; null when not completed
 * @param evaluation the replay of its best vector (eval.json); null when not completed
 */
public record TaskResult(SweepTask task, TaskState state, Map<String, String> values, Convergence convergence,
    EvaluationRecord evaluation) {
  /** The eval.json statistics of the best vector that results.csv carries (docs/formats.md, evaluate --json). */
  public static final List<String> STATISTICS = List.of("mean_speed", "net_speed", "final_x", "final_y",
      "final_angle", "max_abs_angle_deviation", "min_window_speed_2s", "max_depth", "energy", "blown_up", "blow_up", "steps");
  /**
   * The run's penalised evaluations that blew up, one column per cause ({@code blow_ups_joint}, ...; run.json
   * {@code outcome.blowUps}).
   */
  public static final List<String> BLOW_UPS = java.util.Arrays.stream(org.swim2d.control.BlowUp.values())
      .map(TaskResult::blowUpColumn).toList();
  /** The weighted cost terms (eq. 9 and the depth term: {@link Terms#listedNames()}), prefixed {@code term_}. */
  public static final List<String> TERMS = Terms.listedNames();
  /** The columns that differ between identical runs: the only ones. */
  public static final List<String> TIMING = List.of("wall_seconds", "cpu_seconds");
  /** Every column after the axes (for a sweep of requirements, {@link #columns(List)}). */
  public static final List<String> COLUMNS = columns();
  /** The column of whether every requirement held (a sweep with experiments of requirements). */
  public static final String SUCCESS = "success";
  /** The column of whether the run's best met every requirement as the search saw it (run.json). */
  public static final String FEASIBLE = "feasible";
  /** When the run first met every requirement (run.json {@code outcome.firstFeasible}): "time to success". */
  public static final String FIRST_FEASIBLE_EVALUATIONS = "firstFeasibleEvaluations";
  /** The same in wall seconds (differs between identical runs, like {@link #TIMING}). */
  public static final String FIRST_FEASIBLE_SECONDS = "firstFeasibleSeconds";
  /** The column of the objective's value (a sweep with experiments of requirements). */
  public static final String OBJECTIVE = "objective";

  private static List<String> columns() {
    return columns(List.of());
  }

  /**
   * Every column after the axes when the sweep's experiments of requirements have the constraints
   * {@code constraints} (in order of first appearance): after the statistics, per constraint its value
   * {@code req_<name>} and {@code req_<name>_holds}, then {@code objective} and {@code success}; none of these for
   * a sweep of eq.-9 weights alone.
   */
  public static List<String> columns(List<String> constraints) {
    List<String> c = new java.util.ArrayList<>(List.of("status", "cost"));
    TERMS.forEach(t -> c.add("term_" + t));
    c.addAll(STATISTICS);
    if (!constraints.isEmpty()) {
      for (String name : constraints) {
        c.add(valueColumn(name));
        c.add(holdsColumn(name));
      }
      c.add(OBJECTIVE);
      c.add(SUCCESS);
      c.add(FEASIBLE);
      c.add(FIRST_FEASIBLE_EVALUATIONS);
      c.add(FIRST_FEASIBLE_SECONDS);
    }
    c.addAll(List.of("evaluations", "penalised"));
    c.addAll(BLOW_UPS);
    c.addAll(List.of("folder", "detail"));
    c.addAll(TIMING);
    return List.copyOf(c);
  }

  /** {@code req_<name>}: a constraint's measured value. */
  public static String valueColumn(String constraint) {
    return "req_" + constraint;
  }

  /** {@code req_<name>_holds}: whether it held. */
  public static String holdsColumn(String constraint) {
    return "req_" + constraint + "_holds";
  }

  /** The constraint names of this task's experiment (empty unless it completed with requirements). */
  public List<String> constraints() {
    return evaluation == null ? List.of() : evaluation.goals().names();
  }

  /** A column's value, "" if this task has none (not completed, or not an experiment of requirements). */
  public String value(String column) {
    return values.getOrDefault(column, "");
  }

  /** Reads task {@code t}'s folder under the sweep folder {@code dir}. */
  public static TaskResult read(SweepTask t, Path dir) {
    return read(t, dir, (RunMatch) null);
  }

  /**
   * Reads task {@code t}'s folder under the sweep folder {@code dir}; a run of other settings than
   * {@code expected} (if given) is stale, and leaves the numbers empty like any task that did not complete.
   */
  public static TaskResult read(SweepTask t, Path dir, RunMatch expected) {
    Path folder = t.folder(dir);
    TaskState state = TaskState.of(folder, expected);
    Map<String, String> v = new LinkedHashMap<>();
    COLUMNS.forEach(c -> v.put(c, ""));
    v.put("status", state.status().text());
    v.put("folder", dir.relativize(folder).toString());
    v.put("detail", state.detail());
    Convergence convergence = null;
    EvaluationRecord eval = null;
    if (state.status() == TaskState.Status.COMPLETED) {
      try {
        eval = EvaluationRecord.read(folder.resolve(TaskState.EVAL));
        RunInfo info = RunJson.read(folder);
        convergence = Convergence.of(RunDirectory.readHistory(folder));
        v.put("cost", Double.toString(eval.cost()));
        for (String term : TERMS) {
          Double x = eval.terms().get(term);
          v.put("term_" + term, x == null ? "" : Double.toString(x));
        }
        Map<String, Object> fields = eval.toMap(); // the statistics by their evaluate --json names
        for (String s : STATISTICS) {
          Object x = fields.get(s);
          v.put(s, x == null ? "" : x instanceof Double d ? Double.toString(d) : x.toString());
        }
        if (!eval.goals().isEmpty()) {
          for (RequirementResult r : eval.goals().requirements()) {
            v.put(valueColumn(r.name()), Double.isNaN(r.value()) ? "" : Double.toString(r.value()));
            v.put(holdsColumn(r.name()), Boolean.toString(r.holds()));
          }
          double o = eval.goals().objective().value();
          v.put(OBJECTIVE, Double.isNaN(o) ? "" : Double.toString(o));
          v.put(SUCCESS, Boolean.toString(eval.success()));
          v.put(FEASIBLE, Boolean.toString(info.outcome().feasible()));
          FirstFeasible first = info.outcome().firstFeasible();
          v.put(FIRST_FEASIBLE_EVALUATIONS, first == null ? "" : Long.toString(first.evaluations()));
          v.put(FIRST_FEASIBLE_SECONDS, first == null ? "" : Double.toString(first.seconds()));
        }
        v.put("evaluations", Long.toString(info.outcome().evaluations()));
        v.put("penalised", Long.toString(info.outcome().penalisedEvaluations()));
        for (org.swim2d.control.BlowUp b : org.swim2d.control.BlowUp.values()) {
          v.put(blowUpColumn(b), Long.toString(info.outcome().blowUps().getOrDefault(b.id(), 0L)));
        }
        v.put("wall_seconds", Double.toString(info.times().wallSeconds()));
        v.put("cpu_seconds", Double.toString(info.times().cpuSeconds()));
      } catch (IOException | RuntimeException e) {
        TaskState failed = new TaskState(TaskState.Status.FAILED, TaskState.Next.REFUSE,
            "cannot read its results (" + Messages.oneLine(String.valueOf(e.getMessage())) + ")");
        return unread(t, dir, failed);
      }
    }
    return new TaskResult(t, state, v, convergence, eval);
  }

  private static TaskResult unread(SweepTask t, Path dir, TaskState state) {
    Map<String, String> v = new LinkedHashMap<>();
    COLUMNS.forEach(c -> v.put(c, ""));
    v.put("status", state.status().text());
    v.put("folder", dir.relativize(t.folder(dir)).toString());
    v.put("detail", state.detail());
    return new TaskResult(t, state, v, null, null);
  }

  public boolean completed() {
    return state.status() == TaskState.Status.COMPLETED;
  }

  /** A numeric column, NaN if empty. */
  /** results.csv's column of the run's blow-ups of cause {@code b}: {@code blow_ups_non_finite}, ... */
  public static String blowUpColumn(org.swim2d.control.BlowUp b) {
    return "blow_ups_" + b.id().replace('-', '_');
  }

  public double number(String column) {
    String s = value(column);
    return s == null || s.isEmpty() ? Double.NaN : s.equals("true") ? 1 : s.equals("false") ? 0 : Double.parseDouble(s);
  }}
