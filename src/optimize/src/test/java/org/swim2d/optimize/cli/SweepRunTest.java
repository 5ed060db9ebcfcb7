package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.optimize.launch.LocalSweep;

/**
 * A small sweep run twice: on all cores here (one child JVM per task) and as shards, {@code --task 0..N-1} each
 * in a process of its own as a job array runs them. The collected tables are equal but for the timing columns;
 * then collect lists a failed and a missing task instead of dropping them.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class SweepRunTest {
  /** 3 tasks of 2 generations (each a JVM: kept few so the test stays short). */
  private static final String SPEC = """
      {"name": "shards", "description": "three drags",
       "grid": {"subject": "paddle speed1", "drag": [0.5, 0.7, 1], "iterations": 2, "seed": [4]}}""";

  @TempDir static Path tmp;
  static Path spec;
  static Path local;
  static Path shards;

  @BeforeAll
  static void runBoth() throws Exception {
    spec = tmp.resolve("shards.json");
    Files.writeString(spec, SPEC);
    local = tmp.resolve("local");
    shards = tmp.resolve("shards");
    Cli.Run r = Cli.run("sweep", spec.toString(), "--out", local.toString(), "--threads", "2");
    assertEquals(0, r.status(), r.toString());
    assertTrue(r.out().contains("3 tasks, 3 to run"), r.out());
    List<Process> ps = new ArrayList<>();
    for (int i = 2; i >= 0; i--) { // in any order, all at once: nothing may depend on either
      ps.add(start(List.of("sweep", spec.toString(), "--out", shards.toString(), "--task", Integer.toString(i),
          "--threads", "1"), tmp.resolve("shard" + i + ".txt")));
    }
    for (Process p : ps) {
      assertTrue(p.waitFor(120, TimeUnit.SECONDS), "a shard finishes");
      assertEquals(0, p.exitValue(), "shard exit status");
    }
    assertEquals(0, Cli.run("collect", local.toString()).status());
    assertEquals(0, Cli.run("collect", shards.toString()).status());
  }

  @Test
  @Order(1)
  void shardsTogetherEqualTheLocalRun() throws IOException {
    List<String> a = withoutTiming(local.resolve("results.csv"));
    List<String> b = withoutTiming(shards.resolve("results.csv"));
    assertEquals(4, a.size(), String.join("\n", a));
    assertEquals(a, b);
    assertTrue(a.get(1).startsWith("0,paddle_speed1.drag-0.5/seed4,paddle,speed1,2,0.5,4,completed,"), a.get(1));
    for (String cell : List.of("paddle_speed1.drag-0.5", "paddle_speed1.drag-0.7", "paddle_speed1.drag-1")) {
      assertArrayEquals(Files.readAllBytes(local.resolve(cell).resolve("seed4/params.csv")),
          Files.readAllBytes(shards.resolve(cell).resolve("seed4/params.csv")), cell);
    }
    // The shard of the same task alone, in this process, equals the optimize command run by hand.
    Path byHand = tmp.resolve("byHand");
    assertEquals(0, Cli.run("paddle", "speed1", "--iterations", "2", "--drag", "0.7", "--seed", "4", "--quiet",
        "--out", byHand.toString()).status());
    assertArrayEquals(Files.readAllBytes(byHand.resolve("params.csv")),
        Files.readAllBytes(local.resolve("paddle_speed1.drag-0.7/seed4/params.csv")));
    String summary = Files.readString(local.resolve("summary.md"));
    assertTrue(summary.contains("| paddle speed1, drag 0.5 | 1 of 1 | "), summary);
    assertTrue(Files.size(local.resolve("figures/cost-paddle.png")) > 1000);
    assertTrue(Files.size(local.resolve("figures/convergence-paddle.png")) > 1000);
  }

  @Test
  @Order(2)
  void aSecondCallSkipsTheCompletedTasks() throws IOException {
    byte[] before = Files.readAllBytes(local.resolve("paddle_speed1.drag-0.5/seed4/run.json"));
    Cli.Run again = Cli.run("sweep", spec.toString(), "--out", local.toString());
    assertEquals(0, again.status(), again.toString());
    assertTrue(again.out().contains("all 3 tasks completed already"), again.out());
    Cli.Run one = Cli.run("sweep", spec.toString(), "--out", local.toString(), "--task", "0");
    assertEquals(0, one.status());
    assertTrue(one.out().contains("task 0 paddle_speed1.drag-0.5/seed4: completed already"), one.out());
    assertArrayEquals(before, Files.readAllBytes(local.resolve("paddle_speed1.drag-0.5/seed4/run.json")),
        "a finished run is never overwritten");
  }

  @Test
  @Order(3)
  void collectListsAFailedAndAMissingTask() throws IOException {
    Path broken = shards.resolve("paddle_speed1.drag-0.7/seed4/run.json");
    Files.writeString(broken, "{ not a run record");
    deleteTree(shards.resolve("paddle_speed1.drag-1/seed4"));

    Cli.Run task = Cli.run("sweep", spec.toString(), "--out", shards.toString(), "--task", "1");
    assertEquals(1, task.status(), task.toString());
    assertTrue(task.err().contains("cannot read the run record"), task.err());
    assertEquals("{ not a run record", Files.readString(broken), "a damaged folder is left as it is");

    Cli.Run c = Cli.run("collect", shards.toString());
    assertEquals(0, c.status(), c.toString());
    assertTrue(c.out().contains("1 of 3 tasks completed"), c.out());
    assertTrue(c.out().contains("task 1 paddle_speed1.drag-0.7/seed4: failed"), c.out());
    assertTrue(c.out().contains("task 2 paddle_speed1.drag-1/seed4: missing (not started)"), c.out());
    List<String> rows = Files.readAllLines(shards.resolve("results.csv"));
    assertEquals(4, rows.size(), "every task keeps its row");
    assertTrue(rows.get(1).contains(",completed,"), rows.get(1));
    assertTrue(rows.get(2).startsWith("1,paddle_speed1.drag-0.7/seed4,paddle,speed1,2,0.7,4,failed,,"), rows.get(2));
    assertTrue(rows.get(3).startsWith("2,paddle_speed1.drag-1/seed4,paddle,speed1,2,1,4,missing,,"), rows.get(3));
    String md = Files.readString(shards.resolve("summary.md"));
    assertTrue(md.contains("3 tasks in 3 cells: 1 completed, 1 failed, 1 missing"), md);
    assertTrue(md.contains("| 1 | paddle_speed1.drag-0.7/seed4 | failed | "), md);
    assertTrue(md.contains("| 2 | paddle_speed1.drag-1/seed4 | missing | not started |"), md);
    assertTrue(md.contains("| paddle speed1, drag 0.7 | 0 of 1 | n/a |"), md);
    List<String> summary = Files.readAllLines(shards.resolve("summary.csv"));
    assertTrue(summary.get(2).startsWith("paddle_speed1.drag-0.7,\"paddle speed1, drag 0.7\",paddle,speed1,2,0.7,1,0,,"),
        summary.get(2));

    // A second sweep call starts the missing task afresh and reports the damaged one.
    Cli.Run rerun = Cli.run("sweep", spec.toString(), "--out", shards.toString(), "--threads", "1");
    assertEquals(1, rerun.status(), rerun.toString());
    assertTrue(rerun.out().contains("2 to run (1 completed already)"), rerun.out());
    assertTrue(rerun.out().contains("1 failed [1]"), rerun.out());
    assertTrue(Files.exists(shards.resolve("paddle_speed1.drag-1/seed4/eval.json")));
    assertEquals(withoutTiming(local.resolve("results.csv")).get(3),
        withoutTiming(collected(shards)).get(3), "the rerun task gives the row of the local run");
  }

  private static Path collected(Path dir) {
    assertEquals(0, Cli.run("collect", dir.toString()).status());
    return dir.resolve("results.csv");
  }

  /** results.csv without the columns that differ between identical runs (wall and CPU seconds). */
  static List<String> withoutTiming(Path file) throws IOException {
    List<String> out = new ArrayList<>();
    for (String line : Files.readAllLines(file)) {
      String[] f = line.split(",", -1);
      out.add(String.join(",", java.util.Arrays.copyOf(f, f.length - 2)));
    }
    assertTrue(out.get(0).endsWith(",folder,detail"), out.get(0));
    return out;
  }

  private static Process start(List<String> args, Path output) throws IOException {
    List<String> cmd = new ArrayList<>(LocalSweep.javaCommand());
    cmd.add(SwimOptimize.class.getName());
    cmd.addAll(args);
    return new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(output.toFile()).start();
  }

  private static void deleteTree(Path p) throws IOException {
    try (var s = Files.walk(p)) {
      for (Path x : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
        Files.delete(x);
      }
    }
    assertFalse(Files.exists(p));
  }
}
