package org.swim2d.gui.ui;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Objects;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.ParameterLayout;
import org.swim2d.control.steer.ManoeuvreFollower.Manoeuvre;
import org.swim2d.optimize.io.ParameterFile;

/**
 * The switched manoeuvre strokes the window steers with (docs/steering.md, "Manoeuvre strokes"): one parameter
 * vector per {@link Manoeuvre} (cruise, climb, dive, turn), read from the files {@code <prefix>_cruise.csv},
 * {@code <prefix>_climb.csv}, {@code _dive}, {@code _turn} side by side.
 *
 * @param prefix the files' common name, for the status line
 * @param vectors one vector per manoeuvre, in {@link Manoeuvre} order (copied in and out)
 */
public record ManoeuvreStrokes(String prefix, double[][] vectors) {
  private static final String CRUISE = "_cruise.csv";

  public ManoeuvreStrokes {
    Objects.requireNonNull(prefix, "prefix");
    if (vectors.length != Manoeuvre.values().length) {
      throw new IllegalArgumentException("needs one vector per stroke (cruise, climb, dive, turn)");
    }
    vectors = copy(vectors);
  }

  @Override
  public double[][] vectors() {
    return copy(vectors);
  }

  /**
   * The strokes beside the cruise stroke's file {@code cruise}, for a character of {@code layout}.
   *
   * @throws InputException naming the file that is misnamed, missing or does not read
   */
  public static ManoeuvreStrokes read(Path cruise, ParameterLayout layout) {
    String name = cruise.getFileName().toString();
    if (!name.endsWith(CRUISE)) {
      throw new InputException(cruise + ": a cruise stroke's file is <prefix>_cruise.csv (its climb, dive and turn "
          + "strokes beside it)");
    }
    String prefix = name.substring(0, name.length() - CRUISE.length());
    Manoeuvre[] manoeuvres = Manoeuvre.values();
    double[][] vectors = new double[manoeuvres.length][];
    for (int m = 0; m < manoeuvres.length; m++) {
      Path f = cruise.resolveSibling(prefix + "_" + manoeuvres[m].id() + ".csv");
      if (!Files.isRegularFile(f)) {
        throw new InputException(f + ": file not found (the " + manoeuvres[m].id() + " stroke)");
      }
      vectors[m] = ParameterFile.read(f, layout).toArray();
    }
    return new ManoeuvreStrokes(prefix, vectors);
  }

  private static double[][] copy(double[][] v) {
    return Arrays.stream(v).map(double[]::clone).toArray(double[][]::new);
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof ManoeuvreStrokes s && prefix.equals(s.prefix) && Arrays.deepEquals(vectors, s.vectors);
  }

  @Override
  public int hashCode() {
    return 31 * prefix.hashCode() + Arrays.deepHashCode(vectors);
  }

  @Override
  public String toString() {
    return "ManoeuvreStrokes[" + prefix + "]";
  }
}
