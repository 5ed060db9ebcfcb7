package org.swim2d.gui.ui;

import java.util.ArrayList;
import java.util.List;

/** Types values into a {@link FloatControl}'s field and reports what the listener heard (tests only). */
public final class FloatControlProbe {
  private FloatControlProbe() {}

  public static List<Double> typed(double min, double max, List<Double> values) {
    FloatControl c = new FloatControl("x", min, max, 0.01, min, "tip");
    List<Double> heard = new ArrayList<>();
    c.onChange(heard::add);
    for (double v : values) {
      c.spinner().setValue(v);
    }
    if (c.slider().getValue() < 0) {
      throw new AssertionError("slider out of range");
    }
    return heard;
  }
}
