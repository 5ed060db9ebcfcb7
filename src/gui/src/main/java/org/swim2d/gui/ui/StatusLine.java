package org.swim2d.gui.ui;

import java.awt.Component;
import javax.swing.JOptionPane;

/**
 * The window's messages: the status line the view shows (what was reloaded, recorded or steered) and the last
 * one-line error, shown in a dialog when there is a window; headless tests read {@link #lastError()}.
 */
public final class StatusLine {
  private Component dialogParent;
  private String text;
  private String lastError;

  /** Where error dialogs appear; null shows none. */
  public void setDialogParent(Component parent) {
    dialogParent = parent;
  }

  /** The status line, or null for none. */
  public String text() {
    return text;
  }

  public void set(String s) {
    text = s;
  }

  /** Shows a one-line error in a dialog (if there is a window) and remembers it. */
  public void error(String message) {
    remember(message);
    if (dialogParent != null) {
      JOptionPane.showMessageDialog(dialogParent, message, "swim2d", JOptionPane.ERROR_MESSAGE);
    }
  }

  /** Remembers an error that is shown on the screen instead of in a dialog (a scene file that stopped loading). */
  void remember(String message) {
    lastError = message;
  }

  public String lastError() {
    return lastError;
  }
}
