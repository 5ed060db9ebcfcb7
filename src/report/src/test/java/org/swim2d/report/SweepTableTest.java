package org.swim2d.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The report reads a collected sweep from its results.csv (the numbers) and its run folders (the histories). */
class SweepTableTest {
  @TempDir Path tmp;

  private static final String HEADER = "task,name,character,experiment,strategy,legacy,seed,status,cost,"
      + "term_speed,term_displacement,term_energy,term_orientation,term_depth,mean_speed,net_speed,final_x,final_y,"
      + "final_angle,max_abs_angle_deviation,min_window_speed_2s,max_depth,energy,blown_up,steps,evaluations,"
      + "penalised,folder,detail,wall_seconds,cpu_seconds";

  private String row(int task, String cell, String character, String experiment, String legacy, int seed,
      String status, double cost) throws IOException {
    SyntheticRuns.seed(tmp, cell, seed, cost, 2.5);
    return task + "," + cell + "/seed" + seed + "," + character + "," + experiment + ",commons," + legacy + ","
        + seed + "," + status + "," + cost + "," + cost + ",0.0,0.0,0.0,0.0,0.25,0.25,2.5,10.0,0.1,"
        + (seed * 0.5) + ",,0.0,12.5,false,600,19,0," + cell + "/seed" + seed + ",,1.5,1.2";
  }

  @Test
  void groupsComeFromTheTable() throws IOException {
    Files.writeString(tmp.resolve("results.csv"), String.join("\n", HEADER,
        row(0, "paddle_speed1", "paddle", "speed1", "none", 1, "completed", 180.5),
        row(1, "paddle_speed1", "paddle", "speed1", "none", 2, "completed", 170.25),
        row(2, "humanFlyRefTraj_default.legacy-reaction-torque", "humanFlyRefTraj", "default", "reaction-torque",
            1, "completed", 9.5)) + "\n");
    Files.createDirectories(tmp.resolve("figures")); // a sweep folder holds more than group folders
    List<RunGroup> groups = RunGroup.readAll(tmp);
    // The rows ran Commons Math: a non-default engine is part of a group's key.
    assertEquals(List.of("humanFlyRefTraj_default.legacy-reaction-torque.strategy-commons",
        "paddle_speed1.strategy-commons"), groups.stream().map(RunGroup::key).toList());
    RunGroup paddle = groups.get(1);
    assertEquals(List.of(1, 2), paddle.seeds());
    assertEquals(2, paddle.best().seed());
    assertEquals(170.25, paddle.best().evaluation().cost());
    assertEquals(1.0, paddle.best().evaluation().maxAngleDeviation());
    assertEquals(19, paddle.best().history().totalEvaluations());
    assertEquals(tmp.resolve("paddle_speed1/seed2"), paddle.best().dir());
    assertEquals("reaction-torque", groups.get(0).legacy());
    assertEquals(paddle.key(), RunGroup.read(tmp.resolve("paddle_speed1")).key(), "best reads the table too");
  }

  @Test
  void aTaskThatDidNotCompleteStopsTheReport() throws IOException {
    Files.writeString(tmp.resolve("results.csv"), String.join("\n", HEADER,
        row(0, "paddle_speed1", "paddle", "speed1", "none", 1, "completed", 180.5),
        row(1, "paddle_speed1", "paddle", "speed1", "none", 2, "missing", 170.25)) + "\n");
    IOException e = assertThrows(IOException.class, () -> RunGroup.readAll(tmp));
    assertTrue(e.getMessage().contains("results.csv:3: task 1 paddle_speed1/seed2 is missing"), e.getMessage());
  }
}
