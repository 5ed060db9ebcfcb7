package org.swim2d.gui.scene;

import java.awt.Color;
import java.nio.file.Path;

/**
 * One character of a scene: which creature, which experiment scores it, and where its parameters come from.
 *
 * @param character a name from {@code characters/} or a path to a character file
 * @param experiment the experiment's name ({@code default} for the plain one)
 * @param params the parameter file, or null for the experiment's start vector (every value its initialValue)
 * @param color colour of the bodies that have none of their own, or null for the scene's colour by index
 */
public record ScenePart(String character, String experiment, Path params, Color color) {
  public ScenePart withColor(Color c) {
    return new ScenePart(character, experiment, params, c);
  }
}
