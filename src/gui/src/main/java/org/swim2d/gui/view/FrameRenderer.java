package org.swim2d.gui.view;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import org.swim2d.gui.sim.Simulation;

/** One frame: the world, then the HUD over it. The window, the recorder and the render command all draw this. */
public final class FrameRenderer {
  private final WorldRenderer world = new WorldRenderer();
  private final HudRenderer hud = new HudRenderer();

  public void draw(Graphics2D g, Simulation sim, Camera cam, DrawOptions opt, Overlay ov) {
    world.draw(g, sim, cam, opt);
    hud.draw(g, sim, cam, opt, ov);
  }

  /** The frame as an image of the camera's viewport size (works headless). */
  public BufferedImage image(Simulation sim, Camera cam, DrawOptions opt, Overlay ov) {
    BufferedImage img = new BufferedImage(cam.width(), cam.height(), BufferedImage.TYPE_INT_RGB);
    Graphics2D g = img.createGraphics();
    try {
      draw(g, sim, cam, opt, ov);
    } finally {
      g.dispose();
    }
    return img;
  }
}
