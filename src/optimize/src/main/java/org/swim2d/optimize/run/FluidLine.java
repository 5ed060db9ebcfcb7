package org.swim2d.optimize.run;

import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.Legacy;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.FluidModel;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.FluidSetting;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;

/**
 * params.csv's {@code # fluid:} comment line: the fluid and stepping a vector was optimized in, written so a
 * person reads it and read back so the window replays the file in them.
 */
public final class FluidLine {
  private static final Pattern FLUID = Pattern.compile(
      "density ([^,]+), drag ([^,]+), p ([^,]+), C_b ([^,]+), flow ([^,]+), lift ([^,]+), ([^ ]+) Hz"
          + "(?: x (\\d+) substeps)?(?:, (implicit) drag)?(?:, (substep) drive)?(?:, (\\w+): (.*))?");

  private FluidLine() {}

  /**
   * params.csv's {@code # fluid:} line: {@code density 1.1, drag 0.7, p 1, C_b 1, flow 0, lift 0, 60 Hz}, with
   * {@code x 8 substeps} after the rate when the world takes more than one physics step per control step and
   * {@code , implicit drag} when it integrates the drag implicitly, {@code , substep drive} when it evaluates the
   * drives at every one of several physics steps (a line without it: held over the control step, as every file
   * written before; with one physics step both are the same arithmetic, so the line names none).
   */
  public static String describe(EpisodeSettings s) {
    FluidParams f = s.fluid();
    return "density " + Numbers.format(f.density()) + ", drag " + Numbers.format(f.dragCoefficient()) + ", p "
        + Numbers.format(f.dragExponent()) + ", C_b " + Numbers.format(f.buoyancyScale()) + ", flow "
        + Numbers.format(f.flowVelocity()) + ", lift " + Numbers.format(f.liftCoefficient()) + ", "
        + Numbers.format(s.world().hz()) + " Hz"
        + (s.world().substeps() == 1 ? "" : " x " + s.world().substeps() + " substeps")
        + (s.world().integration() == Integration.EXPLICIT ? "" : ", " + s.world().integration().key() + " drag")
        + (s.world().drive() == DriveUpdate.HELD || s.world().substeps() == 1 ? ""
            : ", " + s.world().drive().key() + " drive")
        + (f.model() == FluidModel.PAPER ? "" : modelDescription(f));
  }

  /** {@code , hydrodynamic: viscosity 1.0E-6, pressureDrag 1.98, ...}: the model's rows of the fluid table. */
  private static String modelDescription(FluidParams f) {
    StringBuilder b = new StringBuilder(", ").append(f.model().id()).append(":");
    String sep = " ";
    for (FluidSetting row : FluidSetting.values()) {
      if (row.hydrodynamicOnly() && row != FluidSetting.MODEL) {
        b.append(sep).append(row.key()).append(' ').append(Numbers.format(row.value(f)));
        sep = ", ";
      }
    }
    return b.toString();
  }

  /**
   * The settings of params.csv's {@code # fluid:} and {@code # legacy:} lines (either may be null); empty if
   * both are null or the fluid line is not one {@link #describe} wrote.
   */
  public static Optional<EpisodeSettings> parse(String fluidLine, String legacyLine) {
    if (fluidLine == null && legacyLine == null) {
      return Optional.empty();
    }
    FluidParams fluid = FluidParams.water();
    WorldSettings world = WorldSettings.defaults();
    if (fluidLine != null) {
      Matcher m = FLUID.matcher(fluidLine);
      if (!m.matches()) {
        return Optional.empty();
      }
      fluid = new FluidParams(group(m, 1), group(m, 2), group(m, 3), group(m, 4), group(m, 5),
          fluid.surfaceHeight(), group(m, 6));
      world = world.withHz(group(m, 7));
      if (m.group(8) != null) {
        world = world.withSubsteps(Integer.parseInt(m.group(8)));
      }
      if (m.group(9) != null) {
        world = world.withIntegration(Integration.of(m.group(9)));
      }
      if (m.group(10) != null) {
        world = world.withDrive(DriveUpdate.of(m.group(10)));
      }
      if (m.group(11) != null) {
        try {
          fluid = fluid.withModel(FluidModel.parse(m.group(11)));
          for (String pair : m.group(12).split(", ")) {
            String[] kv = pair.strip().split(" ");
            FluidSetting row = FluidSetting.ofKey(kv[0]);
            if (row == null || kv.length != 2) {
              return Optional.empty();
            }
            fluid = row.with(fluid, Double.parseDouble(kv[1]));
          }
        } catch (IllegalArgumentException e) {
          return Optional.empty();
        }
      }
    }
    return Optional.of(new EpisodeSettings(fluid, world, Legacy.parse(legacyLine)));
  }

  private static double group(Matcher m, int g) {
    return Double.parseDouble(m.group(g).strip());
  }
}
