package org.swim2d.report;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.swim2d.control.Episode;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.LoadedScene;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.SceneLoader;
import org.swim2d.gui.scene.ScenePart;
import org.swim2d.gui.sim.Simulation;
import org.swim2d.gui.sim.SwimmerStats;
import org.swim2d.gui.view.Camera;
import org.swim2d.gui.view.DrawOptions;
import org.swim2d.gui.view.FrameRenderer;
import org.swim2d.gui.view.Overlay;

/**
 * A vertical strip of snapshots of one scene (several characters starting at the same point and passing through
 * each other, as in the paper's Figure 5), drawn by the GUI's own renderer with no display. The camera is fixed
 * for the whole strip and frames every body of the episode (found by a dry run).
 */
final class SceneStrip {
  /**
   * One character of the scene.
   *
   * @param character id
   * @param experiment experiment name
   * @param params parameter file
   * @param color drawing colour, or null for the character's own
   * @param label caption text
   */
  public record Part(String character, String experiment, Path params, Color color, String label) {}

  private final CharacterLibrary library;
  private final int width;
  private final int height;

  /**
   * @param width strip width, px
   * @param height height of one snapshot, px
   */
  public SceneStrip(CharacterLibrary library, int width, int height) {
    this.library = library;
    this.width = width;
    this.height = height;
  }

  /** Draws {@code parts} at each of {@code times} (s) into {@code file} (PNG). */
  public void write(String title, List<Part> parts, double[] times, Path file) throws IOException {
    List<ScenePart> sp = new ArrayList<>();
    for (Part p : parts) {
      sp.add(new ScenePart(p.character(), p.experiment(), p.params(), p.color()));
    }
    Scene scene = Scene.of(title, "report", sp, CameraHint.DEFAULT);
    LoadedScene loaded = new SceneLoader(library).load(scene);
    EpisodeSettings settings = loaded.parts().isEmpty() ? EpisodeSettings.defaults()
        : EpisodeSettings.defaults().withWorld(loaded.parts().get(0).experiment().world()); // its stepping
    double end = 0;
    for (double t : times) {
      end = Math.max(end, t);
    }
    Camera cam = frame(loaded, settings, end, captionHeight(parts.size()));
    Simulation sim = new Simulation(loaded, settings);
    DrawOptions opt = new DrawOptions();
    opt.hud = false;
    opt.shoulderPhase = false;
    FrameRenderer renderer = new FrameRenderer();
    int top = 26;
    BufferedImage strip = new BufferedImage(width, top + height * times.length, BufferedImage.TYPE_INT_RGB);
    Graphics2D g = strip.createGraphics();
    titleBand(g, title, width, top);
    for (int k = 0; k < times.length; k++) {
      long target = Episode.stepsFor(times[k], sim.episode().dt());
      while (sim.episode().steps() < target && sim.step()) {
        // stepping
      }
      int y0 = top + k * height;
      g.drawImage(renderer.image(sim, cam, opt, Overlay.offline("")), 0, y0, null);
      g.setFont(new Font(Font.MONOSPACED, Font.BOLD, 13));
      g.setColor(Color.WHITE);
      g.drawString(String.format(Locale.ROOT, "t = %5.2f s", sim.episode().time()), 8, y0 + 18);
      List<SwimmerStats> stats = sim.hud().swimmers();
      for (int i = 0; i < stats.size() && i < parts.size(); i++) {
        Color c = parts.get(i).color() != null ? parts.get(i).color() : Color.WHITE;
        g.setColor(c.brighter());
        g.drawString(String.format(Locale.ROOT, "%s  x = %6.2f m", parts.get(i).label(), stats.get(i).x()),
            130, y0 + 18 + 15 * i);
      }
      g.setColor(Color.BLACK);
      g.drawLine(0, y0, width, y0);
    }
    g.dispose();
    Files.createDirectories(file.toAbsolutePath().getParent());
    ImageIO.write(strip, "png", file.toFile());
  }

  /** The white band with the figure's title at the top of a picture (shared by the report's pictures). */
  static void titleBand(Graphics2D g, String title, int width, int top) {
    g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
    g.setColor(Color.WHITE);
    g.fillRect(0, 0, width, top);
    g.setColor(Color.BLACK);
    g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 14));
    g.drawString(title, 8, 18);
  }

  /** Pixels at the top of a snapshot taken by its captions: the time line and one line per part. */
  private static int captionHeight(int parts) {
    return 24 + 15 * Math.max(0, Math.max(1, parts) - 1);
  }

  /**
   * A camera that keeps every body of the episode up to {@code end} in view, below the top {@code caption}
   * pixels of the snapshot (so no caption line covers the water line or a body).
   */
  private Camera frame(LoadedScene loaded, EpisodeSettings settings, double end, int caption) {
    Simulation dry = new Simulation(loaded, settings);
    double minX = Double.POSITIVE_INFINITY;
    double maxX = Double.NEGATIVE_INFINITY;
    double minY = Double.POSITIVE_INFINITY;
    double maxY = Double.NEGATIVE_INFINITY;
    long steps = Episode.stepsFor(end, dry.episode().dt());
    for (long k = 0; k <= steps; k++) {
      for (int s = 0; s < dry.episode().swimmerCount(); s++) {
        var sw = dry.episode().swimmer(s);
        for (int b = 0; b < sw.bodyCount(); b++) {
          // the shapes' bounding boxes, not the centres: a long paddle must not be cut at the frame's edge
          for (var fx = sw.body(b).getFixtureList(); fx != null; fx = fx.getNext()) {
            var box = fx.getAABB(0);
            minX = Math.min(minX, box.lowerBound.x);
            maxX = Math.max(maxX, box.upperBound.x);
            minY = Math.min(minY, box.lowerBound.y);
            maxY = Math.max(maxY, box.upperBound.y);
          }
        }
      }
      if (k < steps && !dry.step()) {
        break;
      }
    }
    double surface = settings.fluid().surfaceHeight();
    minY = Math.min(minY, surface - 0.5);
    maxY = Math.max(maxY, surface + 0.5);
    double margin = 0.5;
    int usable = Math.max(20, height - caption - 20);
    double scale = Math.min(width / (maxX - minX + 2 * margin), usable / (maxY - minY + 2 * margin));
    scale = Math.max(Camera.MIN_SCALE, Math.min(scale, 160));
    // Centre the content in the band between the captions and the bottom 20 px (the axis labels).
    double bandCentrePx = caption + usable / 2.0;
    double centreY = (minY + maxY) / 2 + (bandCentrePx - height / 2.0) / scale;
    Camera cam = new Camera(new CameraHint((minX + maxX) / 2, centreY, scale));
    cam.setViewport(width, height);
    return cam;
  }
}
