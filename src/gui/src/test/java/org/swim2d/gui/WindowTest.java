package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.awt.Color;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.swim2d.gui.scene.Palette;
import org.swim2d.gui.ui.SwimFrame;
import org.swim2d.gui.view.WorldRenderer;

/**
 * The real window (skipped without a display; run under xvfb-run): opens the tadpole, steps it, takes a Robot
 * screenshot and checks that the water and the creature are drawn in their colours. The screenshots are kept in
 * target/screenshots/ for a person to look at.
 */
class WindowTest {
  private SwimFrame frame;

  @AfterEach
  void close() throws Exception {
    if (frame != null) {
      SwingUtilities.invokeAndWait(() -> frame.shutdown());
    }
  }

  @Test
  void tadpoleWindowShowsWaterAndCreature() throws Exception {
    assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under xvfb-run");
    SwingUtilities.invokeAndWait(() -> {
      frame = SwimGui.open("tadpole");
      frame.setBounds(0, 0, 1280, 860);
      frame.validate();
      frame.app().playback().setPaused(true);
    });
    Robot robot = new Robot();
    robot.waitForIdle();
    SwingUtilities.invokeAndWait(() -> {
      for (int k = 0; k < 90; k++) {
        frame.app().playback().stepOnce();
      }
      frame.app().display().draw().dragVectors = true;
      frame.view().paintImmediately(0, 0, frame.view().getWidth(), frame.view().getHeight());
    });
    robot.waitForIdle();
    SwingUtilities.invokeAndWait(() -> java.awt.Toolkit.getDefaultToolkit().sync()); // drawn to the screen
    robot.waitForIdle();
    Point at = frame.view().getLocationOnScreen();
    Rectangle area = new Rectangle(at.x, at.y, frame.view().getWidth(), frame.view().getHeight());
    BufferedImage view = robot.createScreenCapture(area);
    BufferedImage window = robot.createScreenCapture(frame.getBounds());
    Path out = Paths.get("target", "screenshots");
    Files.createDirectories(out);
    ImageIO.write(window, "png", out.resolve("window-tadpole.png").toFile());
    ImageIO.write(view, "png", out.resolve("view-tadpole.png").toFile());

    assertEquals(90, frame.app().simulation().episode().steps());
    Color sky = Palette.SKY;
    Color water = blend(Palette.WATER, sky);
    Color body = blend(Palette.alpha(Palette.character(0), WorldRenderer.FILL_ALPHA), water);
    int waterPixels = count(view, water, 6);
    int bodyPixels = count(view, body, 14) + count(view, Palette.character(0), 14);
    int pixels = view.getWidth() * view.getHeight();
    assertTrue(waterPixels > pixels / 5, "water pixels: " + waterPixels + " of " + pixels);
    assertTrue(bodyPixels > 300, "creature pixels: " + bodyPixels);
  }

