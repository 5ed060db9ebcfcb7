package org.swim2d.gui.record;

import java.awt.image.BufferedImage;
import java.io.Closeable;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageOutputStream;

/**
 * An endlessly looping animated GIF written frame by frame with the JDK's own ImageIO GIF writer (no library):
 * each frame gets a graphic-control extension with its delay, the first one the NETSCAPE2.0 loop extension.
 * Frames are mapped onto {@link GifPalette} first.
 */
public final class GifSequenceWriter implements Closeable {
  private static final String FORMAT = "javax_imageio_gif_image_1.0";

  private final ImageWriter writer;
  private final ImageOutputStream out;
  private final int delayCentiseconds;
  private int frames;

  /** Opens {@code file} for writing; every frame is shown for {@code delayCentiseconds} (at least 2). */
  public GifSequenceWriter(Path file, int delayCentiseconds) throws IOException {
    this.writer = ImageIO.getImageWritersByFormatName("gif").next();
    java.nio.file.Files.deleteIfExists(file);
    this.out = ImageIO.createImageOutputStream(file.toFile());
    if (out == null) {
      throw new IOException(file + ": cannot open for writing");
    }
    this.delayCentiseconds = Math.max(2, delayCentiseconds);
    writer.setOutput(out);
    writer.prepareWriteSequence(null);
  }

  public void write(BufferedImage frame) throws IOException {
    BufferedImage indexed = GifPalette.get().toIndexed(frame);
    ImageTypeSpecifier type = ImageTypeSpecifier.createFromRenderedImage(indexed);
    IIOMetadata md = writer.getDefaultImageMetadata(type, null);
    IIOMetadataNode root = (IIOMetadataNode) md.getAsTree(FORMAT);
    IIOMetadataNode gce = child(root, "GraphicControlExtension");
    gce.setAttribute("disposalMethod", "none");
    gce.setAttribute("userInputFlag", "FALSE");
    gce.setAttribute("transparentColorFlag", "FALSE");
    gce.setAttribute("delayTime", Integer.toString(delayCentiseconds));
    gce.setAttribute("transparentColorIndex", "0");
    // The frame's own palette, explicitly: without it the JDK writer leaves a default global table in charge.
    IIOMetadataNode table = child(root, "LocalColorTable");
    while (table.getLength() > 0) {
      table.removeChild(table.getFirstChild());
    }
    java.awt.image.IndexColorModel cm = (java.awt.image.IndexColorModel) indexed.getColorModel();
    table.setAttribute("sizeOfLocalColorTable", Integer.toString(cm.getMapSize()));
    table.setAttribute("sortFlag", "FALSE");
    for (int i = 0; i < cm.getMapSize(); i++) {
      IIOMetadataNode entry = new IIOMetadataNode("ColorTableEntry");
      entry.setAttribute("index", Integer.toString(i));
      entry.setAttribute("red", Integer.toString(cm.getRed(i)));
      entry.setAttribute("green", Integer.toString(cm.getGreen(i)));
      entry.setAttribute("blue", Integer.toString(cm.getBlue(i)));
      table.appendChild(entry);
    }
    if (frames == 0) {
      IIOMetadataNode apps = child(root, "ApplicationExtensions");
      IIOMetadataNode app = new IIOMetadataNode("ApplicationExtension");
      app.setAttribute("applicationID", "NETSCAPE");
      app.setAttribute("authenticationCode", "2.0");
      app.setUserObject(new byte[] {1, 0, 0});
      apps.appendChild(app);
    }
    md.setFromTree(FORMAT, root);
    writer.writeToSequence(new IIOImage(indexed, null, md), null);
    frames++;
  }

  public int frames() {
    return frames;
  }

  @Override
  public void close() throws IOException {
    try {
      writer.endWriteSequence();
    } finally {
      out.close();
      writer.dispose();
    }
  }

  private static IIOMetadataNode child(IIOMetadataNode root, String name) {
    for (int i = 0; i < root.getLength(); i++) {
      if (root.item(i).getNodeName().equalsIgnoreCase(name)) {
        return (IIOMetadataNode) root.item(i);
      }
    }
    IIOMetadataNode node = new IIOMetadataNode(name);
    root.appendChild(node);
    return node;
  }
}
