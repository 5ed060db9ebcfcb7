package org.swim2d.dist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystem;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.attribute.PosixFilePermission;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.optimize.cli.SwimOptimize;

/**
 * The download as a user gets it: {@code dist/swim2d-VERSION.zip} unpacked into a temporary folder outside the
 * checkout (file modes as the archive stores them), its launchers run from other folders and through a symlink,
 * the optimize jar copied alone, and the {@code .tar.gz} of the same files unpacked by {@code tar}. Runs at {@code integration-test}, after the archive is built; a missing
 * archive fails the test.
 */
class DistributionIT {
  private static final boolean WINDOWS = System.getProperty("os.name").startsWith("Windows");
  private static final ObjectMapper JSON = new ObjectMapper();

  @TempDir static Path tmp;
  static Path checkout;
  static Path unpacked;

  /** What one launched process printed and returned. */
  record Run(int status, String out, String err) {
    @Override
    public String toString() {
      return "status " + status + "\n--- stdout\n" + out + "--- stderr\n" + err;
    }
  }

  @BeforeAll
  static void unpack() throws IOException {
    checkout = Paths.get(System.getProperty("swim2d.root")).toAbsolutePath().normalize();
    Path zip = Paths.get(System.getProperty("swim2d.zip"));
    assertTrue(Files.isRegularFile(zip), zip + " was not built (mvn package builds it)");
    assertFalse(tmp.toAbsolutePath().normalize().startsWith(checkout), tmp + " is inside the checkout");
    Path into = Files.createDirectories(tmp.resolve("unpacked"));
    try (FileSystem fs = FileSystems.newFileSystem(zip, Map.of("enablePosixFileAttributes", "true"));
        Stream<Path> entries = Files.walk(fs.getPath("/"))) {
      for (Path e : entries.toList()) {
        Path to = into.resolve(e.toString().substring(1));
        if (Files.isDirectory(e)) {
          Files.createDirectories(to);
        } else {
          Files.copy(e, to);
          if (!WINDOWS) {
            Files.setPosixFilePermissions(to, Files.getPosixFilePermissions(e));
          }
        }
      }
    }
    unpacked = into.resolve("swim2d-" + System.getProperty("swim2d.version"));
  }

  @Test
  void theArchiveHoldsBothJarsTheDataTheDocsAndTheLaunchers() throws IOException {
    for (String f : List.of("README.md", "lib/swim-optimize.jar", "lib/swim-gui.jar", "characters/tadpole.json",
        "characters/parts/human-right.json", "params/tadpole.csv", "params/humanFlySwim.csv", "docs/optimizer.md",
        "docs/original.md", "bin/swim-optimize", "bin/swim-gui", "bin/swim-optimize.cmd", "bin/swim-gui.cmd")) {
      assertTrue(Files.isRegularFile(unpacked.resolve(f)), f + " in the archive");
    }
    if (!WINDOWS) {
      for (String f : List.of("bin/swim-optimize", "bin/swim-gui")) {
        assertTrue(Files.getPosixFilePermissions(unpacked.resolve(f)).containsAll(Set.of(
            PosixFilePermission.OWNER_EXECUTE, PosixFilePermission.OTHERS_EXECUTE)), f + " is executable");
      }
    }
    assertTrue(Files.readString(unpacked.resolve("bin/swim-gui.cmd")).contains("\r\n"), "CRLF in .cmd");
    try (Stream<Path> s = Files.list(unpacked.resolve("characters"))) {
      try (Stream<Path> c = Files.list(checkout.resolve("characters"))) {
        assertEquals(c.map(p -> p.getFileName().toString()).sorted().toList(),
            s.map(p -> p.getFileName().toString()).sorted().toList());
      }
    }
  }

