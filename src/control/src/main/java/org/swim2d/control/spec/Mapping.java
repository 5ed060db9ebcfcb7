package org.swim2d.control.spec;

/**
 * How one raw CMA-ES coordinate x becomes a controller parameter (docs/original.md section 5):
 * {@code value = max(offset + scale * (abs ? |x| : x), floor)}, or a fixed value that is not optimized.
 * Examples: the paddle's period {@code 5|x|}, the tadpole's periods {@code 0.2 + |x|}, the human's fixed period 1.
 *
 * @param fixed the value when the slot is not optimized, else null
 */
public record Mapping(Double fixed, double scale, double offset, boolean abs, double floor) {
  public static final Mapping IDENTITY = new Mapping(null, 1, 0, false, Double.NEGATIVE_INFINITY);

  public static Mapping fixedAt(double value) {
    return new Mapping(value, 1, 0, false, Double.NEGATIVE_INFINITY);
  }

  public boolean optimized() {
    return fixed == null;
  }

  /** The parameter value for raw coordinate {@code x} (ignored when fixed). */
  public double apply(double x) {
    if (fixed != null) {
      return fixed;
    }
    return Math.max(offset + scale * (abs ? Math.abs(x) : x), floor);
  }
}
