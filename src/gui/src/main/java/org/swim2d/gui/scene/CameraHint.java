package org.swim2d.gui.scene;

/**
 * Where a scene's camera starts (docs/original.md section 10): centre in world metres and scale in pixels per metre.
 *
 * @param x world x of the view centre, m
 * @param y world y of the view centre, m
 * @param scale pixels per metre
 */
public record CameraHint(double x, double y, double scale) {
  /** The original's default: centre (0, 10), 100 px/m. */
  public static final CameraHint DEFAULT = new CameraHint(0, 10, 100);
  /** The original's multi-paddle scenes: centre (5, 10), 40 px/m. */
  public static final CameraHint WIDE = new CameraHint(5, 10, 40);
}
