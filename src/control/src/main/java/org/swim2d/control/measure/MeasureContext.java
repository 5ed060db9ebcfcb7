package org.swim2d.control.measure;

import java.util.Map;
import org.swim2d.control.Episode;
import org.swim2d.control.spec.PathSpec;

/**
 * What a {@link Measure} needs to know about its episode besides the episode itself.
 *
 * @param swimmer which character of the episode (0 for the optimizer's only one)
 * @param settle the counted window starts here, s: steps that end after it count (the experiment's {@code settle})
 * @param pitchSetPoint theta_set, rad: the pitch the experiment asks for relative to the start angle (0 = level)
 * @param parameters the requirement's own parameters by key (reach: {@code by}); absent ones take the measure's
 *     default
 * @param path a course's path (every waypoint with its time limit), or null for an experiment without one
 */
record MeasureContext(int swimmer, double settle, double pitchSetPoint, Map<String, Double> parameters,
    PathSpec path) {
  public MeasureContext {
    parameters = Map.copyOf(parameters);
  }

  /** True if the step just taken ends after the settling time (the cost's rule, so both count the same steps). */
  public boolean counted(Episode e) {
    return e.time() > settle + 1e-9;
  }

  /** A parameter of the requirement, or {@code fallback} if it has none of that key. */
  public double parameter(String key, double fallback) {
    Double v = parameters.get(key);
    return v == null ? fallback : v;
  }
}