  @Test
  void listFromAnotherFolderThroughASymlink() throws Exception {
    Run r = launch(work("list"), launcher("swim-optimize"), "list");
    assertEquals(0, r.status(), r.toString());
    String home = unpacked.toRealPath().resolve("characters").toString();
    assertTrue(r.out().startsWith("Characters, looked for in this order (the first file of an ID wins):\n"
        + "  SWIM2D_HOME (" + home + ")\n  built in (swim-optimize.jar)\n"), r.out());
    for (String id : List.of("paddle", "tadpole", "humanFlyRefTraj", "humanFlySwim", "humanCrawlSwim", "fish")) {
      assertTrue(r.out().contains("\n" + id + "  ("), id + " in\n" + r.out());
    }
    assertTrue(r.out().contains("\ntadpole  (24 parameters; SWIM2D_HOME, overrides built in)"), r.out());
    assertTrue(r.out().contains("highIters"), r.out());
  }

  @Test
  void aShortEvaluateGivesTheCheckoutsNumbersBitForBit() throws Exception {
    String params = unpacked.resolve("params/tadpole.csv").toString();
    Run r = launch(work("evaluate"), launcher("swim-optimize"), "evaluate", "tadpole", params, "--seconds", "3",
        "--json");
    assertEquals(0, r.status(), r.toString());
    JsonNode got = JSON.readTree(r.out());
    JsonNode expected = JSON.readTree(inProcess("evaluate", "tadpole", checkout.resolve("params/tadpole.csv")
        .toString(), "--seconds", "3", "--json"));
    assertEquals(3.0, got.get("seconds").asDouble());
    assertTrue(got.get("final_x").asDouble() > 1, "the curated tadpole swims forward: " + got);
    for (String k : List.of("cost", "mean_speed", "final_x", "final_y", "final_angle", "energy", "max_depth")) {
      assertEquals(expected.get(k).asDouble(), got.get(k).asDouble(), 0.0, k);
    }
  }

  @Test
  void anUnknownCharacterIsOneLineWithTheValidIdsAndExitTwo() throws Exception {
    Run r = launch(work("unknown"), launcher("swim-optimize"), "nosuchcreature");
    assertEquals(2, r.status(), r.toString());
    List<String> lines = r.err().lines().toList();
    assertEquals(1, lines.size(), r.toString());
    assertTrue(lines.get(0).startsWith("swim-optimize: unknown character 'nosuchcreature' (valid: clownfish, eel, eelCourse, eelManoeuvres, fish, "), r.err());
    assertTrue(lines.get(0).contains(" paddle, tadpole, "), r.err());
  }

  @Test
  void theTarballHasTheSameFilesAndRunsAfterAPlainTarX() throws Exception {
    Path tgz = Paths.get(System.getProperty("swim2d.tgz"));
    assertTrue(Files.isRegularFile(tgz), tgz + " was not built (mvn package builds it)");
    if (WINDOWS) {
      return; // the zip and the .cmd launchers are the Windows download, tested above
    }
    Path into = Files.createDirectories(tmp.resolve("untarred"));
    Run x = launch(into, List.of("tar", "-xzf", tgz.toString()));
    assertEquals(0, x.status(), x.toString());
    Path home = into.resolve(unpacked.getFileName());
    assertEquals(files(unpacked), files(home));
    Run r = launch(work("tar"), List.of(home.resolve("bin/swim-optimize").toString()), "list");
    assertEquals(0, r.status(), r.toString());
    assertTrue(r.out().contains("\ntadpole  (24 parameters; SWIM2D_HOME, overrides built in)"), r.out());
  }

  private static List<String> files(Path root) throws IOException {
    try (Stream<Path> s = Files.walk(root)) {
      return s.filter(Files::isRegularFile).map(p -> root.relativize(p).toString()).sorted().toList();
    }
  }

