package org.swim2d.gui;

import java.awt.Robot;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import org.swim2d.gui.ui.SwimFrame;

/**
 * Takes a screenshot of the real window for a person to look at (run under xvfb-run, not a test):
 * {@code ScreenshotHarness OUT.png [character [params.csv]] [scene=NAME] [steps=N] [draw=drag,submerged,...]
 * [optimize=SECONDS] [size=WxH] [edit=FROM.json]}. {@code edit} copies FROM.json over the scene's character file
 * (a file of yours, never a shipped one) once the steps are done and lets the window notice, as if an editor had
 * saved it.
 */
public final class ScreenshotHarness {
  private ScreenshotHarness() {}

  public static void main(String[] args) throws Exception {
    Path out = Path.of(args[0]);
    List<String> positional = Arrays.stream(args).skip(1).filter(a -> !a.contains("=")).toList();
    Map<String, String> opts = new HashMap<>();
    Arrays.stream(args).skip(1).filter(a -> a.contains("=")).forEach(a -> opts.put(a.substring(0, a.indexOf('=')),
        a.substring(a.indexOf('=') + 1)));
    SwimFrame[] f = new SwimFrame[1];
    String[] size = opts.getOrDefault("size", "1280x800").split("x");
    SwingUtilities.invokeAndWait(() -> {
      f[0] = SwimGui.open(positional.toArray(String[]::new));
      f[0].setBounds(0, 0, Integer.parseInt(size[0]), Integer.parseInt(size[1]));
      f[0].validate();
      var app = f[0].app();
      if (opts.containsKey("scene")) {
        app.scenes().stream().filter(s -> s.name().startsWith(opts.get("scene"))).findFirst().ifPresent(app::load);
      }
      for (String d : opts.getOrDefault("draw", "").split(",")) {
        switch (d) {
          case "drag" -> app.display().draw().dragVectors = true;
          case "submerged" -> app.display().draw().submerged = true;
          case "buoyancy" -> app.display().draw().buoyancy = true;
          case "stats" -> app.display().draw().stats = true;
          case "help" -> app.display().draw().help = true;
          case "nojoints" -> app.display().draw().joints = false;
          default -> { }
        }
      }
      app.display().drawingChanged();
      app.playback().setPaused(true);
    });
    int steps = Integer.parseInt(opts.getOrDefault("steps", "120"));
    SwingUtilities.invokeAndWait(() -> {
      for (int k = 0; k < steps; k++) {
        f[0].app().playback().stepOnce();
      }
    });
    if (opts.containsKey("edit")) {
      Path character = f[0].app().simulation().scene().parts().get(0).spec().source();
      java.nio.file.Files.copy(Path.of(opts.get("edit")), character,
          java.nio.file.StandardCopyOption.REPLACE_EXISTING);
      SwingUtilities.invokeAndWait(() -> f[0].app().checkFiles());
    }
    if (opts.containsKey("optimize")) {
      SwingUtilities.invokeAndWait(() -> {
        f[0].app().playback().setPaused(false);
        f[0].optimizePanel().start();
        f[0].start();
      });
      Thread.sleep((long) (1000 * Double.parseDouble(opts.get("optimize"))));
    }
    if (opts.containsKey("running")) {
      SwingUtilities.invokeAndWait(() -> f[0].app().playback().setPaused(false));
    }
    Robot robot = new Robot();
    robot.waitForIdle();
    SwingUtilities.invokeAndWait(() -> f[0].getRootPane().paintImmediately(f[0].getRootPane().getBounds()));
    robot.waitForIdle();
    Thread.sleep(400);
    ImageIO.write(robot.createScreenCapture(f[0].getBounds()), "png", out.toFile());
    SwingUtilities.invokeAndWait(() -> f[0].shutdown());
    System.exit(0);
  }
}
