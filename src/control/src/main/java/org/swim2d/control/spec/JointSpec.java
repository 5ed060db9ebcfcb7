package org.swim2d.control.spec;

/**
 * A revolute joint. Its angle q is the child's rotation relative to the parent, measured from the build pose
 * (JBox2D 2.2.1.1's convention, docs/original.md section 0, correction 11).
 *
 * @param name unique within the character
 * @param parent body A
 * @param child body B
 * @param anchor hinge point in the build frame, m
 * @param lower lower limit on q in rad, or null for no limits (then {@code upper} is null too)
 * @param upper upper limit on q in rad
 * @param copies how many identical revolute constraints to create: 1, or 2 for the original's duplicated joints
 *     (legacy {@code duplicate-joints})
 */
public record JointSpec(String name, String parent, String child, Point anchor, Double lower, Double upper,
    int copies) {
  public boolean limited() {
    return lower != null;
  }
}
