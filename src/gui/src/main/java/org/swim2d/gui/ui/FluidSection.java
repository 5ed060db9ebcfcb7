package org.swim2d.gui.ui;

import java.awt.Component;
import java.util.EnumMap;
import java.util.Map;
import java.util.stream.Collectors;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JList;
import org.swim2d.physics.FluidModel;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.FluidSetting;

/**
 * The side panel's Fluid group, made from the fluid table ({@link FluidSetting}): the model's choice and one
 * slider per numeric row, greyed where the model does not use it; a change goes to the running episode at once.
 */
final class FluidSection extends Section {
  private final SwimApp app;
  private final Map<FluidSetting, FloatControl> fluidControls = new EnumMap<>(FluidSetting.class);
  private final JComboBox<FluidModel> fluidModel = new JComboBox<>(FluidModel.values());
  private final JCheckBox lift = new JCheckBox("Lift");
  private boolean syncing;

  FluidSection(SwimApp app) {
    super("Fluid");
    this.app = app;
    FluidParams f = app.fluid();
    FluidParams defaults = FluidParams.water();
    fluidModel.setToolTipText(FluidSetting.MODEL.help());
    fluidModel.setRenderer(new DefaultListCellRenderer() {
      @Override
      public Component getListCellRendererComponent(JList<?> list, Object value, int index, boolean selected,
          boolean focus) {
        return super.getListCellRendererComponent(list, value instanceof FluidModel m ? m.id() : value, index,
            selected, focus);
      }
    });
    fluidModel.setSelectedItem(f.model());
    row(new JLabel("Model"), fluidModel);
    for (FluidSetting row : FluidSetting.options()) {
      if (row.kind() != FluidSetting.Kind.NUMBER) {
        continue;
      }
      // The lift slider starts at 1 (a value to switch on), the others at the current fluid.
      double initial = row == FluidSetting.LIFT ? 1 : row.value(f);
      FloatControl c = add(new FloatControl(row.title(), row.sliderMin(), row.sliderMax(), row.sliderStep(),
          initial, row.help() + " (default " + row.text(defaults) + ")" + (row == FluidSetting.LIFT
              ? "; used while Lift is on" : "")), null);
      c.onChange(v -> pushFluid());
      fluidControls.put(row, c);
    }
    lift.setToolTipText("Lift perpendicular to the flow on each leading edge (off in the original)");
    JButton reset = new JButton("Reset fluid");
    reset.setToolTipText("Back to the defaults: the paper's model, " + FluidSetting.options().stream()
        .filter(r -> r.kind() == FluidSetting.Kind.NUMBER && r.appliesTo(FluidModel.PAPER))
        .map(r -> r.key() + " " + r.text(defaults)).collect(Collectors.joining(", ")));
    reset.addActionListener(e -> app.setFluid(FluidParams.water()));
    row(lift, reset);
    lift.addActionListener(e -> pushFluid());
    fluidModel.addActionListener(e -> pushFluid());
    enableFluidControls(f.model());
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
    for (Map.Entry<FluidSetting, FloatControl> e : fluidControls.entrySet()) {
      FluidSetting row = e.getKey();
      double v = row == FluidSetting.LIFT && !lift.isSelected() ? 0 : e.getValue().value();
      f = row.with(f, Math.max(row.min(), Math.min(row.max(), v)));
    }
    enableFluidControls(m);
    app.setFluid(f);
  }

  /** The controls at the app's fluid (a scene's own, a reset); the lift slider keeps its value while lift is off. */
  void sync() {
    syncing = true;
    try {
      FluidParams f = app.fluid();
      fluidModel.setSelectedItem(f.model());
      lift.setSelected(f.liftCoefficient() > 0);
      fluidControls.forEach((row, c) -> {
        if (row != FluidSetting.LIFT || f.liftCoefficient() > 0) {
          c.setValue(row.value(f));
        }
      });
      enableFluidControls(f.model());
    } finally {
      syncing = false;
    }
  }
}
