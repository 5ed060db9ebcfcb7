package org.swim2d.physics;

import java.util.Locale;

/**
 * How a physics step integrates the paper's drag (eq. 2), a world setting beside the rates ({@link WorldSettings}).
 * The hydrodynamic model's forces are always integrated implicitly ({@link FluidController#integrateAddedMass}).
 */
public enum Integration {
  /**
   * The original's: the drag from the state at the start of the step is applied as a force through the step
   * (forward Euler). A light body's drag rate {@code h C_d L |v|^(p-1) / m} of order 1 overshoots.
   */
  EXPLICIT,
  /**
   * Linearised backward Euler: after the world step each body's velocity change is solved with its drag's damping
   * D = -dF/d(v, w), {@code (M + h D) dv = M dv_step}; unconditionally stable, first order like the explicit step.
   */
  IMPLICIT;

  /** The name a file and the command line use: {@code explicit}, {@code implicit}. */
  public String key() {
    return name().toLowerCase(Locale.ROOT);
  }

  /** The integration named {@code key} (case-sensitive), or IllegalArgumentException naming the choices. */
  public static Integration of(String key) {
    for (Integration i : values()) {
      if (i.key().equals(key)) {
        return i;
      }
    }
    throw new IllegalArgumentException("integration must be explicit or implicit, but was \"" + key + "\"");
  }
}
