package org.swim2d.gui.view;

import java.awt.geom.Point2D;
import org.swim2d.gui.scene.CameraHint;

/**
 * The view onto the world: centre (m), scale (px per m, y up) and the viewport size in pixels. Pan by a pixel
 * offset, zoom about a screen point (that point stays under the cursor), or follow a world x.
 */
public final class Camera {
  public static final double MIN_SCALE = 2;
  public static final double MAX_SCALE = 2000;

  private double centerX;
  private double centerY;
  private double scale;
  private int width = 700;
  private int height = 700;

  public Camera(CameraHint hint) {
    set(hint);
  }

  public void set(CameraHint hint) {
    centerX = hint.x();
    centerY = hint.y();
    scale = hint.scale();
  }

  public void setViewport(int w, int h) {
    width = Math.max(1, w);
    height = Math.max(1, h);
  }

  public int width() {
    return width;
  }

  public int height() {
    return height;
  }

  public double centerX() {
    return centerX;
  }

  public double centerY() {
    return centerY;
  }

  public double scale() {
    return scale;
  }

  public double screenX(double x) {
    return width / 2.0 + (x - centerX) * scale;
  }

  public double screenY(double y) {
    return height / 2.0 - (y - centerY) * scale;
  }

  public double worldX(double sx) {
    return centerX + (sx - width / 2.0) / scale;
  }

  public double worldY(double sy) {
    return centerY - (sy - height / 2.0) / scale;
  }

  public Point2D.Double toWorld(double sx, double sy) {
    return new Point2D.Double(worldX(sx), worldY(sy));
  }

  /** Moves the view by a mouse drag of (dx, dy) pixels: the world moves with the mouse. */
  public void pan(double dxPixels, double dyPixels) {
    centerX -= dxPixels / scale;
    centerY += dyPixels / scale;
  }

  /** Multiplies the scale by {@code factor}, keeping the world point under (sx, sy) where it is. */
  public void zoomAt(double sx, double sy, double factor) {
    double wx = worldX(sx);
    double wy = worldY(sy);
    scale = Math.max(MIN_SCALE, Math.min(MAX_SCALE, scale * factor));
    centerX = wx - (sx - width / 2.0) / scale;
    centerY = wy + (sy - height / 2.0) / scale;
  }

  /** Centres the view on world x (the follow camera; y stays). */
  public void followX(double x) {
    centerX = x;
  }
}
