package org.swim2d.gui.scene;

import java.util.List;
import java.util.Objects;

/**
 * A scene the user can pick: one or more characters with their parameters, a camera, and any extra fixtures.
 * Only a description: files are read when the scene is loaded ({@link SceneLoader}), so a bad file shows its
 * error when the user picks it, not at start-up.
 *
 * @param name what the scene list shows, e.g. {@code tadpole highIters}
 * @param category group in the scene list (Characters, Multi-character, Runs, Opened, Debugging)
 * @param parts the characters, all placed at the same start (they pass through each other, as in the original)
 * @param camera where the camera starts
 * @param extra a built-in fixture added to the world (the original's paddle-wheel debugging test)
 */
public record Scene(String name, String category, List<ScenePart> parts, CameraHint camera, Extra extra) {
  /** Built-in fixtures that are not characters. */
  public enum Extra { NONE, PADDLE_WHEEL }

  public Scene {
    Objects.requireNonNull(name, "name");
    parts = List.copyOf(parts);
    Objects.requireNonNull(camera, "camera");
    Objects.requireNonNull(extra, "extra");
  }

  public static Scene of(String name, String category, List<ScenePart> parts, CameraHint camera) {
    return new Scene(name, category, parts, camera, Extra.NONE);
  }

  @Override
  public String toString() {
    return name;
  }
}
