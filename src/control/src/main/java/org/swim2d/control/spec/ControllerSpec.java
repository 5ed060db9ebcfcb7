package org.swim2d.control.spec;

/**
 * What drives one joint: a reference trajectory tracked by PD control (paper section 4.2) or a direct torque
 * motor (section 4.1).
 *
 * @param joint the actuated joint
 * @param kind trajectory (PD) or motor
 * @param block name of the parameter block this controller reads; controllers naming the same block share its
 *     values (the human's left limbs reuse the right side's)
 * @param basis the trajectory's or motor's basis functions and parameter mappings
 * @param phaseJoint joint whose angle is the phase (paper section 7.3), or null for time
 * @param kp PD proportional gain, N·m/rad (trajectory only): fixed, or an optimized slot {@code kp} of the block
 * @param kd PD damping, N·m·s/rad (trajectory only): fixed, or an optimized slot {@code kd} of the block
 * @param maxTorque motor torque limit, N·m (motor only)
 * @param phaseShift rad added to every sine term's phase (CRAWL's left limbs: pi)
 * @param meanShift fraction of the period added to every Gaussian mean, modulo the period (CRAWL: 0.5)
 * @param reaction false: the torque goes with the same sign to both bodies (the original's defect, only under
 *     legacy {@code reaction-torque})
 * @param passive true: no torque at all (the original's torque-motor humans, legacy {@code human-motors})
 * @param feedback balance and depth feedback added to the reference angle (trajectory only; {@link
 *     FeedbackSpec#NONE} for none)
 * @param deep the joint's gait for when the swimmer is deep, blended in by root depth; null for none
 */
public record ControllerSpec(
    String joint,
    Kind kind,
    String block,
    BasisSpec basis,
    String phaseJoint,
    Mapping kp,
    Mapping kd,
    double maxTorque,
    double phaseShift,
    double meanShift,
    boolean reaction,
    boolean passive,
    FeedbackSpec feedback,
    DeepGait deep) {
  public ControllerSpec {
    if (feedback == null) {
      feedback = FeedbackSpec.NONE;
    }
  }

  /**
   * A controller that reads a parameter block, with the index of the controller (of the character's list) it
   * belongs to: the controller itself, or its deep gait.
   */
  public record Owned(ControllerSpec controller, int owner) {}

  /**
   * Every controller that reads a parameter block, in the vector's order: the controllers as listed, then their
   * deep gaits (so adding deep gaits leaves the surface stroke's slots where they were). The loader lays the
   * blocks out in this order and the {@link org.swim2d.control.Swimmer} reads them back in it.
   */
  public static java.util.List<Owned> inParameterOrder(java.util.List<ControllerSpec> controllers) {
    java.util.List<Owned> ordered = new java.util.ArrayList<>();
    for (int i = 0; i < controllers.size(); i++) {
      ordered.add(new Owned(controllers.get(i), i));
    }
    for (int i = 0; i < controllers.size(); i++) {
      if (controllers.get(i).deep() != null) {
        ordered.add(new Owned(controllers.get(i).deep().controller(), i));
      }
    }
    return ordered;
  }

  /** The same controller with no deep gait: what the deep gait itself is built from. */
  public ControllerSpec(String joint, Kind kind, String block, BasisSpec basis, String phaseJoint, Mapping kp,
      Mapping kd, double maxTorque, double phaseShift, double meanShift, boolean reaction, boolean passive,
      FeedbackSpec feedback) {
    this(joint, kind, block, basis, phaseJoint, kp, kd, maxTorque, phaseShift, meanShift, reaction, passive,
        feedback, null);
  }

  /**
   * The optimized slots of this controller's parameter block: the basis slots, then {@code kp} and {@code kd} if
   * optimized, then the feedback gains.
   */
  public java.util.List<String> freeSlots() {
    java.util.List<String> s = new java.util.ArrayList<>(basis.freeSlots());
    if (kp.optimized()) {
      s.add("kp");
    }
    if (kd.optimized()) {
      s.add("kd");
    }
    s.addAll(feedback.freeSlots());
    return s;
  }

  /** {kp, kd} for the vector {@code x} whose block starts at {@code offset}. */
  public double[] pdGains(double[] x, int offset) {
    int k = offset + basis.freeSlots().size();
    double p = kp.optimized() ? kp.apply(x[k++]) : kp.apply(0);
    double d = kd.optimized() ? kd.apply(x[k]) : kd.apply(0);
    return new double[] {p, d};
  }

  /** Offset of the feedback gains within the block. */
  public int feedbackOffset() {
    return basis.freeSlots().size() + (kp.optimized() ? 1 : 0) + (kd.optimized() ? 1 : 0);
  }

  public enum Kind {
    TRAJECTORY,
    MOTOR
  }
}
