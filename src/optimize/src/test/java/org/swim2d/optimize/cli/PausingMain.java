package org.swim2d.optimize.cli;

import java.util.concurrent.CountDownLatch;
import org.swim2d.search.RestartState;
import org.swim2d.search.SearchListener;

/**
 * {@code swim-optimize} in a process of its own that stops at a chosen generation, so a test kills it at a step
 * count, not after a clock: {@code -Dswim2d.test.pause=R:G} pauses the search once restart R has completed
 * generation G (its checkpoint handed to the writer), prints {@code PAUSED R:G} on stderr and waits there until
 * the process is killed or is shut down (Ctrl-C, SIGTERM: then the search goes on to the cancel, as if it had
 * been at generation G when the signal came). A local sweep run by it starts its children with it too (they get
 * the same pause, and their stderr is the sweep's).
 */
public final class PausingMain {
  /** The line printed when paused. */
  static final String PAUSED = "PAUSED";

  private PausingMain() {}

  public static void main(String[] args) {
    SweepCommand.childMain = PausingMain.class.getName();
    String at = System.getProperty("swim2d.test.pause");
    if (at != null) {
      String[] rg = at.split(":");
      int restart = Integer.parseInt(rg[0]);
      long generation = Long.parseLong(rg[1]);
      CountDownLatch release = new CountDownLatch(1);
      Runtime.getRuntime().addShutdownHook(new Thread(release::countDown, "pausing-main-release"));
      OptimizeCommand.watcher = new SearchListener() {
        @Override
        public void onCheckpoint(RestartState state) {
          if (state.restart() == restart && state.engine().iteration() == generation) {
            System.err.println(PAUSED + " " + at);
            System.err.flush();
            try {
              release.await();
            } catch (InterruptedException e) {
              Thread.currentThread().interrupt();
            }
          }
        }
      };
    }
    SwimOptimize.main(args);
  }
}
