package org.swim2d.gui.ui;

import java.awt.Component;
import java.awt.Dimension;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.JComponent;
import javax.swing.JPanel;

/**
 * The side panel, grouped Scene / Fluid / Simulation / Drawing / Optimize, one class per group. Every control has
 * a tooltip; fluid and stepping changes go to the running episode at once; after any change of the app's state
 * every group brings its controls in line with it.
 */
public final class ControlsPanel extends JPanel {
  /** The side panel's width, px; rows share it instead of widening the panel. */
  static final int WIDTH = 400;

  public ControlsPanel(SwimApp app, JPanel optimize) {
    SceneSection scene = new SceneSection(app);
    FluidSection fluid = new FluidSection(app);
    SimulationSection simulation = new SimulationSection(app);
    DrawingSection drawing = new DrawingSection(app);
    setLayout(new BoxLayout(this, BoxLayout.Y_AXIS));
    add(scene);
    add(fluid);
    add(simulation);
    add(drawing);
    add(optimize);
    add(Box.createVerticalGlue());
    for (Component c : getComponents()) {
      ((JComponent) c).setAlignmentX(LEFT_ALIGNMENT);
    }
    Runnable sync = () -> {
      scene.sync();
      simulation.sync();
      drawing.sync();
      fluid.sync();
    };
    app.addListener(sync::run);
    sync.run();
  }

  @Override
  public Dimension getPreferredSize() {
    return new Dimension(WIDTH, super.getPreferredSize().height);
  }
}
