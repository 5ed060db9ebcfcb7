package org.swim2d.gui.record;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.awt.image.IndexColorModel;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.swim2d.gui.scene.Palette;

/**
 * A fixed 256-colour palette for animated GIFs: the view's own colours and their usual blends (so water and bodies
 * come out exact), a 6x6x6 colour cube and a grey ramp; with a 15-bit lookup table, mapping a frame costs one table
 * read per pixel. The same palette on every frame keeps colours steady and the file small.
 */
final class GifPalette {
  private static final GifPalette INSTANCE = new GifPalette();

  private final IndexColorModel model;
  private final byte[] lookup = new byte[1 << 15];

  private GifPalette() {
    Set<Integer> colors = new LinkedHashSet<>();
    Color sky = Palette.SKY;
    Color water = blend(Palette.WATER, sky);
    for (Color c : List.of(sky, water, Palette.SURFACE, blend(Palette.GRID, sky), blend(Palette.GRID, water),
        blend(Palette.GRID_LABEL, sky), blend(Palette.GRID_LABEL, water), blend(Palette.PANEL, sky),
        blend(Palette.PANEL, water), Palette.TEXT, Palette.TEXT_DIM, Palette.JOINT, Palette.DRAG, Palette.SUBMERGED,
        Palette.BUOYANCY, Palette.BOMB, Palette.STATIC, Palette.PHASE, Palette.GOOD, Palette.WARN, Palette.LIFT)) {
      colors.add(c.getRGB() & 0xFFFFFF);
    }
    for (int i = 0; i < 3; i++) {
      Color c = Palette.character(i);
      colors.add(c.getRGB() & 0xFFFFFF);
      colors.add(blend(Palette.alpha(c, org.swim2d.gui.view.WorldRenderer.FILL_ALPHA), water).getRGB() & 0xFFFFFF);
      colors.add(blend(Palette.alpha(c, org.swim2d.gui.view.WorldRenderer.FILL_ALPHA), sky).getRGB() & 0xFFFFFF);
    }
    for (int r = 0; r < 6; r++) {
      for (int g = 0; g < 6; g++) {
        for (int b = 0; b < 6; b++) {
          colors.add((r * 51 << 16) | (g * 51 << 8) | b * 51);
        }
      }
    }
    for (int k = 0; colors.size() < 256; k++) {
      int v = (k * 7) % 256;
      colors.add((v << 16) | (v << 8) | v);
    }
    List<Integer> list = new ArrayList<>(colors).subList(0, 256);
    byte[] rs = new byte[256];
    byte[] gs = new byte[256];
    byte[] bs = new byte[256];
    for (int i = 0; i < 256; i++) {
      int c = list.get(i);
      rs[i] = (byte) (c >> 16);
      gs[i] = (byte) (c >> 8);
      bs[i] = (byte) c;
    }
    model = new IndexColorModel(8, 256, rs, gs, bs);
    for (int key = 0; key < lookup.length; key++) {
      int r = (((key >> 10) & 31) << 3) + 4; // the centre of the 8-wide bucket
      int g = (((key >> 5) & 31) << 3) + 4;
      int b = ((key & 31) << 3) + 4;
      int best = 0;
      int bestD = Integer.MAX_VALUE;
      for (int i = 0; i < 256; i++) {
        int dr = r - (rs[i] & 255);
        int dg = g - (gs[i] & 255);
        int db = b - (bs[i] & 255);
        int d = 3 * dr * dr + 4 * dg * dg + 2 * db * db;
        if (d < bestD) {
          bestD = d;
          best = i;
        }
      }
      lookup[key] = (byte) best;
    }
  }

  public static GifPalette get() {
    return INSTANCE;
  }

  /** {@code src} mapped onto the palette, as an indexed image of the same size. */
  public BufferedImage toIndexed(BufferedImage src) {
    int w = src.getWidth();
    int h = src.getHeight();
    BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_BYTE_INDEXED, model);
    byte[] data = ((DataBufferByte) out.getRaster().getDataBuffer()).getData();
    int[] row = new int[w];
    for (int y = 0; y < h; y++) {
      src.getRGB(0, y, w, 1, row, 0, w);
      for (int x = 0; x < w; x++) {
        int c = row[x];
        data[y * w + x] = lookup[((c >> 9) & 0x7C00) | ((c >> 6) & 0x3E0) | ((c >> 3) & 0x1F)];
      }
    }
    return out;
  }

  /** {@code fg} (with its alpha) over opaque {@code bg}. */
  static Color blend(Color fg, Color bg) {
    double a = fg.getAlpha() / 255.0;
    return new Color(mix(fg.getRed(), bg.getRed(), a), mix(fg.getGreen(), bg.getGreen(), a),
        mix(fg.getBlue(), bg.getBlue(), a));
  }

  private static int mix(int f, int b, double a) {
    return (int) Math.round(f * a + b * (1 - a));
  }
}
