package org.swim2d.gui.ui;

import java.awt.Dimension;
import java.nio.file.Path;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.DefaultComboBoxModel;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.swim2d.control.base.Legacy;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.sim.PlaybackClock;
import org.swim2d.gui.view.DrawOptions;
import org.swim2d.physics.FluidModel;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.FluidSetting;
import org.swim2d.physics.WorldSettings;

/**
 * The side panel, grouped Scene / Fluid / Simulation / Drawing (the Optimize group is its own class). Every
 * control has a tooltip; fluid and stepping changes go to the running episode at once.
 */
public final class ControlsPanel extends JPanel {
  private final SwimApp app;
  private final JComboBox<Scene> scenes = new JComboBox<>();
  private final JLabel sceneInfo = new JLabel(" ");
  private final JButton pause = new JButton("Pause");
  private final JButton record = new JButton("Record...");
  private final JComboBox<String> speed = new JComboBox<>();
  private final JCheckBox follow = new JCheckBox("Camera follows the character");
  private final JCheckBox loop = new JCheckBox("Loop at the episode's end");
  private final JCheckBox help = new JCheckBox("Help overlay (H)");
  // One slider per numeric row of the fluid table (FluidSetting), and the model's choice.
  private final java.util.Map<FluidSetting, FloatControl> fluidControls = new java.util.EnumMap<>(FluidSetting.class);
  private final JComboBox<FluidModel> fluidModel = new JComboBox<>(FluidModel.values());
  private final JCheckBox lift = new JCheckBox("Lift");
  private FloatControl hz;
  private final JSpinner velocityIterations = new JSpinner(new SpinnerNumberModel(8, 1, 100, 1));
  private final JSpinner positionIterations = new JSpinner(new SpinnerNumberModel(3, 0, 100, 1));
  private final JCheckBox warm = new JCheckBox("Warm starting");
  private final JCheckBox continuous = new JCheckBox("Continuous collision");
  private final java.util.Map<JCheckBox, Supplier<Boolean>> drawBoxes = new java.util.LinkedHashMap<>();
  private final java.util.Map<Legacy, JCheckBox> legacyBoxes = new java.util.EnumMap<>(Legacy.class);
  private boolean syncing;

  public ControlsPanel(SwimApp app, JPanel optimize) {
    this.app = app;
    setLayout(new BoxLayout(this, BoxLayout.Y_AXIS));
    add(sceneSection());
    add(fluidSection());
    add(simulationSection());
    add(drawingSection());
    add(optimize);
    add(Box.createVerticalGlue());
    for (java.awt.Component c : getComponents()) {
      ((javax.swing.JComponent) c).setAlignmentX(LEFT_ALIGNMENT);
    }
    app.addListener(this::sync);
    sync();
  }

  private Section sceneSection() {
    Section s = new Section("Scene");
    scenes.setRenderer(new DefaultListCellRenderer() {
      @Override
      public java.awt.Component getListCellRendererComponent(JList<?> list, Object value, int index,
          boolean selected, boolean focus) {
        Scene sc = (Scene) value;
        String text = sc == null ? "" : index >= 0 ? sc.category() + ":  " + sc.name() : sc.name();
        return super.getListCellRendererComponent(list, text, index, selected, focus);
      }
    });
    scenes.setMaximumRowCount(24);
    scenes.setPrototypeDisplayValue(Scene.of("humanCrawlRefTraj (start vector)", "", java.util.List.of(),
        org.swim2d.gui.scene.CameraHint.DEFAULT));
    scenes.setFocusable(false);
    scenes.addActionListener(e -> {
      if (!syncing && scenes.getSelectedItem() instanceof Scene sc && !sc.equals(app.scene())) {
        if (!app.load(sc)) {
          sync();
        }
      }
    });
    s.add(scenes, "Every character and experiment with its params/ file, the multi-character scenes, "
        + "runs/*/params.csv and opened files ([ and ] step through them)");
    s.add(sceneInfo, "Where the scene's parameters come from");
    JButton open = new JButton("Open parameters...");
    open.setToolTipText("Load a parameter file (the swim2d format or the original's one value per line)");
    open.addActionListener(e -> chooseParameters());
    JButton rescan = new JButton("Rescan");
    rescan.setToolTipText("Read characters/, params/ and runs/ again (new runs appear)");
    rescan.addActionListener(e -> app.rescan());
    s.row(open, rescan);
    return s;
  }

