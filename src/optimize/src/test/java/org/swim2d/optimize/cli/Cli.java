package org.swim2d.optimize.cli;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.Paths;

/** Runs the command line in-process with captured output, as a script would see it (without System.exit). */
final class Cli {
  /** What one command line printed and returned. */
  record Run(int status, String out, String err) {
    @Override
    public String toString() {
      return "status " + status + "\n--- stdout\n" + out + "--- stderr\n" + err;
    }
  }

  private Cli() {}

  static Run run(String... args) {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    ByteArrayOutputStream err = new ByteArrayOutputStream();
    int status;
    try (PrintStream o = new PrintStream(out, true, StandardCharsets.UTF_8);
        PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8)) {
      status = SwimOptimize.execute(o, e, args);
    }
    return new Run(status, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
  }

  /** The checkout's root (surefire passes it), where characters/ and params/ live. */
  static Path root() {
    return Paths.get(System.getProperty("swim2d.root", "../..")).toAbsolutePath().normalize();
  }

  static String params(String name) {
    return root().resolve("params").resolve(name).toString();
  }

  /** One of the original program's files, copied into the test resources. */
  static String original(String name) {
    return root().resolve("src/optimize/src/test/resources/original-params").resolve(name).toString();
  }
}
