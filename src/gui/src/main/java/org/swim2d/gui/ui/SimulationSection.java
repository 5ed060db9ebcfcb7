package org.swim2d.gui.ui;

import java.awt.Window;
import java.awt.event.WindowEvent;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.EnumSet;
import java.util.Map;
import java.util.Set;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingUtilities;
import org.swim2d.control.base.Legacy;
import org.swim2d.gui.sim.PlaybackClock;
import org.swim2d.physics.WorldSettings;

/**
 * The side panel's Simulation group: playback (pause, step, reset, speed, recording, follow, loop), the live
 * stepping ({@link WorldSettings}: rate, solver iterations, warm starting, continuous collision) and the legacy
 * switches; a stepping change goes to the running episode at once, a switch restarts it.
 */
final class SimulationSection extends Section {
  private final SwimApp app;
  private final JButton pause = new JButton("Pause");
  private final JButton record = new JButton("Record...");
  private final JComboBox<String> speed = new JComboBox<>();
  private final JCheckBox follow = new JCheckBox("Camera follows the character");
  private final JCheckBox loop = new JCheckBox("Loop at the episode's end");
  private final FloatControl hz;
  private final JSpinner velocityIterations = new JSpinner(new SpinnerNumberModel(8, 1, 100, 1));
  private final JSpinner positionIterations = new JSpinner(new SpinnerNumberModel(3, 0, 100, 1));
  private final JCheckBox warm = new JCheckBox("Warm starting");
  private final JCheckBox continuous = new JCheckBox("Continuous collision");
  private final Map<Legacy, JCheckBox> legacyBoxes = new EnumMap<>(Legacy.class);
  private boolean syncing;

  SimulationSection(SwimApp app) {
    super("Simulation");
    this.app = app;
    pause.setToolTipText("Pause or resume (P); pausing stops a recording");
    pause.addActionListener(e -> app.playback().togglePause());
    JButton step = new JButton("Step");
    step.setToolTipText("Pause and advance one step (S)");
    step.addActionListener(e -> app.playback().stepOnce());
    JButton reset = new JButton("Reset");
    reset.setToolTipText("Re-read the scene's files and start again at t = 0 (R)");
    reset.addActionListener(e -> app.reset());
    JButton quit = new JButton("Quit");
    quit.setToolTipText("Close the window (stops an optimization, writing its run folder, and a recording)");
    quit.addActionListener(e -> {
      Window w = SwingUtilities.getWindowAncestor(this);
      if (w != null) {
        w.dispatchEvent(new WindowEvent(w, WindowEvent.WINDOW_CLOSING));
      }
    });
    row(pause, step, reset, quit);
    for (double v : PlaybackClock.SPEEDS) {
      speed.addItem(label(v));
    }
    speed.setFocusable(false);
    speed.setToolTipText("Playback speed, times real time (, and .): only how many steps are shown per frame");
    speed.addActionListener(e -> {
      if (!syncing) {
        app.playback().setSpeed(PlaybackClock.SPEEDS[speed.getSelectedIndex()]);
      }
    });
    record.setToolTipText("Record PNG frames and an animated GIF into a folder you choose (created if missing)");
    record.addActionListener(e -> toggleRecording());
    row(new JLabel("Speed"), speed, record);
    hz = add(new FloatControl("Hz", 1, 400, 1, app.world().hz(),
        "Steps per simulated second (default 60); changing it changes the episode"), null);
    hz.onChange(v -> pushWorld());
    velocityIterations.setToolTipText("Constraint-solver velocity iterations per step (default 8)");
    positionIterations.setToolTipText("Constraint-solver position iterations per step (default 3)");
    velocityIterations.addChangeListener(e -> pushWorld());
    positionIterations.addChangeListener(e -> pushWorld());
    row(new JLabel("Vel iters"), velocityIterations, new JLabel("Pos iters"), positionIterations);
    warm.setToolTipText("Reuse last step's impulses (JBox2D warm starting; default on)");
    continuous.setToolTipText("Time-of-impact sub-stepping (default on; nothing collides here)");
    warm.addActionListener(e -> pushWorld());
    continuous.addActionListener(e -> pushWorld());
    row(warm, continuous);
    follow.setToolTipText("Keep the character in the middle of the view (F); dragging the view turns it off");
    follow.addActionListener(e -> app.playback().setFollow(follow.isSelected()));
    add(follow, null);
    loop.setToolTipText("Start the episode again when it reaches the experiment's length");
    loop.addActionListener(e -> app.playback().setLoop(loop.isSelected()));
    add(loop, null);
    legacySwitches();
  }

  /** Two check boxes a row, one per switch ({@link Legacy}), with its correction's number in the tooltip. */
  private void legacySwitches() {
    add(new JLabel("Legacy: the original's defects (restarts the episode)"), null);
    JCheckBox[] row = new JCheckBox[2];
    int k = 0;
    for (Legacy l : Legacy.values()) {
      JCheckBox box = new JCheckBox(l.id());
      box.setToolTipText("(" + l.correction() + ") " + l.description() + "; --legacy " + l.id());
      box.addActionListener(e -> pushLegacy());
      legacyBoxes.put(l, box);
      row[k++] = box;
      if (k == row.length) {
        row(row);
        row = new JCheckBox[2];
        k = 0;
      }
    }
    if (k > 0) {
      row(Arrays.copyOf(row, k));
    }
  }

  private void pushLegacy() {
    if (syncing) {
      return;
    }
    Set<Legacy> on = EnumSet.noneOf(Legacy.class);
    legacyBoxes.forEach((l, box) -> {
      if (box.isSelected()) {
        on.add(l);
      }
    });
    app.setLegacy(on);
  }

  private void pushWorld() {
    if (syncing) {
      return;
    }
    WorldSettings w = app.world().withHz(hz.value())
        .withVelocityIterations((Integer) velocityIterations.getValue())
        .withPositionIterations((Integer) positionIterations.getValue())
        .withWarmStarting(warm.isSelected()).withContinuousCollision(continuous.isSelected());
    app.setWorld(w);
  }

  private static String label(double v) {
    return (v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v)) + "x";
  }

  private void toggleRecording() {
    if (app.recording().active()) {
      app.recording().stop();
      app.playback().setPaused(true);
      return;
    }
    JFileChooser chooser = new JFileChooser(app.registry().paths().root().toFile());
    chooser.setDialogTitle("Folder for the frames and the GIF (created if missing)");
    chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
    chooser.setSelectedFile(app.registry().paths().root().resolve("recordings").toFile());
    if (chooser.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
      Path folder = chooser.getSelectedFile().toPath();
      app.recording().start(folder);
    }
  }

  /** The controls as the app's playback, stepping and switches are (after a scene load, a key, a reset). */
  void sync() {
    syncing = true;
    try {
      Playback p = app.playback();
      pause.setText(p.paused() ? "Resume" : "Pause");
      record.setText(app.recording().active() ? "Stop recording" : "Record...");
      for (int i = 0; i < PlaybackClock.SPEEDS.length; i++) {
        if (PlaybackClock.SPEEDS[i] == p.speed()) {
          speed.setSelectedIndex(i);
        }
      }
      follow.setSelected(p.follow());
      loop.setSelected(p.loop());
      WorldSettings w = app.world();
      hz.setValue(w.hz());
      velocityIterations.setValue(w.velocityIterations());
      positionIterations.setValue(w.positionIterations());
      warm.setSelected(w.warmStarting());
      continuous.setSelected(w.continuousCollision());
      legacyBoxes.forEach((l, box) -> box.setSelected(app.legacy().contains(l)));
    } finally {
      syncing = false;
    }
  }
}
