package org.swim2d.physics;

import java.util.Locale;

/**
 * Where the swimmers' drives (their joints' reference angles, servo speeds and PD torques, the balance layer's
 * terms) are evaluated within a control step, a world setting beside the sub-steps ({@link WorldSettings}). With one
 * physics step per control step both are the same arithmetic. Steering decisions and the cost's sampling stay at
 * the control step either way (docs/physics.md, "Convergence").
 */
public enum DriveUpdate {
  /**
   * The original's: once per control step at its start t; the sub-steps apply the same torques again and a servo
   * keeps its commanded speed.
   */
  HELD,
  /**
   * At every physics sub-step k, at t + k h with the root's state then: the gait's clock, the servo's feedback and
   * the balance terms follow the physics step instead of jumping once per control step.
   */
  SUBSTEP;

  /** The name a file and the command line use: {@code held}, {@code substep}. */
  public String key() {
    return name().toLowerCase(Locale.ROOT);
  }

  /** The drive update named {@code key} (case-sensitive), or IllegalArgumentException naming the choices. */
  public static DriveUpdate of(String key) {
    for (DriveUpdate d : values()) {
      if (d.key().equals(key)) {
        return d;
      }
    }
    throw new IllegalArgumentException("drive must be held or substep, but was \"" + key + "\"");
  }
}
