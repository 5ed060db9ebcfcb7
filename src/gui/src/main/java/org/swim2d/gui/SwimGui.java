package org.swim2d.gui;

import com.formdev.flatlaf.FlatDarkLaf;
import java.nio.file.Path;
import java.util.Arrays;
import javax.swing.SwingUtilities;
import javax.swing.UIManager;
import org.swim2d.gui.render.RenderCommand;
import org.swim2d.gui.scene.ProjectPaths;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.ui.SwimApp;
import org.swim2d.gui.ui.SwimFrame;

/**
 * {@code java -jar swim-gui.jar [<character> [<params.csv>]]} opens the swim testbed (with no argument: the tadpole
 * with its shipped parameters); {@code java -jar swim-gui.jar render ...} draws an episode with no display
 * ({@link RenderCommand}).
 */
public final class SwimGui {
  private SwimGui() {}

  public static void main(String[] args) throws Exception {
    if (args.length > 0 && args[0].equals("render")) {
      System.setProperty("java.awt.headless", "true");
      System.exit(RenderCommand.run(Arrays.copyOfRange(args, 1, args.length)));
    }
    if (args.length > 2 || (args.length > 0 && (args[0].equals("--help") || args[0].equals("-h")))) {
      System.out.println("usage: swim-gui [<character> [<params.csv>]]\n"
          + "       swim-gui render <character> [<experiment>] <params.csv> --out FILE.gif|FILE.png [--seconds T]");
      System.exit(args.length > 2 ? 2 : 0);
    }
    if (java.awt.GraphicsEnvironment.isHeadless()) {
      System.err.println("swim-gui: no display (DISPLAY is not set); 'swim-gui render ...' draws without one");
      System.exit(2);
    }
    SwingUtilities.invokeAndWait(() -> open(args).start());
  }

  /** Builds and shows the window on the Swing thread, with the scene the arguments name; returns it not started. */
  public static SwimFrame open(String... args) {
    try {
      UIManager.setLookAndFeel(new FlatDarkLaf());
    } catch (Exception e) {
      // keep the default look
    }
    SceneRegistry registry = new SceneRegistry(ProjectPaths.locate());
    SwimApp app = new SwimApp(registry);
    SwimFrame frame = new SwimFrame(app);
    frame.setVisible(true);
    String character = args.length > 0 ? args[0] : "tadpole";
    Path params = args.length > 1 ? Path.of(args[1]) : null;
    Scene first = registry.forCharacter(character, params);
    if (!app.load(first) && !app.scenes().isEmpty()) {
      app.load(app.scenes().get(0));
    }
    return frame;
  }
}
