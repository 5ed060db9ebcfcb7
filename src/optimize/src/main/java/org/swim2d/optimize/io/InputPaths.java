package org.swim2d.optimize.io;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.swim2d.control.base.InputException;

/** A path given on the command line (or in the window), checked before anything reads it. */
public final class InputPaths {
  private InputPaths() {}

  /** {@code path}, checked to be a readable regular file; {@code what} names it in the message ("a sweep spec"). */
  public static Path existingFile(String what, String path) {
    Path p = Paths.get(path);
    if (Files.isDirectory(p)) {
      throw new InputException(path + ": is a folder, not " + what);
    }
    if (!Files.exists(p)) {
      throw new InputException(path + ": file not found");
    }
    if (!Files.isReadable(p)) {
      throw new InputException(path + ": cannot read (permission denied)");
    }
    return p;
  }
}
