package org.swim2d.gui.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.gui.scene.LoadedScene;
import org.swim2d.optimize.run.FluidLine;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;

/**
 * The window replays a parameter file in the world its {@code # fluid:} line records: the sub-steps, the drag's
 * integration and where the drives are evaluated, a line written before the drive was a setting held.
 */
class LiveSettingsTest {
  private static final String WATER = "density 1.1, drag 0.7, p 1, C_b 1, flow 0, lift 0, ";

  private static LiveSettings adopt(LiveSettings live, String fluidLine) {
    EpisodeSettings recorded = FluidLine.parse(WATER + fluidLine, null).orElseThrow();
    return live.adopt(new LoadedScene(null, List.of(), recorded));
  }

  @Test
  void aFileIsReplayedInTheWorldItRecords() {
    LiveSettings sub = adopt(LiveSettings.DEFAULT, "60 Hz x 4 substeps, implicit drag, substep drive");
    assertEquals(4, sub.world().substeps());
    assertEquals(Integration.IMPLICIT, sub.world().integration());
    assertEquals(DriveUpdate.SUBSTEP, sub.world().drive());
    assertEquals(DriveUpdate.SUBSTEP, sub.reference().world().drive(), "the HUD compares with evaluate --drive substep");

    LiveSettings held = adopt(sub, "60 Hz x 16 substeps, implicit drag");
    assertEquals(16, held.world().substeps());
    assertEquals(DriveUpdate.HELD, held.world().drive(), "a file written before the setting: held, as it was made");
    assertEquals(WorldSettings.defaults().withSubsteps(16).withIntegration(Integration.IMPLICIT), held.world());
  }
}
