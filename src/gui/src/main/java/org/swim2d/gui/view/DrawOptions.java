package org.swim2d.gui.view;

/** The drawing checkboxes: which layers the renderer draws. Mutable, shared by the panel and the renderers. */
public final class DrawOptions {
  public boolean water = true;
  public boolean bodies = true;
  public boolean joints = true;
  public boolean dragVectors;
  public boolean liftVectors;
  public boolean submerged;
  public boolean buoyancy;
  public boolean shoulderPhase = true;
  public boolean grid = true;
  public boolean hud = true;
  public boolean stats;
  public boolean help;

  public DrawOptions copy() {
    DrawOptions d = new DrawOptions();
    d.water = water;
    d.bodies = bodies;
    d.joints = joints;
    d.dragVectors = dragVectors;
    d.liftVectors = liftVectors;
    d.submerged = submerged;
    d.buoyancy = buoyancy;
    d.shoulderPhase = shoulderPhase;
    d.grid = grid;
    d.hud = hud;
    d.stats = stats;
    d.help = help;
    return d;
  }
}
