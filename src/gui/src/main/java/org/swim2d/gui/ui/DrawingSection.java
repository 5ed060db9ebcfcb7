package org.swim2d.gui.ui;

import java.awt.GridLayout;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.JCheckBox;
import javax.swing.JPanel;
import org.swim2d.gui.view.DrawOptions;

/** The side panel's Drawing group: one check box per {@link DrawOptions} switch, two a row, and the help overlay. */
final class DrawingSection extends Section {
  private final SwimApp app;
  private final JCheckBox help = new JCheckBox("Help overlay (H)");
  private final Map<JCheckBox, Supplier<Boolean>> drawBoxes = new LinkedHashMap<>();

  DrawingSection(SwimApp app) {
    super("Drawing");
    this.app = app;
    DrawOptions d = app.display().draw();
    JPanel grid = new JPanel(new GridLayout(0, 2));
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
    add(grid, null);
  }

  private void check(JPanel panel, String name, Supplier<Boolean> get, Consumer<Boolean> set, String tooltip) {
    JCheckBox box = new JCheckBox(name, get.get());
    drawBoxes.put(box, get);
    box.setToolTipText(tooltip);
    box.setFocusable(false);
    box.addActionListener(e -> set.accept(box.isSelected()));
    panel.add(box);
  }

  /** The boxes as the options are (the H key toggles the help overlay from the view). */
  void sync() {
    help.setSelected(app.display().draw().help);
    drawBoxes.forEach((box, get) -> box.setSelected(get.get()));
  }
}
