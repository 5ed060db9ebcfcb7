package org.swim2d.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.gui.render.RenderCommand;

/** The headless render: a GIF that reads back with the expected frame count and size, and a PNG strip. */
class RenderCommandTest {
  @TempDir Path dir;

  @Test
  void gifHasOneFramePerTenthOfASecondPlusTheFirst() throws Exception {
    Path params = TestFiles.params(dir, "tadpole", "default", 11);
    Path gif = dir.resolve("out/tadpole.gif");
    int status = RenderCommand.run("tadpole", params.toString(), "--out", gif.toString(), "--seconds", "1.5",
        "--width", "320", "--height", "180", "--fps", "10");
    assertEquals(0, status);
    assertEquals(16, RenderCommand.gifFrames(1.5, 10));
    try (ImageInputStream in = ImageIO.createImageInputStream(gif.toFile())) {
      ImageReader reader = ImageIO.getImageReaders(in).next();
      reader.setInput(in);
      assertEquals(16, reader.getNumImages(true));
      for (int i : new int[] {0, 15}) {
        BufferedImage frame = reader.read(i);
        assertEquals(320, frame.getWidth());
        assertEquals(180, frame.getHeight());
      }
      reader.dispose();
    }
  }

  @Test
  void pngIsAVerticalStripOfSnapshots() throws Exception {
    Path params = TestFiles.params(dir, "paddle", "speed1", 2);
    Path png = dir.resolve("paddle.png");
    int status = RenderCommand.run("paddle", "speed1", params.toString(), "--out", png.toString(), "--seconds",
        "2", "--width", "300", "--height", "120", "--frames", "3");
    assertEquals(0, status);
    BufferedImage strip = ImageIO.read(png.toFile());
    assertEquals(300, strip.getWidth());
    assertEquals(360, strip.getHeight());
  }

  @Test
  void badInputIsStatusTwoAndWritesNothing() throws Exception {
    Path gif = dir.resolve("never.gif");
    assertEquals(2, RenderCommand.run("tadpole", dir.resolve("missing.csv").toString(), "--out", gif.toString()));
    assertEquals(2, RenderCommand.run("tadpole", "x.csv", "--out", dir.resolve("x.bmp").toString()));
    assertTrue(Files.notExists(gif));
  }
}
