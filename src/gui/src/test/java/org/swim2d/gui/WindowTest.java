package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.awt.Color;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.swim2d.gui.ui.SwimFrame;
import org.swim2d.gui.view.Palette;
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
      frame.app().setPaused(true);
    });
    Robot robot = new Robot();
    robot.waitForIdle();
    SwingUtilities.invokeAndWait(() -> {
      for (int k = 0; k < 90; k++) {
        frame.app().stepOnce();
      }
      frame.app().draw().dragVectors = true;
      frame.view().paintImmediately(0, 0, frame.view().getWidth(), frame.view().getHeight());
    });
    robot.waitForIdle();
    Thread.sleep(300);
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