  private Section fluidSection() {
    Section s = new Section("Fluid");
    FluidParams f = app.fluid();
    FluidParams defaults = FluidParams.water();
    fluidModel.setToolTipText(FluidSetting.MODEL.help());
    fluidModel.setRenderer(new javax.swing.DefaultListCellRenderer() {
      @Override
      public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> list, Object value, int index,
                                                             boolean selected, boolean focus) {
        return super.getListCellRendererComponent(list, value instanceof FluidModel m ? m.id() : value, index,
            selected, focus);
      }
    });
    fluidModel.setSelectedItem(f.model());
    s.row(new JLabel("Model"), fluidModel);
    for (FluidSetting row : FluidSetting.options()) {
      if (row.kind() != FluidSetting.Kind.NUMBER) {
        continue;
      }
      // The lift slider starts at 1 (a value to switch on), the others at the current fluid.
      double initial = row == FluidSetting.LIFT ? 1 : row.value(f);
      FloatControl c = s.add(new FloatControl(row.title(), row.sliderMin(), row.sliderMax(), row.sliderStep(),
          initial, row.help() + " (default " + row.text(defaults) + ")" + (row == FluidSetting.LIFT
              ? "; used while Lift is on" : "")), null);
      c.onChange(v -> pushFluid());
      fluidControls.put(row, c);
    }
    lift.setToolTipText("Lift perpendicular to the flow on each leading edge (off in the original)");
    JButton reset = new JButton("Reset fluid");
    reset.setToolTipText("Back to the defaults: the paper's model, " + FluidSetting.options().stream()
        .filter(r -> r.kind() == FluidSetting.Kind.NUMBER && r.appliesTo(FluidModel.PAPER))
        .map(r -> r.key() + " " + r.text(defaults)).collect(java.util.stream.Collectors.joining(", ")));
    reset.addActionListener(e -> app.setFluid(FluidParams.water()));
    s.row(lift, reset);
    lift.addActionListener(e -> pushFluid());
    fluidModel.addActionListener(e -> pushFluid());
    enableFluidControls(f.model());
    return s;
  }

  /** The sliders of settings that change nothing in model {@code m} are greyed. */
  private void enableFluidControls(FluidModel m) {
    fluidControls.forEach((row, c) -> c.setEnabled(row.appliesTo(m)
        && (row != FluidSetting.LIFT || lift.isSelected())));
    lift.setEnabled(FluidSetting.LIFT.appliesTo(m));
  }

  private void pushFluid() {
    if (syncing) {
      return;
    }
    FluidModel m = (FluidModel) fluidModel.getSelectedItem();
    FluidParams f = app.fluid().withModel(m);
    for (java.util.Map.Entry<FluidSetting, FloatControl> e : fluidControls.entrySet()) {
      FluidSetting row = e.getKey();
      double v = row == FluidSetting.LIFT && !lift.isSelected() ? 0 : e.getValue().value();
      f = row.with(f, Math.max(row.min(), Math.min(row.max(), v)));
    }
    enableFluidControls(m);
    app.setFluid(f);
  }

  private Section simulationSection() {
    Section s = new Section("Simulation");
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
      java.awt.Window w = javax.swing.SwingUtilities.getWindowAncestor(this);
      if (w != null) {
        w.dispatchEvent(new java.awt.event.WindowEvent(w, java.awt.event.WindowEvent.WINDOW_CLOSING));
      }
    });
    s.row(pause, step, reset, quit);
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
    s.row(new JLabel("Speed"), speed, record);
    hz = s.add(new FloatControl("Hz", 1, 400, 1, app.world().hz(),
        "Steps per simulated second (default 60); changing it changes the episode"), null);
    hz.onChange(v -> pushWorld());
    velocityIterations.setToolTipText("Constraint-solver velocity iterations per step (default 8)");
    positionIterations.setToolTipText("Constraint-solver position iterations per step (default 3)");
    velocityIterations.addChangeListener(e -> pushWorld());
    positionIterations.addChangeListener(e -> pushWorld());
    s.row(new JLabel("Vel iters"), velocityIterations, new JLabel("Pos iters"), positionIterations);
    warm.setToolTipText("Reuse last step's impulses (JBox2D warm starting; default on)");
    continuous.setToolTipText("Time-of-impact sub-stepping (default on; nothing collides here)");
    warm.addActionListener(e -> pushWorld());
    continuous.addActionListener(e -> pushWorld());
    s.row(warm, continuous);
    follow.setToolTipText("Keep the character in the middle of the view (F); dragging the view turns it off");
    follow.addActionListener(e -> app.playback().setFollow(follow.isSelected()));
    s.add(follow, null);
    loop.setToolTipText("Start the episode again when it reaches the experiment's length");
    loop.addActionListener(e -> app.playback().setLoop(loop.isSelected()));
    s.add(loop, null);
    s.add(new JLabel("Legacy: the original's defects (restarts the episode)"), null);
    JCheckBox[] row = new JCheckBox[2];
    int k = 0;
    for (Legacy l : Legacy.values()) {
      JCheckBox box = new JCheckBox(l.id());
      box.setToolTipText("(" + l.correction() + ") " + l.description() + "; --legacy " + l.id());
      box.addActionListener(e -> pushLegacy());
      legacyBoxes.put(l, box);
      row[k++] = box;
      if (k == row.length) {
        s.row(row);
        row = new JCheckBox[2];
        k = 0;
      }
    }
    if (k > 0) {
      s.row(java.util.Arrays.copyOf(row, k));
    }
    return s;
  }

  private void pushLegacy() {
    if (syncing) {
      return;
    }
    java.util.Set<Legacy> on = java.util.EnumSet.noneOf(Legacy.class);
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

  private Section drawingSection() {
    Section s = new Section("Drawing");
    DrawOptions d = app.display().draw();
    JPanel grid = new JPanel(new java.awt.GridLayout(0, 2));
    check(grid, "Water", () -> d.water, v -> d.water = v, "The fluid below the surface");
    check(grid, "Bodies", () -> d.bodies, v -> d.bodies = v, "Each character's bodies in its colour");
    check(grid, "Joints", () -> d.joints, v -> d.joints = v, "Revolute joints: anchors and body links");
    check(grid, "Drag vectors", () -> d.dragVectors, v -> d.dragVectors = v,
        "Drag force at each leading sample point (yellow; 2 m per N, at most 1.5 m)");
    check(grid, "Submerged", () -> d.submerged, v -> d.submerged = v,
        "Each body's submerged polygon, as the fluid clipped it");
    check(grid, "Buoyancy", () -> d.buoyancy, v -> d.buoyancy = v,
        "Buoyant force at each submerged centroid (green; 0.5 m per N, at most 1.5 m)");
    check(grid, "Lift vectors", () -> d.liftVectors, v -> d.liftVectors = v, "Lift forces (pink), when lift is on");
    check(grid, "Shoulder phase", () -> d.shoulderPhase, v -> d.shoulderPhase = v,
        "The human's right-shoulder phase, which drives its other joints");
    check(grid, "Grid", () -> d.grid, v -> d.grid = v, "Metre grid, so motion shows with the camera following");
    check(grid, "HUD", () -> d.hud, v -> d.hud = v, "Time, x, speeds, energy, cost so far and its terms");
    check(grid, "Stats", () -> d.stats, v -> d.stats = v,
        "Frame rate, body/contact/joint/proxy counts, and each character's statistics");
    help.setToolTipText("The keys and mouse gestures (H or F1)");
    help.setFocusable(false);
    help.addActionListener(e -> {
      d.help = help.isSelected();
      app.display().drawingChanged();
    });
    grid.add(help);
    s.add(grid, null);
    return s;
  }

  private void check(JPanel panel, String name, Supplier<Boolean> get, Consumer<Boolean> set, String tooltip) {
    JCheckBox box = new JCheckBox(name, get.get());
    drawBoxes.put(box, get);
    box.setToolTipText(tooltip);
    box.setFocusable(false);
    box.addActionListener(e -> set.accept(box.isSelected()));
    panel.add(box);
  }

  private static String label(double v) {
    return (v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v)) + "x";
  }

  private void chooseParameters() {
    JFileChooser chooser = new JFileChooser(app.registry().paths().params().toFile());
    chooser.setFileFilter(new FileNameExtensionFilter("Parameter files (*.csv)", "csv"));
    if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
      app.openParameters(chooser.getSelectedFile().toPath());
    }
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

  /** Brings every control in line with the app's state (after a scene load, a key, a reset of the fluid). */
  private void sync() {
    syncing = true;
    try {
      DefaultComboBoxModel<Scene> model = new DefaultComboBoxModel<>();
      app.scenes().forEach(model::addElement);
      if (!app.scenes().contains(app.scene())) {
        model.addElement(app.scene());
      }
      if (!sameItems(model)) {
        scenes.setModel(model);
      }
      scenes.setSelectedItem(app.scene());
      var parts = app.simulation().scene().parts();
      sceneInfo.setText(parts.isEmpty() ? "no characters" : parts.size() == 1
          ? "parameters: " + parts.get(0).paramsSource() : parts.size() + " characters");
      pause.setText(app.playback().paused() ? "Resume" : "Pause");
      record.setText(app.recording().active() ? "Stop recording" : "Record...");
      for (int i = 0; i < PlaybackClock.SPEEDS.length; i++) {
        if (PlaybackClock.SPEEDS[i] == app.playback().speed()) {
          speed.setSelectedIndex(i);
        }
      }
      follow.setSelected(app.playback().follow());
      loop.setSelected(app.playback().loop());
      help.setSelected(app.display().draw().help);
      drawBoxes.forEach((box, get) -> box.setSelected(get.get()));
      FluidParams f = app.fluid();
      fluidModel.setSelectedItem(f.model());
      lift.setSelected(f.liftCoefficient() > 0);
      fluidControls.forEach((row, c) -> {
        if (row != FluidSetting.LIFT || f.liftCoefficient() > 0) {
          c.setValue(row.value(f));
        }
      });
      enableFluidControls(f.model());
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

  private boolean sameItems(DefaultComboBoxModel<Scene> model) {
    if (model.getSize() != scenes.getItemCount()) {
      return false;
    }
    for (int i = 0; i < model.getSize(); i++) {
      if (!model.getElementAt(i).equals(scenes.getItemAt(i))) {
        return false;
      }
    }
    return true;
  }

  /** The side panel's width, px; rows share it instead of widening the panel. */
  static final int WIDTH = 400;

  @Override
  public Dimension getPreferredSize() {
    return new Dimension(WIDTH, super.getPreferredSize().height);
  }
}
