package org.swim2d.gui.ui;

import java.awt.BasicStroke;
import java.awt.Dimension;
import java.awt.Graphics2D;
import java.awt.Graphics;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Line2D;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.jbox2d.common.Vec2;
import org.swim2d.gui.scene.Palette;

/**
 * The world panel: paints the current frame and turns the mouse and keys into the testbed's gestures (facts
 * section 10): left-drag grabs (on a body) or sets and moves a target to swim to (in the water), shift-left-drag aims and fires a bomb, ctrl-click toggles static, right- or
 * middle-drag pans, the wheel zooms about the cursor; keys as in {@link org.swim2d.gui.view.Keys}.
 */
public final class WorldView extends JComponent {
  private final SwimApp app;
  private int lastX;
  private int lastY;
  private Vec2 aimFrom;
  private Vec2 aimTo;
  private boolean panning;
  private boolean targeting;

  public WorldView(SwimApp app) {
    this.app = app;
    setPreferredSize(new Dimension(760, 700));
    setFocusable(true);
    setOpaque(true);
    setToolTipText(null);
    MouseAdapter mouse = new MouseAdapter() {
      @Override
      public void mousePressed(MouseEvent e) {
        requestFocusInWindow();
        lastX = e.getX();
        lastY = e.getY();
        Vec2 p = app.hands().toWorld(e.getX(), e.getY());
        if (SwingUtilities.isLeftMouseButton(e)) {
          if ((e.getModifiersEx() & InputEvent.CTRL_DOWN_MASK) != 0) {
            app.hands().toggleStatic(p);
          } else if ((e.getModifiersEx() & InputEvent.SHIFT_DOWN_MASK) != 0) {
            aimFrom = p;
            aimTo = p;
          } else if (!app.hands().grab(p)) {
            targeting = app.steering().steerTo(p); // in the water, not on a body: a target to swim to
          }
        } else {
          panning = true;
        }
        repaint();
      }

      @Override
      public void mouseDragged(MouseEvent e) {
        Vec2 p = app.hands().toWorld(e.getX(), e.getY());
        if (panning) {
          app.display().camera().pan(e.getX() - lastX, e.getY() - lastY);
          if (app.playback().follow()) {
            app.playback().setFollow(false);
          }
        } else if (aimFrom != null) {
          aimTo = p;
        } else if (targeting) {
          app.steering().steerTo(p);
        } else {
          app.hands().drag(p);
        }
        lastX = e.getX();
        lastY = e.getY();
        repaint();
      }

      @Override
      public void mouseReleased(MouseEvent e) {
        if (aimFrom != null) {
          app.hands().fireBomb(aimFrom, app.hands().toWorld(e.getX(), e.getY()));
          aimFrom = null;
          aimTo = null;
        }
        panning = false;
        targeting = false;
        app.hands().release();
        repaint();
      }

      @Override
      public void mouseWheelMoved(MouseWheelEvent e) {
        double notches = e.getPreciseWheelRotation();
        app.display().camera().zoomAt(e.getX(), e.getY(), Math.pow(notches < 0 ? 1.05 : 0.95, Math.abs(notches)));
        repaint();
      }
    };
    addMouseListener(mouse);
    addMouseMotionListener(mouse);
    addMouseWheelListener(mouse);
    bindKeys();
  }

  private void bindKeys() {
    key("P", app.playback()::togglePause);
    key("S", app.playback()::stepOnce);
    key("R", app::reset);
    key("OPEN_BRACKET", () -> app.next(-1));
    key("CLOSE_BRACKET", () -> app.next(1));
    key("COMMA", () -> app.playback().changeSpeed(-1));
    key("PERIOD", () -> app.playback().changeSpeed(1));
    key("F", () -> app.playback().setFollow(!app.playback().follow()));
    key("C", app.display()::resetCamera);
    key("SPACE", app.hands()::launchBomb);
    key("L", this::choosePath);
    key("X", app.steering()::stopSteering);
    key("M", this::chooseStrokes);
    key("H", this::toggleHelp);
    key("F1", this::toggleHelp);
  }

  private void choosePath() {
    java.nio.file.Path root = app.registry().paths().root();
    java.nio.file.Path paths = root.resolve("paths");
    JFileChooser chooser = new JFileChooser((java.nio.file.Files.isDirectory(paths) ? paths : root).toFile());
    chooser.setFileFilter(new FileNameExtensionFilter("Path files (*.json)", "json"));
    if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
      app.steering().loadPath(chooser.getSelectedFile().toPath());
    }
  }

  /** M: the cruise stroke of a set of manoeuvre strokes (its climb, dive and turn beside it). */
  private void chooseStrokes() {
    java.nio.file.Path root = app.registry().paths().root();
    java.nio.file.Path params = root.resolve("params");
    JFileChooser chooser = new JFileChooser((java.nio.file.Files.isDirectory(params) ? params : root).toFile());
    chooser.setDialogTitle("Cruise stroke (<prefix>_cruise.csv; climb, dive and turn beside it)");
    chooser.setFileFilter(new FileNameExtensionFilter("Cruise strokes (*_cruise.csv)", "csv"));
    if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
      app.steering().loadStrokes(chooser.getSelectedFile().toPath());
    }
  }

  private void toggleHelp() {
    app.display().draw().help = !app.display().draw().help;
    app.display().drawingChanged();
  }

  private void key(String name, Runnable action) {
    KeyStroke stroke = KeyStroke.getKeyStroke(name);
    getInputMap(WHEN_FOCUSED).put(stroke, name);
    getActionMap().put(name, new AbstractAction() {
      @Override
      public void actionPerformed(ActionEvent e) {
        action.run();
        repaint();
      }
    });
  }

  @Override
  protected void paintComponent(Graphics g0) {
    Graphics2D g = (Graphics2D) g0.create();
    try {
      Display d = app.display();
      d.camera().setViewport(getWidth(), getHeight());
      d.renderer().draw(g, app.simulation(), d.camera(), d.draw(), d.overlay(true));
      if (aimFrom != null && aimTo != null) {
        g.setColor(Palette.BOMB);
        g.setStroke(new BasicStroke(1.5f));
        var cam = d.camera();
        g.draw(new Line2D.Double(cam.screenX(aimFrom.x), cam.screenY(aimFrom.y), cam.screenX(aimTo.x),
            cam.screenY(aimTo.y)));
      }
    } finally {
      g.dispose();
    }
  }
}