  @Test
  void keysAndMouseDriveTheWindow() throws Exception {
    assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under xvfb-run");
    // The frame loop reads a clock the test moves: the window advances exactly as far as the test says, however
    // slow the machine (the timer's frames in between see no time pass).
    java.util.concurrent.atomic.AtomicLong clock = new java.util.concurrent.atomic.AtomicLong(1_000_000_000L);
    SwingUtilities.invokeAndWait(() -> {
      frame = SwimGui.open("paddle");
      frame.setBounds(0, 0, 1280, 860);
      frame.validate();
      frame.app().playback().setPaused(true);
      frame.useClock(clock::get);
      frame.start();
    });
    Robot robot = new Robot();
    robot.setAutoDelay(20);
    robot.waitForIdle();
    var app = frame.app();
    Point at = frame.view().getLocationOnScreen();
    // Click the view to give it the keys, then resume with P.
    robot.mouseMove(at.x + 40, at.y + 40);
    robot.mousePress(InputEvent.BUTTON3_DOWN_MASK);
    robot.mouseRelease(InputEvent.BUTTON3_DOWN_MASK);
    robot.waitForIdle();
    type(robot, KeyEvent.VK_P);
    robot.waitForIdle();
    assertTrue(!app.playback().paused(), "P resumes");
    assertEquals(0, app.simulation().episode().steps(), "no time has passed");
    for (int k = 0; k < 5; k++) { // five frames of 0.1 s (the most one frame counts): 6 steps each at 60 Hz
      clock.addAndGet(100_000_000L);
      SwingUtilities.invokeAndWait(() -> frame.frame());
    }
    assertEquals(30, app.simulation().episode().steps(), "P resumed real-time playback");
    type(robot, KeyEvent.VK_P);
    robot.waitForIdle();
    assertTrue(app.playback().paused());
    long steps = app.simulation().episode().steps();
    type(robot, KeyEvent.VK_S);
    robot.waitForIdle();
    assertEquals(steps + 1, app.simulation().episode().steps(), "S steps once");
    type(robot, KeyEvent.VK_SPACE);
    robot.waitForIdle();
    assertEquals(1, app.simulation().interaction().bombs().size(), "space launches a bomb");
    // Left-drag on the deck grabs it with a mouse joint.
    var deck = app.simulation().episode().swimmer().root().getPosition();
    int sx = at.x + (int) Math.round(app.display().camera().screenX(deck.x));
    int sy = at.y + (int) Math.round(app.display().camera().screenY(deck.y));
    robot.mouseMove(sx, sy);
    robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
    robot.mouseMove(sx, sy - 60);
    robot.waitForIdle();
    assertTrue(app.simulation().interaction().grabbed() != null, "left-drag grabs the body under the mouse");
    robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
    robot.waitForIdle();
    assertTrue(app.simulation().interaction().grabbed() == null);
    double scale = app.display().camera().scale();
    robot.mouseWheel(-1);
    robot.waitForIdle();
    assertEquals(scale * 1.05, app.display().camera().scale(), 1e-6, "wheel zooms");
    String before = app.scene().name();
    type(robot, KeyEvent.VK_CLOSE_BRACKET);
    robot.waitForIdle();
    assertTrue(!app.scene().name().equals(before), "] goes to the next scene");
    type(robot, KeyEvent.VK_OPEN_BRACKET);
    robot.waitForIdle();
    assertEquals(before, app.scene().name(), "[ comes back");
    type(robot, KeyEvent.VK_H);
    robot.waitForIdle();
    assertTrue(app.display().draw().help, "H shows the help overlay");
    BufferedImage shot = robot.createScreenCapture(frame.getBounds());
    Files.createDirectories(Paths.get("target", "screenshots"));
    ImageIO.write(shot, "png", Paths.get("target", "screenshots", "window-keys.png").toFile());
  }

  private static void type(Robot robot, int key) {
    robot.keyPress(key);
    robot.keyRelease(key);
  }

  private static Color blend(Color fg, Color bg) {
    double a = fg.getAlpha() / 255.0;
    return new Color((int) Math.round(fg.getRed() * a + bg.getRed() * (1 - a)),
        (int) Math.round(fg.getGreen() * a + bg.getGreen() * (1 - a)),
        (int) Math.round(fg.getBlue() * a + bg.getBlue() * (1 - a)));
  }

  private static int count(BufferedImage img, Color c, int tolerance) {
    int n = 0;
    for (int y = 0; y < img.getHeight(); y++) {
      for (int x = 0; x < img.getWidth(); x++) {
        int rgb = img.getRGB(x, y);
        if (Math.abs(((rgb >> 16) & 255) - c.getRed()) <= tolerance
            && Math.abs(((rgb >> 8) & 255) - c.getGreen()) <= tolerance
            && Math.abs((rgb & 255) - c.getBlue()) <= tolerance) {
          n++;
        }
      }
    }
    return n;
  }
}
