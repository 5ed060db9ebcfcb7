package org.swim2d.gui.ui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.FlowLayout;
import javax.swing.AbstractButton;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;

/**
 * A titled group of the side panel: rows stacked top to bottom at their preferred heights, left-aligned, panels
 * stretched to the panel's width (a box layout: unlike a grid bag, it never falls back to minimum sizes when a row
 * is wider than the panel).
 */
class Section extends JPanel {
  Section(String title) {
    setLayout(new BoxLayout(this, BoxLayout.Y_AXIS));
    setAlignmentX(LEFT_ALIGNMENT);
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
    if (c instanceof JComponent j) {
      j.setAlignmentX(LEFT_ALIGNMENT);
      if (j instanceof JPanel && !(j instanceof Section)) {
        j.setMaximumSize(new Dimension(Integer.MAX_VALUE, j.getPreferredSize().height));
      }
    }
    if (getComponentCount() > 0) {
      super.add(Box.createVerticalStrut(2));
    }
    super.add(c);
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

  /** A label and a component that takes the rest of the row. */
  static JPanel labelled(String label, Component c) {
    JPanel p = new JPanel(new BorderLayout(6, 0));
    p.add(new JLabel(label), BorderLayout.WEST);
    p.add(c, BorderLayout.CENTER);
    return p;
  }

  @Override
  public Dimension getMaximumSize() {
    return new Dimension(Integer.MAX_VALUE, getPreferredSize().height);
  }
}
