package org.swim2d.optimize.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFilesTest {
  @TempDir Path dir;

  @Test
  void replacesTheFileAndCreatesMissingFolders() throws IOException {
    Path file = dir.resolve("a/b/out.txt");
    AtomicFiles.writeString(file, "one");
    AtomicFiles.writeString(file, "two");
    assertEquals("two", Files.readString(file));
    assertEquals(List.of(file), list(file.getParent()));
  }

  @Test
  void aFailureMidWayKeepsTheOldFileAndLeavesNoTemporary() throws IOException {
    Path file = dir.resolve("out.txt");
    AtomicFiles.writeString(file, "old");
    IllegalStateException boom = new IllegalStateException("boom");
    assertThrows(IllegalStateException.class, () -> AtomicFiles.writeText(file, out -> {
      out.write("half of the new content");
      throw boom;
    }));
    assertEquals("old", Files.readString(file));
    assertEquals(List.of(file), list(dir));
  }

  @Test
  void theFileIsReadableByOthersLikeAnyNewFile() throws IOException {
    Path file = dir.resolve("shared.txt");
    AtomicFiles.writeString(file, "x");
    if (Files.getFileStore(file).supportsFileAttributeView("posix")) {
      var perms = Files.getPosixFilePermissions(file);
      assertTrue(perms.contains(java.nio.file.attribute.PosixFilePermission.OWNER_READ)
          && perms.contains(java.nio.file.attribute.PosixFilePermission.OWNER_WRITE), perms.toString());
      Path plain = Files.writeString(dir.resolve("plain.txt"), "x");
      assertEquals(Files.getPosixFilePermissions(plain), perms, "same mode as Files.writeString under this umask");
    }
  }

  private static List<Path> list(Path folder) throws IOException {
    try (Stream<Path> s = Files.list(folder)) {
      return s.sorted().toList();
    }
  }
}
