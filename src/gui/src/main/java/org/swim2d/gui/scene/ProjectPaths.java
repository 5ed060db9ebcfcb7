package org.swim2d.gui.scene;

import java.nio.file.Path;
import java.nio.file.Paths;
import org.swim2d.control.spec.CharacterLibrary;

/**
 * The project folders the GUI reads and writes: {@code characters/}, {@code params/} and {@code runs/}, all under
 * one root found the way the character library finds {@code characters/} ({@code -Dswim2d.root},
 * {@code SWIM2D_HOME}, the working directory, or beside the jar).
 */
public record ProjectPaths(Path root) {
  public static ProjectPaths locate() {
    Path characters = CharacterLibrary.locate().folder().toAbsolutePath().normalize();
    Path root = characters.getParent();
    return new ProjectPaths(root == null ? Paths.get("").toAbsolutePath() : root);
  }

  public CharacterLibrary library() {
    return new CharacterLibrary(root.resolve("characters"));
  }

  public Path params() {
    return root.resolve("params");
  }

  public Path runs() {
    return root.resolve("runs");
  }
}
