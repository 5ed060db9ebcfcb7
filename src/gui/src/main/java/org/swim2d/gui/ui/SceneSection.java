package org.swim2d.gui.ui;

import java.awt.Component;
import java.util.List;
import javax.swing.DefaultComboBoxModel;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.Scene;

/** The side panel's Scene group: the scene list, where its parameters come from, opening a file, a rescan. */
final class SceneSection extends Section {
  private final SwimApp app;
  private final JComboBox<Scene> scenes = new JComboBox<>();
  private final JLabel sceneInfo = new JLabel(" ");
  private boolean syncing;

  SceneSection(SwimApp app) {
    super("Scene");
    this.app = app;
    scenes.setRenderer(new DefaultListCellRenderer() {
      @Override
      public Component getListCellRendererComponent(JList<?> list, Object value, int index, boolean selected,
          boolean focus) {
        Scene sc = (Scene) value;
        String text = sc == null ? "" : index >= 0 ? sc.category() + ":  " + sc.name() : sc.name();
        return super.getListCellRendererComponent(list, text, index, selected, focus);
      }
    });
    scenes.setMaximumRowCount(24);
    scenes.setPrototypeDisplayValue(Scene.of("humanCrawlRefTraj (start vector)", "", List.of(),
        CameraHint.DEFAULT));
    scenes.setFocusable(false);
    scenes.addActionListener(e -> {
      if (!syncing && scenes.getSelectedItem() instanceof Scene sc && !sc.equals(app.scene())) {
        if (!app.load(sc)) {
          sync();
        }
      }
    });
    add(scenes, "Every character and experiment with its params/ file, the multi-character scenes, "
        + "runs/*/params.csv and opened files ([ and ] step through them)");
    add(sceneInfo, "Where the scene's parameters come from");
    JButton open = new JButton("Open parameters...");
    open.setToolTipText("Load a parameter file (the swim2d format or the original's one value per line)");
    open.addActionListener(e -> chooseParameters());
    JButton rescan = new JButton("Rescan");
    rescan.setToolTipText("Read characters/, params/ and runs/ again (new runs appear)");
    rescan.addActionListener(e -> app.rescan());
    row(open, rescan);
  }

  private void chooseParameters() {
    JFileChooser chooser = new JFileChooser(app.registry().paths().params().toFile());
    chooser.setFileFilter(new FileNameExtensionFilter("Parameter files (*.csv)", "csv"));
    if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
      app.openParameters(chooser.getSelectedFile().toPath());
    }
  }

  /** The list and the current scene as the app has them (the model is replaced only when the scenes changed). */
  void sync() {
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
}
