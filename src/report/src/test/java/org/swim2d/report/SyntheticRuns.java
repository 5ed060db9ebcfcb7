package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/** Small fake run folders, as reproduce-paper.sh lays them out, for fast tests. */
final class SyntheticRuns {
  private SyntheticRuns() {}

  /**
   * Writes {@code root/<group>/seed<S>/} with a three-generation history ending at {@code cost}, an eval.json and
   * a two-row trace.
   */
  static Path seed(Path root, String group, int seed, double cost, double finalX) throws IOException {
    Path dir = root.resolve(group).resolve("seed" + seed);
    Files.createDirectories(dir);
    Files.writeString(dir.resolve("history.csv"), String.format(Locale.ROOT,
        "restart,generation,evaluations,best,median,sigma,elapsed%n0,0,1,%s,1,0.2,0.1%n0,1,10,%s,1,0.2,0.2%n"
            + "0,2,19,%s,1,0.2,0.3%n", cost * 4, cost * 2, cost));
    Files.writeString(dir.resolve("eval.json"), String.format(Locale.ROOT,
        "{\"character\":\"x\",\"experiment\":\"default\",\"cost\":%s,\"mean_speed\":%s,\"final_x\":%s,"
            + "\"final_angle\":0.1,\"max_abs_angle_deviation\":%s,\"energy\":12.5,\"blown_up\":false,"
            + "\"min_window_speed_2s\":null}", cost, finalX / 10, finalX, seed * 0.5));
    Files.writeString(dir.resolve("trace.csv"), String.format(Locale.ROOT,
        "time,x,y,angle,vx,vy,omega%n0.016666668,0.0,10.0,0.0,0.0,0.0,0.0%n10.0,%s,10.0,0.0,0.0,0.0,0.0%n", finalX));
    Files.writeString(dir.resolve("params.csv"), "# swim2d parameters\n0.05\n");
    return dir;
  }
}
