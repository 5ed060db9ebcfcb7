package org.swim2d.control.spec;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.swim2d.control.InputException;
import org.swim2d.control.Legacy;

/**
 * The {@code characters/} folder: one {@code <id>.json} per creature (shared parts live in subfolders).
 *
 * @param folder the characters folder
 */
public record CharacterLibrary(Path folder) {

  /**
   * The project's characters folder: {@code -Dswim2d.root} or {@code SWIM2D_HOME} if set, else the first
   * {@code characters/} found in the working directory, beside the running jar, or one level above it
   * ({@code dist/..}).
   */
  public static CharacterLibrary locate() {
    String root = System.getProperty("swim2d.root", System.getenv("SWIM2D_HOME"));
    if (root != null && Files.isDirectory(Paths.get(root, "characters"))) {
      return new CharacterLibrary(Paths.get(root, "characters"));
    }
    Path cwd = Paths.get("characters");
    if (Files.isDirectory(cwd)) {
      return new CharacterLibrary(cwd);
    }
    try {
      Path jar = Paths.get(CharacterLibrary.class.getProtectionDomain().getCodeSource().getLocation().toURI());
      for (Path p = jar.getParent(); p != null; p = p.getParent()) {
        if (Files.isDirectory(p.resolve("characters"))) {
          return new CharacterLibrary(p.resolve("characters"));
        }
      }
    } catch (Exception ignored) {
      // fall through to the working directory's (missing) folder, which gives a clear error on use
    }
    return new CharacterLibrary(cwd);
  }

  /** Character IDs in the folder, sorted. */
  public List<String> ids() {
    if (!Files.isDirectory(folder)) {
      return List.of();
    }
    try (Stream<Path> s = Files.list(folder)) {
      return s.filter(p -> Files.isRegularFile(p) && p.getFileName().toString().endsWith(".json"))
          .map(p -> p.getFileName().toString().replaceFirst("\\.json$", ""))
          .sorted()
          .toList();
    } catch (IOException e) {
      throw new InputException(folder + ": cannot list characters (" + e.getMessage() + ")");
    }
  }

  /** The file for an ID, or the path itself when {@code idOrPath} names an existing {@code .json} file. */
  public Path file(String idOrPath) {
    Path direct = Paths.get(idOrPath);
    if (idOrPath.endsWith(".json") && Files.isRegularFile(direct)) {
      return direct;
    }
    Path f = folder.resolve(idOrPath + ".json");
    if (!idOrPath.contains("/") && Files.isRegularFile(f)) {
      return f;
    }
    throw new InputException("unknown character '" + idOrPath + "' (valid: " + String.join(", ", ids())
        + ", or a path to a .json character file)");
  }

  public CharacterSpec load(String idOrPath, Set<Legacy> legacy) {
    return CharacterLoader.load(file(idOrPath), legacy);
  }

  public CharacterSpec load(String idOrPath) {
    return load(idOrPath, Set.of());
  }
}
