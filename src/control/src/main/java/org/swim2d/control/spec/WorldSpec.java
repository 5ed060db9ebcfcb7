package org.swim2d.control.spec;

import java.util.LinkedHashMap;
import java.util.Map;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;

/**
 * An experiment's own stepping, {@code "world": {"hz": .., "substeps": .., "velocityIterations": ..,
 * "positionIterations": .., "integration": "explicit" | "implicit", "drive": "held" | "substep"}}: each key it gives
 * replaces that value of the experiment's default world ({@link
 * ExperimentSpec#world()}), each it leaves out keeps it; a command-line option ({@code --hz}, {@code --substeps}) in
 * turn replaces the experiment's value. NaN or 0 = not given.
 *
 * @param hz control steps per second (NaN: not given)
 * @param substeps physics steps per control step (0: not given)
 * @param velocityIterations the solver's velocity iterations per physics step (0: not given)
 * @param positionIterations the solver's position iterations per physics step (-1: not given)
 * @param integration how a physics step integrates the paper's drag (null: not given)
 * @param drive where the drives are evaluated, once per control step or at every sub-step (null: not given)
 */
public record WorldSpec(double hz, int substeps, int velocityIterations, int positionIterations,
                        Integration integration, DriveUpdate drive) {
  /** No key given: the experiment's default world. */
  public static final WorldSpec NONE = new WorldSpec(Double.NaN, 0, 0, -1, null, null);

  /** True if no key is given. */
  public boolean isEmpty() {
    return equals(NONE);
  }

  /** {@code base} with the given keys replaced (IllegalArgumentException if they make no world). */
  public WorldSettings over(WorldSettings base) {
    WorldSettings w = base;
    if (!Double.isNaN(hz)) {
      w = w.withHz(hz);
    }
    if (substeps != 0) {
      w = w.withSubsteps(substeps);
    }
    if (velocityIterations != 0) {
      w = w.withVelocityIterations(velocityIterations);
    }
    if (positionIterations >= 0) {
      w = w.withPositionIterations(positionIterations);
    }
    if (integration != null) {
      w = w.withIntegration(integration);
    }
    if (drive != null) {
      w = w.withDrive(drive);
    }
    return w;
  }

  /** The given keys and values, as the file names them (empty if none). */
  public Map<String, Object> given() {
    Map<String, Object> m = new LinkedHashMap<>();
    if (!Double.isNaN(hz)) {
      m.put("hz", hz);
    }
    if (substeps != 0) {
      m.put("substeps", substeps);
    }
    if (velocityIterations != 0) {
      m.put("velocityIterations", velocityIterations);
    }
    if (positionIterations >= 0) {
      m.put("positionIterations", positionIterations);
    }
    if (integration != null) {
      m.put("integration", integration.key());
    }
    if (drive != null) {
      m.put("drive", drive.key());
    }
    return m;
  }
}
