package org.swim2d.optimize.setting;

import java.util.EnumMap;
import java.util.Map;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.InputException;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.run.ExperimentSearch;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.WorldSettings;
import org.swim2d.search.SearchSettings;

/**
 * The settings a command line (or the window) gives, by {@link Setting}; those not given keep the experiment's
 * values or the defaults. It makes the search and episode settings of a run, row by row in table order, with the
 * few rules that join rows.
 */
public final class SettingValues {
  private final Map<Setting, Object> given = new EnumMap<>(Setting.class);
  private final boolean frozen;

  /** No setting given yet; {@link #put} gives them. */
  public SettingValues() {
    this.frozen = false;
  }

  private SettingValues(SettingValues[] parts) {
    for (SettingValues p : parts) {
      given.putAll(p.given);
    }
    this.frozen = true;
  }

  /**
   * An unmodifiable copy of what {@code parts} give (a row given in two: the later's), for a value that must not
   * change once made (a run's request).
   */
  public static SettingValues copyOf(SettingValues... parts) {
    return new SettingValues(parts.clone());
  }

  /** Sets {@code s} to {@code value}, of the row's {@link Setting#cliType()}; checked when the settings are made. */
  public SettingValues put(Setting s, Object value) {
    if (frozen) {
      throw new UnsupportedOperationException("a copy of settings given is not changed");
    }
    if (!s.cliType().isInstance(value)) {
      throw new IllegalArgumentException(s.option() + " takes a " + s.cliType().getSimpleName() + ", was " + value);
    }
    given.put(s, value);
    return this;
  }

  public boolean given(Setting s) {
    return given.containsKey(s);
  }

  /** True if any setting of {@code group} is given. */
  public boolean any(Setting.Group group) {
    return given.keySet().stream().anyMatch(s -> s.group() == group);
  }

  /**
   * An experiment's search settings as the original ran it (docs/original.md section 8) unless the file says
   * otherwise, or for an experiment of requirements the default search for them ({@link ExperimentSearch}), with
   * the default seed: what a run of it uses when nothing else is given.
   */
  public static SearchSettings experimentSettings(ExperimentSpec e) {
    return ExperimentSearch.settings(e).toBuilder().seed(Setting.DEFAULT_SEED).build();
  }

  /** What a run of {@code e} uses when nothing is given (results.csv's value of a key the spec leaves out). */
  public static Effective defaults(ExperimentSpec e, int dimension) {
    return new Effective(experimentSettings(e), EpisodeSettings.of(e), dimension);
  }

  /**
   * {@code base} with the given search settings over it; an {@link InputException} naming the option if one is
   * out of bounds or a rule between them does not hold. Threads and the wall-time budget are the caller's.
   */
  public SearchSettings.Builder search(SearchSettings base) {
    Draft d = new Draft(base, FluidParams.water(), WorldSettings.defaults());
    apply(d, Setting.Group.SEARCH);
    if (given(Setting.IPOP) && given(Setting.BIPOP) && (Boolean) given.get(Setting.IPOP)
        && (Boolean) given.get(Setting.BIPOP)) {
      throw new InputException("--ipop and --bipop are two restart strategies: give one");
    }
    if (Boolean.TRUE.equals(given.get(Setting.IPOP))) {
      d.search.bipop(false); // over an experiment of requirements' default BIPOP
    }
    if (Boolean.TRUE.equals(given.get(Setting.BIPOP)) && !base.bipop()) {
      if (!given(Setting.MAX_EVALUATIONS) && !given(Setting.RESTARTS)) {
        throw new InputException("--bipop needs a budget: --max-evaluations N (or --restarts K as a cap)");
      }
      if (!given(Setting.RESTARTS)) {
        d.search.restarts(Setting.MAX_RESTARTS); // the budget ends it
      }
    }
    return d.search();
  }

  /**
   * The episode settings over {@code fluid} and {@code world} (an experiment's own, or water and the original's
   * stepping): the given fluid, rates and switches; an {@link InputException} naming the options if the control
   * rate and sub-steps give a physics rate above {@link WorldSettings#MAX_PHYSICS_HZ}.
   */
  public EpisodeSettings episode(FluidParams fluid, WorldSettings world) {
    Draft d = new Draft(SearchSettings.builder().build(), fluid, world);
    double hz = given(Setting.HZ) ? (Double) Setting.HZ.check(given.get(Setting.HZ)) : world.hz();
    int substeps = given(Setting.SUBSTEPS) ? (Integer) Setting.SUBSTEPS.check(given.get(Setting.SUBSTEPS))
        : world.substeps();
    if (hz * substeps > WorldSettings.MAX_PHYSICS_HZ) {
      throw new InputException(Setting.HZ.option() + " " + Numbers.format(hz) + " with " + Setting.SUBSTEPS.option()
          + " " + substeps + " gives a physics rate of " + Numbers.format(hz * substeps) + " Hz, above "
          + Numbers.format(WorldSettings.MAX_PHYSICS_HZ));
    }
    apply(d, Setting.Group.EPISODE);
    return d.episode();
  }

  /** The episode settings over the default water and the original's stepping ({@link #episode(FluidParams, WorldSettings)}). */
  public EpisodeSettings episode() {
    return episode(FluidParams.water(), WorldSettings.defaults());
  }

  /**
   * The episode settings of {@code experiment}: its own fluid over the default water ({@code "fluid"} in the
   * character file) and its own world ({@link ExperimentSpec#world()}), the given settings over that. This is the
   * effective fluid and stepping run.json records.
   */
  public EpisodeSettings episode(ExperimentSpec experiment) {
    return episode(experiment.fluidOver(FluidParams.water()), experiment.world());
  }

  private void apply(Draft d, Setting.Group group) {
    for (Setting s : Setting.values()) {
      if (s.group() != group || !given(s)) {
        continue;
      }
      if (s.needs() != null && !given(s.needs())) {
        throw new InputException(s.option() + " needs " + s.needs().option() + " " + s.needs().label());
      }
      s.apply(d, given.get(s));
    }
  }
}
