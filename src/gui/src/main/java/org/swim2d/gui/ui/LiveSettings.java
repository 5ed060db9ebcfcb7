package org.swim2d.gui.ui;

import java.util.Collections;
import java.util.EnumSet;
import java.util.Objects;
import java.util.Set;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.Legacy;
import org.swim2d.gui.scene.LoadedScene;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.WorldSettings;

/**
 * The settings the window's scenes run with, kept across scenes as the original's sliders were: the live fluid
 * and stepping, the legacy switches, and the settings {@code swim-optimize evaluate} would use for the current
 * scene's file (the HUD compares with those).
 *
 * @param fluid the fluid the sliders give
 * @param world the stepping the sliders give
 * @param legacy the switches the scene runs with (the file's record, or what the user ticked)
 * @param reference what evaluate would use for the scene's file
 */
public record LiveSettings(FluidParams fluid, WorldSettings world, Set<Legacy> legacy, EpisodeSettings reference) {
  /** Water, the original's stepping, every correction on. */
  public static final LiveSettings DEFAULT = new LiveSettings(FluidParams.water(), WorldSettings.defaults(),
      Set.of(), EpisodeSettings.defaults());

  public LiveSettings {
    Objects.requireNonNull(fluid, "fluid");
    Objects.requireNonNull(world, "world");
    Objects.requireNonNull(reference, "reference");
    legacy = legacy.isEmpty() ? Set.of() : Collections.unmodifiableSet(EnumSet.copyOf(legacy));
  }

  /** The episode settings scenes run with: the live fluid and stepping, and the legacy switches. */
  public EpisodeSettings episode() {
    return new EpisodeSettings(fluid, world, legacy);
  }

  public LiveSettings withFluid(FluidParams f) {
    return new LiveSettings(f, world, legacy, reference);
  }

  public LiveSettings withWorld(WorldSettings w) {
    return new LiveSettings(fluid, w, legacy, reference);
  }

  public LiveSettings withLegacy(Set<Legacy> switches) {
    return new LiveSettings(fluid, world, switches, reference);
  }

  /**
   * The settings {@code loaded} runs with. A file optimized with another fluid, step rate or legacy switches (its
   * run.json or comment lines say so) is replayed with them, and the HUD compares with evaluate under those flags;
   * otherwise the live settings stay, but for an experiment with its own fluid, which it starts in.
   */
  public LiveSettings adopt(LoadedScene loaded) {
    EpisodeSettings rec = loaded.recorded();
    if (rec != null && !rec.equals(EpisodeSettings.defaults())) {
      return new LiveSettings(rec.fluid(), world.withHz(rec.world().hz()).withSubsteps(rec.world().substeps())
          .withIntegration(rec.world().integration()).withDrive(rec.world().drive()),
          rec.legacy(), rec);
    }
    FluidParams f = fluid;
    WorldSettings w = world;
    EpisodeSettings ref = EpisodeSettings.defaults();
    if (!loaded.parts().isEmpty()) { // an experiment runs in its own fluid and world, as evaluate runs it
      EpisodeSettings own = EpisodeSettings.of(loaded.parts().get(0).experiment());
      if (!own.fluid().equals(FluidParams.water())) {
        f = own.fluid();
        ref = ref.withFluid(own.fluid());
      }
      // sub-stepped with the implicit drag for requirements, one explicit step for eq. 9
      w = w.withSubsteps(own.world().substeps()).withIntegration(own.world().integration())
          .withDrive(own.world().drive());
      if (!own.world().equals(WorldSettings.defaults())) {
        w = w.withHz(own.world().hz()).withVelocityIterations(own.world().velocityIterations())
            .withPositionIterations(own.world().positionIterations());
        ref = ref.withWorld(own.world());
      }
    }
    return new LiveSettings(f, w, Set.of(), ref);
  }
}
