package org.swim2d.gui.scene;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * The files a loaded scene was read from (each character file with the files it includes or is based on, and each
 * parameter file) and a digest of each one's content then, so the window can tell when one is edited on disk.
 * Content, not modification times: an editor that saves twice within a clock tick, or replaces the file by a
 * rename, is still seen.
 *
 * @param files the files, each once
 * @param digests SHA-256 of each file's bytes, or {@code "missing"}
 */
public record SceneFiles(List<Path> files, List<String> digests) {
  public SceneFiles {
    files = List.copyOf(files);
    digests = List.copyOf(digests);
  }

  /** Nothing to watch (no scene loaded). */
  public static SceneFiles none() {
    return new SceneFiles(List.of(), List.of());
  }

  /** The files of {@code scene} and their content now. */
  public static SceneFiles of(LoadedScene scene) {
    Set<Path> files = new LinkedHashSet<>();
    for (LoadedScene.Part p : scene.parts()) {
      p.spec().files().forEach(f -> files.add(f.toAbsolutePath().normalize()));
    }
    for (ScenePart p : scene.scene().parts()) {
      if (p.params() != null) {
        files.add(p.params().toAbsolutePath().normalize());
      }
    }
    return read(new ArrayList<>(files));
  }

  private static SceneFiles read(List<Path> files) {
    List<String> d = new ArrayList<>(files.size());
    for (Path f : files) {
      d.add(digest(f));
    }
    return new SceneFiles(files, d);
  }

  /** The same files as they are on disk now. */
  public SceneFiles now() {
    return read(files);
  }

  /** True if some file's content differs from what it was when this was taken. */
  public boolean changed() {
    for (int i = 0; i < files.size(); i++) {
      if (!digest(files.get(i)).equals(digests.get(i))) {
        return true;
      }
    }
    return false;
  }

  private static String digest(Path f) {
    try {
      return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(f)));
    } catch (IOException e) {
      return "missing";
    } catch (NoSuchAlgorithmException e) {
      throw new IllegalStateException(e);
    }
  }
}
