package org.swim2d.control.spec;

/**
 * A second gait of one joint for when the swimmer is under water (beyond the paper): below {@code from} metres
 * of root depth the joint follows its controller's own (surface) reference, below {@code to} this one, and in
 * between a smoothstep blend of the two (target angles on the circle, PD torques linearly). A stroke that needs
 * the air for its recovery (the crawl's arms) cannot swim once the body has sunk; the deep gait can be a kick.
 *
 * @param from root depth where the blend starts (weight 0 above it), m
 * @param to root depth where the deep gait has taken over (weight 1 below it), m; {@code > from}
 * @param controller the deep gait's trajectory, phase, PD gains and feedback; its parameter block is its own
 */
public record DeepGait(double from, double to, ControllerSpec controller) {
  public DeepGait {
    if (!(Double.isFinite(from) && Double.isFinite(to) && to > from)) {
      throw new IllegalArgumentException("deep gait depths must be finite with from < to, were " + from + ", " + to);
    }
    if (controller.kind() != ControllerSpec.Kind.TRAJECTORY || controller.deep() != null) {
      throw new IllegalArgumentException("a deep gait is a trajectory controller without a deep gait of its own");
    }
  }

  /** The deep gait's weight at root depth {@code depth}: 0 above {@code from}, 1 below {@code to}, smoothstep between. */
  public static double weight(double depth, double from, double to) {
    if (depth <= from) {
      return 0;
    }
    if (depth >= to) {
      return 1;
    }
    double u = (depth - from) / (to - from);
    return u * u * (3 - 2 * u);
  }
}