  @Test
  void theJarsCopiedAloneHaveTheirBuiltInCharacters() throws Exception {
    Path alone = Files.createDirectories(tmp.resolve("alone"));
    Path jar = Files.copy(unpacked.resolve("lib/swim-optimize.jar"), alone.resolve("swim-optimize.jar"));
    String java = Paths.get(System.getProperty("java.home"), "bin", "java").toString();
    Run list = launch(alone, List.of(java, "-jar", jar.toString()), "list");
    assertEquals(0, list.status(), list.toString());
    assertTrue(list.out().startsWith("Characters, looked for in this order (the first file of an ID wins):\n"
        + "  built in (swim-optimize.jar)\n\n"), list.out());
    assertTrue(list.out().contains("\ntadpole  (24 parameters; built in)"), list.out());

    Run run = launch(alone, List.of(java, "-jar", jar.toString()), "tadpole", "lowIters", "--seed", "1", "--out",
        "run", "--quiet");
    assertEquals(0, run.status(), run.toString());
    JsonNode info = JSON.readTree(alone.resolve("run/run.json").toFile());
    assertEquals("tadpole", info.path("subject").path("characterFile").asText(), "named by its ID");

    Path gui = Files.copy(unpacked.resolve("lib/swim-gui.jar"), alone.resolve("swim-gui.jar"));
    Run render = launch(alone, List.of(java, "-Djava.awt.headless=true", "-jar", gui.toString()), "render",
        "humanFlySwim", unpacked.resolve("params/humanFlySwim.csv").toString(), "--out", "h.png", "--seconds", "1");
    assertEquals(0, render.status(), render.toString());
    assertTrue(Files.size(alone.resolve("h.png")) > 1000, "a picture of the built-in humanFlySwim (parts included)");
  }

  @Test
  void theGuiLauncherRendersAGif() throws Exception {
    Path dir = work("render");
    Run r = launch(dir, launcher("swim-gui"), "render", "tadpole", unpacked.resolve("params/tadpole.csv").toString(),
        "--out", "t.gif", "--seconds", "1");
    assertEquals(0, r.status(), r.toString());
    byte[] gif = Files.readAllBytes(dir.resolve("t.gif"));
    assertTrue(gif.length > 1000 && new String(gif, 0, 6, StandardCharsets.US_ASCII).startsWith("GIF8"),
        gif.length + " bytes");
  }

  @Test
  void onJava19AndNewerTheLauncherKeepsAClassDataArchiveThatChangesNoResult() throws Exception {
    assumeFalse(WINDOWS, "the .cmd launchers do not set up class-data sharing");
    String params = unpacked.resolve("params/tadpole.csv").toString();
    String[] evaluate = {"evaluate", "tadpole", params, "--seconds", "3", "--json"};
    Path cache = Files.createDirectories(tmp.resolve("cds-cache"));
    Path archives = cache.resolve("swim2d");

    // The test's own Java (17 in CI) runs without an archive.
    Run plain = launch(work("cds-17"), Map.of("XDG_CACHE_HOME", cache.toString()), launcher("swim-optimize"),
        evaluate);
    assertEquals(0, plain.status(), plain.toString());
    assertEquals(Runtime.version().feature() >= 19, Files.isDirectory(archives), "an archive only on Java 19+");

    Path newer = javaHome(19);
    assumeTrue(newer != null, "no JDK 19 or newer under /usr/lib/jvm or in SWIM2D_TEST_JAVA19");
    Map<String, String> env = Map.of("XDG_CACHE_HOME", cache.toString(), "JAVA_HOME", newer.toString());
    Run first = launch(work("cds-new"), env, launcher("swim-optimize"), evaluate);
    assertEquals(0, first.status(), first.toString());
    List<Path> made;
    try (Stream<Path> s = Files.list(archives)) {
      made = s.toList();
    }
    assertEquals(1, made.size(), made.toString());
    assertTrue(made.get(0).getFileName().toString().matches("swim-optimize-\\d+\\.jsa"), made.toString());
    Run second = launch(work("cds-new"), env, launcher("swim-optimize"), evaluate);
    assertEquals(0, second.status(), second.toString());
    assertFalse((first.out() + first.err() + second.out() + second.err()).contains("[cds"), second.toString());
    // The archive is of classes, not of numbers: both runs give the plain run's bits.
    JsonNode a = JSON.readTree(plain.out());
    for (Run r : List.of(first, second)) {
      JsonNode b = JSON.readTree(r.out());
      for (String k : List.of("cost", "mean_speed", "final_x", "final_y", "final_angle", "energy")) {
        assertEquals(a.get(k).asDouble(), b.get(k).asDouble(), 0.0, k);
      }
    }

    Path offCache = Files.createDirectories(tmp.resolve("cds-off"));
    Run off = launch(work("cds-off"), Map.of("XDG_CACHE_HOME", offCache.toString(), "JAVA_HOME", newer.toString(),
        "SWIM2D_CDS", "off"), launcher("swim-optimize"), evaluate);
    assertEquals(0, off.status(), off.toString());
    assertFalse(Files.exists(offCache.resolve("swim2d")), "SWIM2D_CDS=off makes no archive");
  }

