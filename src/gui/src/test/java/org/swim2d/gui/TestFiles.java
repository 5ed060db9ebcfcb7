package org.swim2d.gui;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Random;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.gui.scene.ProjectPaths;
import org.swim2d.optimize.cli.SwimOptimize;
import org.swim2d.optimize.io.ParameterFile;

/** The checkout's folders, parameter files made for a test, and the command line run in-process. */
public final class TestFiles {
  private TestFiles() {}

  /** The checkout's root (surefire passes it), where characters/ lives. */
  public static Path root() {
    return Paths.get(System.getProperty("swim2d.root", "../..")).toAbsolutePath().normalize();
  }

  public static ProjectPaths paths() {
    return new ProjectPaths(root());
  }

  public static CharacterSpec character(String id) {
    return paths().library().load(id);
  }

  /** A parameter file of seeded values in [-0.3, 0.3] for the character, with its comment lines. */
  public static Path params(Path folder, String character, String experiment, long seed) {
    CharacterSpec spec = character(character);
    double[] x = new double[spec.layout().size()];
    Random r = new Random(seed);
    for (int i = 0; i < x.length; i++) {
      x[i] = -0.3 + 0.6 * r.nextDouble();
    }
    Path file = folder.resolve(spec.id() + "_" + experiment + "_" + seed + ".csv");
    ParameterFile.write(file, spec.layout(), x, ParameterFile.metadata(character, experiment, 0));
    return file;
  }

  /** What one {@code swim-optimize} command printed and returned. */
  public record Run(int status, String out, String err) {}

  public static Run swimOptimize(String... args) {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    ByteArrayOutputStream err = new ByteArrayOutputStream();
    int status;
    try (PrintStream o = new PrintStream(out, true, StandardCharsets.UTF_8);
        PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8)) {
      status = SwimOptimize.execute(o, e, args);
    }
    return new Run(status, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
  }
}
