package org.swim2d.optimize.setting;

import java.util.EnumSet;
import java.util.Set;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.Legacy;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.WorldSettings;
import org.swim2d.search.SearchSettings;

/**
 * The settings being made from a {@link SettingValues}: the search's builder and the episode's fluid, world and
 * legacy switches, each {@link Setting} writing its own part. The stagnation test's two fields are one builder
 * call, so they wait here until {@link #search()}.
 */
final class Draft {
  final SearchSettings.Builder search;
  FluidParams fluid;
  WorldSettings world;
  Set<Legacy> legacy = EnumSet.noneOf(Legacy.class);
  int stagnationGenerations;
  double stagnationTolerance;

  Draft(SearchSettings base, FluidParams fluid, WorldSettings world) {
    this.search = base.toBuilder();
    this.fluid = fluid;
    this.world = world;
    this.stagnationGenerations = base.stagnationGenerations();
    this.stagnationTolerance = base.stagnationTolerance();
  }

  SearchSettings.Builder search() {
    return search.stagnation(stagnationGenerations, stagnationTolerance);
  }

  EpisodeSettings episode() {
    return new EpisodeSettings(fluid, world, legacy);
  }
}
