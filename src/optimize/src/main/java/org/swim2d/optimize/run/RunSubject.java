package org.swim2d.optimize.run;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

/**
 * What a run optimized, as the caller knows it: the character and experiment, the character file's content
 * hash (so a later reader can tell whether the file changed), and any other options that shaped the cost.
 *
 * @param character character name, e.g. {@code tadpole}
 * @param characterFile the character file as given (a name from characters/ or a path)
 * @param characterHash content hash of the character file, e.g. {@code sha256:3f5a...}
 * @param experiment experiment name; null for the character's default
 * @param dimension length of the parameter vector
 * @param options everything else that changes the cost: fluid parameters, legacy switches, episode length,
 *     weights... (JSON-friendly values: strings, numbers, booleans, lists, maps)
 */
public record RunSubject(
    String character, String characterFile, String characterHash, String experiment, int dimension,
    Map<String, Object> options) {
  public RunSubject {
    Objects.requireNonNull(character, "character");
    options = Collections.unmodifiableMap(new LinkedHashMap<>(options == null ? Map.of() : options));
  }
}
