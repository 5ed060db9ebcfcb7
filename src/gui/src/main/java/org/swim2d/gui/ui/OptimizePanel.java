package org.swim2d.gui.ui;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicBoolean;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.gui.optimize.OptimizationJob;
import org.swim2d.gui.optimize.SearchSetup;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.SceneLoader;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.optimize.setting.SettingValues;
import org.swim2d.search.GenerationStats;
import org.swim2d.search.SearchSettings;

/**
 * The Optimize group: pick an experiment of the current character, press Optimize, watch the convergence chart
 * grow while the scene replays the best-so-far candidate; Stop keeps the best and writes the run folder as
 * {@code swim-optimize} does, and the run then opens as a scene.
 */
public final class OptimizePanel extends Section {
  private final SwimApp app;
  private final BestReplay best;
  private final JComboBox<String> experiments = new JComboBox<>();
  // the search rows of the command line's table (bounds, default, help), each a control
  private final SearchControls search = new SearchControls(this::settingsChanged);
  private final JLabel command = new JLabel(" ");
  private final JSpinner threads =
      new JSpinner(new SpinnerNumberModel(SearchSettings.defaultThreads(), 1, 256, 1));
  private final JButton optimize = new JButton("Optimize");
  private final JButton stop = new JButton("Stop");
  private final JCheckBox replay = new JCheckBox("Replay the best so far", true);
  private final JLabel status = new JLabel("idle");
  private final ChartView chart = new ChartView();
  private final Timer refresh = new Timer(250, e -> refresh());

  private CharacterSpec character;
  private String problem;
  /** Between Optimize and the end of its run (the job's thread may still be ending when its end is shown). */
  private boolean busy;
  /** The status line when the settings are accepted: idle, or how the last run ended. */
  private String lastLine = "idle";
  private OptimizationJob job;
  /** Set by the search's thread when a generation completes; the chart redraws on the next refresh. */
  private final AtomicBoolean newRows = new AtomicBoolean();

  public OptimizePanel(SwimApp app) {
    super("Optimize");
    this.app = app;
    this.best = new BestReplay(app);
    experiments.setFocusable(false);
    add(labelled("Experiment", experiments), "The experiment of the current character to optimize (cost weights, "
        + "goals, episode length, iterations)");
    experiments.addActionListener(e -> experimentChanged());
    add(search, "The command line's search options: a ticked box is an option given, the others show the "
        + "experiment's defaults");
    ((JSpinner.DefaultEditor) threads.getEditor()).getTextField().setColumns(2);
    threads.setToolTipText("Worker threads for restarts; they do not change the result (like --threads)");
    threads.addChangeListener(e -> settingsChanged());
    row(new JLabel("Threads"), threads);
    add(command, "The command line that makes the same run (its result does not depend on --threads)");
    optimize.setToolTipText("Run CMA-ES in the background with the command line's settings for this experiment");
    stop.setToolTipText("Stop: keep the best so far and write the run folder (runs/...) as the command line does");
    replay.setToolTipText("Show the best candidate found so far in the scene, again after each improvement");
    optimize.addActionListener(e -> start());
    stop.addActionListener(e -> stop());
    stop.setEnabled(false);
    row(optimize, stop, replay);
    add(status, "Progress of the running optimization");
    add(chart, null);
    app.addListener(this::sceneChanged);
    sceneChanged();
  }

  public OptimizationJob job() {
    return job;
  }

  /** Picks the experiment to optimize (as the drop-down does). */
  public void setExperiment(String name) {
    experiments.setSelectedItem(name);
  }

  /** The progress line under the buttons. */
  public String statusText() {
    return status.getText();
  }

  private void sceneChanged() {
    if (best.scene() != null && !app.scene().equals(best.scene()) && job != null && job.running()) {
      replay.setSelected(false); // the user picked another scene: leave it alone
    }
    var parts = app.simulation().scene().parts();
    CharacterSpec c = parts.isEmpty() ? null : parts.get(0).spec();
    if (c != null && (character == null || !c.id().equals(character.id()))) {
      character = c;
      experiments.removeAllItems();
      for (ExperimentSpec e : c.experiments()) {
        experiments.addItem(e.name());
      }
      experiments.setSelectedItem(parts.get(0).experiment().name());
    } else if (c != null && !busy) {
      experiments.setSelectedItem(parts.get(0).experiment().name());
    }
    experimentChanged();
  }

  /** The search controls that are not given show the chosen experiment's defaults. */
  private void experimentChanged() {
    ExperimentSpec e = experiment();
    if (e != null) {
      search.showDefaults(SettingValues.defaults(e, character.layout().size()));
    }
    settingsChanged();
  }

  private ExperimentSpec experiment() {
    Object name = experiments.getSelectedItem();
    return character == null ? null
        : character.experiments().stream().filter(x -> x.name().equals(name)).findFirst().orElse(null);
  }

