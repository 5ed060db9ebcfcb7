package org.swim2d.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.swim2d.control.spec.BodyPlan;
import org.swim2d.control.spec.BodySpec;
import org.swim2d.control.spec.JointSpec;
import org.swim2d.control.spec.Point;
import org.swim2d.control.spec.ShapeSpec;

/**
 * Bodies side by side at rest, in their build pose, one row each and all at the same scale (the file's body above
 * the evolved ones), with the joints marked: what an optimized morphology looks like next to the original.
 */
final class BodyGallery {
  /**
   * One row.
   *
   * @param label caption
   * @param plan the body
   * @param color fill for bodies without a colour of their own
   */
  public record Row(String label, BodyPlan plan, Color color) {}

  private static final Color BACKGROUND = new Color(22, 25, 31);
  private static final Color TEXT = new Color(235, 238, 245);
  private static final Color JOINT = new Color(240, 240, 240);

  private final int width;
  private final int rowHeight;

  /**
   * @param width picture width, px
   * @param rowHeight height of one row, px
   */
  public BodyGallery(int width, int rowHeight) {
    this.width = width;
    this.rowHeight = rowHeight;
  }

  /** Draws {@code rows} under {@code title} into {@code file} (PNG). */
  public void write(String title, List<Row> rows, Path file) throws IOException {
    double minX = Double.POSITIVE_INFINITY;
    double maxX = Double.NEGATIVE_INFINITY;
    double minY = Double.POSITIVE_INFINITY;
    double maxY = Double.NEGATIVE_INFINITY;
    for (Row r : rows) {
      for (BodySpec b : r.plan().bodies()) {
        for (Point p : outline(b)) {
          minX = Math.min(minX, p.x());
          maxX = Math.max(maxX, p.x());
          minY = Math.min(minY, p.y());
          maxY = Math.max(maxY, p.y());
        }
      }
    }
    int top = 28;
    int left = 230;
    double scale = Math.min((width - left - 20) / (maxX - minX), (rowHeight - 16) / (maxY - minY));
    BufferedImage img = new BufferedImage(width, top + rowHeight * rows.size(), BufferedImage.TYPE_INT_RGB);
    Graphics2D g = img.createGraphics();
    g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
    SceneStrip.titleBand(g, title, width, top);
    for (int k = 0; k < rows.size(); k++) {
      Row r = rows.get(k);
      int y0 = top + k * rowHeight;
      g.setColor(BACKGROUND);
      g.fillRect(0, y0, width, rowHeight);
      g.setColor(new Color(60, 64, 72));
      g.drawLine(0, y0, width, y0);
      g.setColor(TEXT);
      g.setFont(new Font(Font.MONOSPACED, Font.BOLD, 12));
      int ty = y0 + 18;
      for (String line : r.label().split("\n")) {
        g.drawString(line, 8, ty);
        ty += 15;
      }
      double cy = y0 + rowHeight / 2.0;
      double midY = (minY + maxY) / 2;
      for (BodySpec b : r.plan().bodies()) {
        Path2D.Double path = new Path2D.Double();
        List<Point> pts = outline(b);
        for (int i = 0; i < pts.size(); i++) {
          double px = left + (pts.get(i).x() - minX) * scale;
          double py = cy - (pts.get(i).y() - midY) * scale;
          if (i == 0) {
            path.moveTo(px, py);
          } else {
            path.lineTo(px, py);
          }
        }
        path.closePath();
        Color c = b.color() != null ? Color.decode(b.color()) : r.color();
        g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 200));
        g.fill(path);
        g.setColor(c.brighter());
        g.setStroke(new BasicStroke(1.2f));
        g.draw(path);
      }
      g.setColor(JOINT);
      for (JointSpec j : r.plan().joints()) {
        double px = left + (j.anchor().x() - minX) * scale;
        double py = cy - (j.anchor().y() - midY) * scale;
        g.fill(new Ellipse2D.Double(px - 3, py - 3, 6, 6));
      }
    }
    g.dispose();
    Files.createDirectories(file.toAbsolutePath().getParent());
    ImageIO.write(img, "png", file.toFile());
  }

  /** The body's outline in the build frame (a disc as a 32-gon). */
  static List<Point> outline(BodySpec b) {
    List<Point> local = new ArrayList<>();
    ShapeSpec s = b.shape();
    if (s instanceof ShapeSpec.Box box) {
      double w = box.width() / 2;
      double h = box.height() / 2;
      local.addAll(List.of(new Point(-w, -h), new Point(w, -h), new Point(w, h), new Point(-w, h)));
    } else if (s instanceof ShapeSpec.Circle c) {
      for (int i = 0; i < 32; i++) {
        double a = 2 * Math.PI * i / 32;
        local.add(new Point(c.radius() * Math.cos(a), c.radius() * Math.sin(a)));
      }
    } else {
      local.addAll(((ShapeSpec.Polygon) s).vertices());
    }
    double cos = Math.cos(b.angle());
    double sin = Math.sin(b.angle());
    List<Point> out = new ArrayList<>(local.size());
    for (Point p : local) {
      out.add(new Point(b.position().x() + cos * p.x() - sin * p.y(), b.position().y() + sin * p.x() + cos * p.y()));
    }
    return out;
  }
}
