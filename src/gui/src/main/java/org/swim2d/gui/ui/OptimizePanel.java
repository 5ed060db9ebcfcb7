package org.swim2d.gui.ui;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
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
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.LoadedScene;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.SceneLoader;
import org.swim2d.gui.scene.ScenePart;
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
  /** Least time between two replays of a new best, ms (early improvements come many a second). */
  static final int REPLAY_EVERY_MS = 1000;
  /** Simulated seconds a replayed candidate swims before a newer best replaces it. */
  static final double REPLAY_SECONDS = 3;

  private final SwimApp app;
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
  private Scene replayScene;
  private double[] pendingBest;
  private double pendingCost;
  private double bestCost = Double.NaN;
  private long lastReplay;
  private final List<GenerationStats> dirty = new ArrayList<>();

  public OptimizePanel(SwimApp app) {
    super("Optimize");
    this.app = app;
    experiments.setFocusable(false);
    add(row2("Experiment", experiments), "The experiment of the current character to optimize (cost weights, "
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

  private static javax.swing.JPanel row2(String label, java.awt.Component c) {
    javax.swing.JPanel p = new javax.swing.JPanel(new java.awt.BorderLayout(6, 0));
    p.add(new JLabel(label), java.awt.BorderLayout.WEST);
    p.add(c, java.awt.BorderLayout.CENTER);
    return p;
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
    if (replayScene != null && !app.scene().equals(replayScene) && job != null && job.running()) {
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

  private boolean running() {
    return job != null && job.running();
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
    bestCost = Double.NaN;
    pendingBest = null;
    lastReplay = 0;
    synchronized (dirty) {
      dirty.clear();
    }
    String name = character.runName(e);
    replayScene = Scene.of("optimizing " + name, "", List.of(new ScenePart(character.id(), e.name(), null, null)),
        CameraHint.DEFAULT);
    replay.setSelected(true);
    app.playback().setLoop(true);
    status.setText("starting " + name + " (seed " + j.settings().seed() + ")");
    optimize.setEnabled(false);
    stop.setEnabled(true);
    refresh.start();
    j.start(new OptimizationJob.Listener() {
      @Override
      public void generation(GenerationStats stats) {
        synchronized (dirty) {
          dirty.add(stats);
        }
      }

      @Override
      public void improved(int restart, double cost, double[] x) {
        SwingUtilities.invokeLater(() -> offer(cost, x));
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

  private void offer(double cost, double[] x) {
    if (Double.isNaN(bestCost) || cost < bestCost) {
      bestCost = cost;
      pendingBest = x;
      pendingCost = cost;
    }
  }

  private void refresh() {
    if (job == null) {
      return;
    }
    boolean changed;
    synchronized (dirty) {
      changed = !dirty.isEmpty();
      dirty.clear();
    }
    if (changed) {
      List<GenerationStats> rows = job.history();
      chart.show(rows, character.id() + " " + job.experiment().name() + ", seed " + job.settings().seed());
      GenerationStats last = rows.get(rows.size() - 1);
      long evaluations = rows.stream().collect(java.util.stream.Collectors.toMap(GenerationStats::restart,
          GenerationStats::evaluations, Math::max)).values().stream().mapToLong(Long::longValue).sum();
      String line = String.format(Locale.ROOT, "restart %d gen %d/%d, %d evals, best %.6g", last.restart(),
          last.generation(), job.settings().iterations(), evaluations, bestCost);
      status.setText(line);
      app.statusLine().set("optimizing: " + line);
    }
    long now = System.currentTimeMillis();
    if (pendingBest != null && replay.isSelected() && now - lastReplay >= REPLAY_EVERY_MS && replayDue()) {
      showBest(pendingBest, pendingCost);
      pendingBest = null;
      lastReplay = now;
    }
  }

  /**
   * A new best replaces the replay once the shown one has swum {@link #REPLAY_SECONDS} (or its whole episode), so
   * each candidate is seen long enough to judge it, however fast improvements come.
   */
  private boolean replayDue() {
    if (!app.scene().equals(replayScene)) {
      return true;
    }
    var sim = app.simulation();
    return sim.pastEnd() || sim.episode().time() >= Math.min(REPLAY_SECONDS, sim.episodeSeconds());
  }

  private void showBest(double[] x, double cost) {
    ExperimentSpec e = job.experiment();
    LoadedScene.Part part = new LoadedScene.Part(job.character(), e, x,
        String.format(Locale.ROOT, "best so far, cost %.6g", cost), org.swim2d.gui.scene.Palette.character(0));
    app.show(new LoadedScene(replayScene, List.of(part)), replayScene);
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
