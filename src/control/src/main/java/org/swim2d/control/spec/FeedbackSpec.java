package org.swim2d.control.spec;

import java.util.ArrayList;
import java.util.List;

/**
 * Balance and depth feedback of one trajectory controller (beyond the paper; SIMBICON-style): the reference angle
 * becomes {@code q_r = trajectory(Phi) + k_a wrap(theta_root - theta_0) + k_w omega_root + k_d depth}, with
 * theta_0 the root's start angle, omega_root its angular velocity (rad/s) and depth = surface height - root centre
 * y (m, positive below the surface, 0 at the start). Each gain is a {@link Mapping}: fixed (not optimized) or a
 * slot of the controller's parameter block, after its basis slots, named {@code feedback.angle},
 * {@code feedback.rate}, {@code feedback.depth}.
 *
 * @param angle k_a, rad per rad of root orientation error
 * @param rate k_w, rad per rad/s of root angular velocity
 * @param depth k_d, rad per m of root depth
 */
public record FeedbackSpec(Mapping angle, Mapping rate, Mapping depth) {
  /** No feedback: every gain fixed at 0 (the paper's controllers). */
  public static final FeedbackSpec NONE =
      new FeedbackSpec(Mapping.fixedAt(0), Mapping.fixedAt(0), Mapping.fixedAt(0));

  /** The slot names in vector order. */
  public static final List<String> SLOTS = List.of("feedback.angle", "feedback.rate", "feedback.depth");

  private List<Mapping> mappings() {
    return List.of(angle, rate, depth);
  }

  /** True if some gain is optimized or fixed at a non-zero value. */
  public boolean active() {
    for (Mapping m : mappings()) {
      if (m.optimized() || m.apply(0) != 0) {
        return true;
      }
    }
    return false;
  }

  /** The optimized slots, in vector order. */
  public List<String> freeSlots() {
    List<String> s = new ArrayList<>();
    List<Mapping> m = mappings();
    for (int i = 0; i < m.size(); i++) {
      if (m.get(i).optimized()) {
        s.add(SLOTS.get(i));
      }
    }
    return s;
  }

  /** The gains {k_a, k_w, k_d}, reading the optimized ones from {@code x} at {@code offset}. */
  public double[] values(double[] x, int offset) {
    List<Mapping> m = mappings();
    double[] v = new double[m.size()];
    int k = offset;
    for (int i = 0; i < v.length; i++) {
      v[i] = m.get(i).optimized() ? m.get(i).apply(x[k++]) : m.get(i).apply(0);
    }
    return v;
  }
}
