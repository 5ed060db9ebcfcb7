package org.swim2d.optimize.cli;

import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.InputException;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.setting.Setting;
import picocli.CommandLine.Command;

/**
 * The options every command that runs episodes shares (docs/optimizer.md): the fluid, the world's step rate and the
 * legacy switches, the {@link Setting.Group#EPISODE} rows of the table. Unset options keep the defaults of
 * {@link EpisodeSettings#defaults()}, or for an experiment with its own {@code fluid}, that fluid (each option
 * replaces the experiment's value); each set option is checked so the message names the option.
 */
@Command(modelTransformer = SettingOptions.Rows.class)
public final class FluidOptions extends SettingOptions {
  public FluidOptions() {
    super(Setting.Group.EPISODE);
  }

  /** True if any of these options was given. */
  boolean any() {
    return values().any(Setting.Group.EPISODE);
  }

  /** The episode settings these options describe; an {@link InputException} naming the option if one is bad. */
  public EpisodeSettings settings() {
    return values().episode();
  }

  /**
   * The episode settings of {@code experiment}: its own fluid over the default water ({@code "fluid"} in the
   * character file) and its own world ({@link ExperimentSpec#world()}), with these options over that. This is the
   * effective fluid and stepping run.json records.
   */
  public EpisodeSettings settings(ExperimentSpec experiment) {
    return values().episode(experiment);
  }

  /** {@code v}, or an {@link InputException} naming the option if it is not finite. */
  static double finite(String option, double v) {
    return Numbers.finite(option, v);
  }
}
