package org.swim2d.optimize.io;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;

/**
 * The content of a parameter file: one value per slot of the character's layout, plus what the file's
 * comment lines said about it ({@code character}, {@code experiment}, {@code cost}, ...; empty for a file in
 * the original format).
 *
 * @param values one value per slot, in layout order, all finite
 * @param metadata comment keys and values in file order
 * @param lines the file's line number of each value (from 1), or empty when they are not known
 */
public record ParameterSet(List<Double> values, Map<String, String> metadata, List<Integer> lines) {
  public ParameterSet {
    values = List.copyOf(Objects.requireNonNull(values, "values"));
    metadata = Collections.unmodifiableMap(new LinkedHashMap<>(Objects.requireNonNull(metadata, "metadata")));
    lines = List.copyOf(Objects.requireNonNull(lines, "lines"));
  }

  /** Values and metadata, lines unknown. */
  public ParameterSet(List<Double> values, Map<String, String> metadata) {
    this(values, metadata, List.of());
  }

  /** {@code file:line} of value {@code index}, or just the file when the line is not known. */
  public String where(Object file, int index) {
    return index >= 0 && index < lines.size() ? file + ":" + lines.get(index) : String.valueOf(file);
  }

  /** The values as a fresh array, ready for a controller or a search's start vector. */
  public double[] toArray() {
    return values.stream().mapToDouble(Double::doubleValue).toArray();
  }

  public Optional<String> get(String key) {
    return Optional.ofNullable(metadata.get(key));
  }

  /** The recorded cost, if the file has a parseable {@code cost} comment. */
  public OptionalDouble cost() {
    try {
      return get("cost").map(c -> OptionalDouble.of(Double.parseDouble(c))).orElse(OptionalDouble.empty());
    } catch (NumberFormatException e) {
      return OptionalDouble.empty();
    }
  }
}
