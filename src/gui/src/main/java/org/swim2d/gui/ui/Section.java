package org.swim2d.gui.ui;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import javax.swing.AbstractButton;
import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JPanel;

/** A titled group of the side panel: rows stacked top to bottom, each as wide as the panel. */
class Section extends JPanel {
  private int row;

  Section(String title) {
    super(new GridBagLayout());
    setBorder(BorderFactory.createCompoundBorder(BorderFactory.createTitledBorder(title),
        BorderFactory.createEmptyBorder(2, 4, 4, 4)));
  }

  /** Adds one full-width row. */
  <T extends Component> T add(T c, String tooltip) {
    if (tooltip != null && c instanceof JComponent j) {
      j.setToolTipText(tooltip);
    }
    if (c instanceof AbstractButton b) {
      b.setFocusable(false); // keys stay with the world view
    }
    GridBagConstraints g = new GridBagConstraints();
    g.gridx = 0;
    g.gridy = row++;
    g.weightx = 1;
    g.fill = GridBagConstraints.HORIZONTAL;
    g.insets = new Insets(1, 0, 1, 0);
    add(c, g);
    return c;
  }

  /** A row of small components side by side. */
  JPanel row(Component... items) {
    JPanel p = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
    for (Component c : items) {
      if (c instanceof AbstractButton b) {
        b.setFocusable(false);
      }
      p.add(c);
    }
    add(p, null);
    return p;
  }

  @Override
  public Dimension getMaximumSize() {
    return new Dimension(Integer.MAX_VALUE, getPreferredSize().height);
  }
}
