package org.swim2d.gui.render;

import java.util.Set;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.Legacy;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.WorldSettings;
import picocli.CommandLine.Option;

/**
 * The fluid, step-rate and legacy flags that optimize, evaluate and render share (design.md), with the command
 * line's names: each changes one field of the default fluid (density 1.1, drag 0.7, p 1, C_b 1, no flow, no lift).
 * (The command line's own {@code FluidOptions} keeps its {@code settings()} package-private, so render has this
 * copy.)
 */
public final class FluidOptions {
  @Option(names = "--density", paramLabel = "D", description = "fluid density (default 1.1)")
  Double density;

  @Option(names = "--drag", paramLabel = "C", description = "drag coefficient (default 0.7)")
  Double drag;

  @Option(names = "--drag-exponent", paramLabel = "P", description = "drag exponent p in [1, 2] (default 1)")
  Double dragExponent;

  @Option(names = "--buoyancy", paramLabel = "CB", description = "buoyancy scale C_b (default 1)")
  Double buoyancy;

  @Option(names = "--flow", paramLabel = "V", description = "horizontal flow velocity, m/s (default 0)")
  Double flow;

  @Option(names = "--lift", paramLabel = "L", description = "lift coefficient (default 0: no lift)")
  Double lift;

  @Option(names = "--hz", paramLabel = "HZ", description = "world steps per simulated second, in (0, 10000] (default 60)")
  Double hz;

  @Option(names = "--legacy", paramLabel = "SWITCHES",
      description = "comma-separated legacy switches to turn back on, or 'all'")
  String legacy;

  /** The episode settings these flags give; throws IllegalArgumentException or InputException for bad values. */
  public EpisodeSettings settings() {
    FluidParams f = FluidParams.water();
    if (density != null) {
      f = f.withDensity(density);
    }
    if (drag != null) {
      f = f.withDragCoefficient(drag);
    }
    if (dragExponent != null) {
      f = f.withDragExponent(dragExponent);
    }
    if (buoyancy != null) {
      f = f.withBuoyancyScale(buoyancy);
    }
    if (flow != null) {
      f = f.withFlowVelocity(flow);
    }
    if (lift != null) {
      f = f.withLiftCoefficient(lift);
    }
    WorldSettings w = WorldSettings.defaults();
    if (hz != null) {
      if (!(hz > 0 && hz <= 10_000)) {
        throw new IllegalArgumentException("--hz must be in (0, 10000], was " + hz);
      }
      w = w.withHz(hz);
    }
    Set<Legacy> switches = Legacy.parse(legacy);
    return new EpisodeSettings(f, w, switches);
  }
}