  /**
   * The settings as the command line would make them, or its one-line message (in the status line, Optimize
   * disabled until they are accepted).
   */
  private void settingsChanged() {
    if (busy) {
      return;
    }
    problem = null;
    ExperimentSpec e = experiment();
    if (e != null) {
      try {
        settings(e);
      } catch (RuntimeException ex) {
        problem = SceneLoader.message(ex);
      }
      command.setText("= swim-optimize " + String.join(" ", commandLine()));
    }
    optimize.setEnabled(e != null && problem == null);
    status.setForeground(problem == null ? null : java.awt.Color.RED.darker());
    status.setText(problem != null ? problem : lastLine);
  }

  private SearchSettings settings(ExperimentSpec e) {
    return SearchSetup.forPair(character, e, search.values(), (Integer) threads.getValue());
  }

  /** The search's controls, one per row of the table's search group. */
  public SearchControls searchControls() {
    return search;
  }

  /**
   * The words of the swim-optimize command line that makes the run Optimize starts (without {@code --threads},
   * which changes no result): {@code tadpole lowIters --seed 7 --ipop}.
   */
  public List<String> commandLine() {
    List<String> words = new ArrayList<>();
    ExperimentSpec e = experiment();
    if (character != null) {
      words.add(character.id());
      if (e != null && !e.isDefault()) {
        words.add(e.name());
      }
    }
    words.addAll(search.arguments());
    return words;
  }

  /** Why the settings are refused (the command line's message), or null. */
  public String problem() {
    return problem;
  }

  /** Starts an optimization of the current character and the chosen experiment. */
  public void start() {
    if (character == null || busy || problem != null) {
      return;
    }
    ExperimentSpec e = experiment();
    OptimizationJob j;
    try {
      SearchSettings s = settings(e);
      j = new OptimizationJob(character, e, app.settings(), s, app.registry().paths().library(),
          app.registry().paths().runs());
    } catch (RuntimeException ex) {
      app.statusLine().error(SceneLoader.message(ex));
      return;
    }
    job = j;
    busy = true;
    status.setForeground(null);
    newRows.set(false);
    String name = character.runName(e);
    best.begin(j.character(), j.experiment(), name);
    replay.setSelected(true);
    app.playback().setLoop(true);
    status.setText("starting " + name + " (seed " + j.settings().seed() + ")");
    optimize.setEnabled(false);
    stop.setEnabled(true);
    refresh.start();
    j.start(new OptimizationJob.Listener() {
      @Override
      public void generation(GenerationStats stats) {
        newRows.set(true);
      }

      @Override
      public void improved(int restart, double cost, double[] x) {
        SwingUtilities.invokeLater(() -> best.offer(cost, x));
      }

      @Override
      public void finished(OptimizationJob.Outcome outcome) {
        SwingUtilities.invokeLater(() -> done(outcome));
      }

      @Override
      public void failed(String message) {
        SwingUtilities.invokeLater(() -> {
          finish("failed: " + message);
          app.statusLine().error("optimization failed: " + message);
        });
      }
    });
  }

  /** Stop: the search keeps its best and writes the run folder; {@code done} follows. */
  public void stop() {
    if (job != null && job.running()) {
      job.stop();
      status.setText("stopping: writing the run folder...");
      stop.setEnabled(false);
    }
  }

  private void refresh() {
    if (job == null) {
      return;
    }
    if (newRows.getAndSet(false)) {
      List<GenerationStats> rows = job.history();
      chart.show(rows, character.id() + " " + job.experiment().name() + ", seed " + job.settings().seed());
      GenerationStats last = rows.get(rows.size() - 1);
      long evaluations = rows.stream().collect(java.util.stream.Collectors.toMap(GenerationStats::restart,
          GenerationStats::evaluations, Math::max)).values().stream().mapToLong(Long::longValue).sum();
      String line = String.format(Locale.ROOT, "restart %d gen %d/%d, %d evals, best %.6g", last.restart(),
          last.generation(), job.settings().iterations(), evaluations, best.bestCost());
      status.setText(line);
      app.statusLine().set("optimizing: " + line);
    }
    if (replay.isSelected()) {
      best.showIfDue(System.currentTimeMillis());
    }
  }

  private void done(OptimizationJob.Outcome outcome) {
    refresh();
    var result = outcome.result();
    String line = result.best().isEmpty() ? "stopped before any evaluation; run.json in " + outcome.folder()
        : String.format(Locale.ROOT, "%s: best %.9g, %d evaluations -> %s",
            result.interrupted() ? "stopped" : "done", result.bestCost(), result.evaluations(), outcome.folder());
    finish(line);
    if (result.best().isPresent()) {
      app.rescan();
      var scene = app.registry().forFile(outcome.folder().resolve("params.csv"), character.id(),
          job.experiment().name());
      Scene run = Scene.of(scene.name(), SceneRegistry.RUNS, scene.parts(), scene.camera());
      if (replay.isSelected()) {
        app.load(run);
      }
    }
  }

  private void finish(String line) {
    refresh.stop();
    status.setText(line);
    app.statusLine().set(line);
    app.playback().setLoop(false);
    stop.setEnabled(false);
    busy = false;
    lastLine = line;
    settingsChanged();
  }
}
