package org.swim2d.gui.view;

import java.util.List;

/** The keys and mouse gestures of the world view: the help overlay lists these, docs/gui.md repeats them. */
final class Keys {
  /** One help line: what to press and what it does. */
  public record Binding(String keys, String action) {}

  public static final List<Binding> ALL = List.of(
      new Binding("P", "pause / resume"),
      new Binding("S", "single step (pauses)"),
      new Binding("R", "reset the scene (re-reads its files)"),
      new Binding("[  ]", "previous / next scene"),
      new Binding(",  .", "slower / faster playback (0.25x - 8x)"),
      new Binding("F", "camera follows the character on / off"),
      new Binding("C", "camera back to the scene's start view"),
      new Binding("Space", "launch a bomb"),
      new Binding("Shift + left-drag", "aim and fire a bomb"),
      new Binding("Left-drag", "grab a body (mouse joint)"),
      new Binding("Left-click / drag in water", "swim there / move the target"),
      new Binding("L", "load a path to follow (paths/*.json)"),
      new Binding("X", "stop steering"),
      new Binding("M", "switched manoeuvre strokes: a <prefix>_cruise.csv, climb, dive, turn beside it"),
      new Binding("Ctrl + left-click", "toggle a body static / dynamic"),
      new Binding("Right- or middle-drag", "pan"),
      new Binding("Wheel", "zoom about the cursor"),
      new Binding("H  or  F1", "this help"));

  private Keys() {}
}