  /** A JDK of at least {@code feature}: SWIM2D_TEST_JAVA19, else the newest under /usr/lib/jvm; null if none. */
  private static Path javaHome(int feature) throws IOException {
    List<Path> candidates = new ArrayList<>();
    String given = System.getenv("SWIM2D_TEST_JAVA19");
    if (given != null && !given.isBlank()) {
      candidates.add(Paths.get(given));
    }
    Path jvms = Paths.get("/usr/lib/jvm");
    if (Files.isDirectory(jvms)) {
      try (Stream<Path> s = Files.list(jvms)) {
        s.sorted(java.util.Comparator.reverseOrder()).forEach(candidates::add);
      }
    }
    for (Path home : candidates) {
      Path release = home.resolve("release");
      if (!Files.isRegularFile(release) || !Files.isExecutable(home.resolve("bin/java"))) {
        continue;
      }
      java.util.regex.Matcher m = java.util.regex.Pattern.compile("(?m)^JAVA_VERSION=\"(\\d+)")
          .matcher(Files.readString(release));
      if (m.find() && Integer.parseInt(m.group(1)) >= feature) {
        return home;
      }
    }
    return null;
  }

  /** A fresh folder outside the checkout and the distribution, to run a command in. */
  private static Path work(String name) throws IOException {
    return Files.createDirectories(tmp.resolve("work-" + name));
  }

  /** The launcher, reached through a symlink in another folder (POSIX), or the .cmd (Windows). */
  private static List<String> launcher(String name) throws IOException {
    if (WINDOWS) {
      return List.of("cmd", "/c", unpacked.resolve("bin/" + name + ".cmd").toString());
    }
    Path links = Files.createDirectories(tmp.resolve("links"));
    Path link = links.resolve(name);
    if (!Files.exists(link, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
      Files.createSymbolicLink(link, unpacked.resolve("bin/" + name));
    }
    return List.of(link.toString());
  }

  private static Run launch(Path dir, List<String> command, String... args) throws Exception {
    return launch(dir, Map.of(), command, args);
  }

  /** As above, with the test JVM as JAVA_HOME, a cache folder of the test's own and {@code env} on top. */
  private static Run launch(Path dir, Map<String, String> env, List<String> command, String... args)
      throws Exception {
    List<String> cmd = new ArrayList<>(command);
    cmd.addAll(List.of(args));
    ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile());
    pb.environment().remove("SWIM2D_HOME");
    pb.environment().remove("SWIM2D_CDS");
    pb.environment().put("JAVA_HOME", System.getProperty("java.home"));
    pb.environment().put("JAVA_OPTS", "-Djava.awt.headless=true");
    pb.environment().put("XDG_CACHE_HOME", Files.createDirectories(tmp.resolve("cache")).toString());
    pb.environment().putAll(env);
    Path out = Files.createTempFile(tmp, "out", ".txt");
    Path err = Files.createTempFile(tmp, "err", ".txt");
    pb.redirectOutput(out.toFile()).redirectError(err.toFile());
    Process p = pb.start();
    if (!p.waitFor(5, TimeUnit.MINUTES)) {
      p.destroyForcibly();
      throw new AssertionError(cmd + " did not finish in 5 minutes");
    }
    return new Run(p.exitValue(), Files.readString(out), Files.readString(err));
  }

  /** What the checkout's own command line prints, run in this JVM on the module's class path. */
  private static String inProcess(String... args) {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    PrintStream stdout = new PrintStream(out, true, StandardCharsets.UTF_8);
    assertEquals(0, SwimOptimize.execute(stdout, System.err, args), String.join(" ", args));
    return out.toString(StandardCharsets.UTF_8);
  }
}
