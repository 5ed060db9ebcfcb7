package org.swim2d.control.spec;

import java.util.List;

/**
 * The body one parameter vector gives a character: its bodies and joints as they are built into the world (sizes,
 * positions, anchors, densities and limits after the morphology slots), the values of those slots, and the totals.
 *
 * @param bodies in the character's body order
 * @param joints in the character's joint order, anchors where the resized bodies put them
 * @param values the value of each morphology slot as built (after normalising), in slot order
 * @param area total area of every body, m²
 * @param mass total mass of every body (area x density)
 * @param penalty the {@code body} cost term of a total held by a penalty, else 0
 */
public record BodyPlan(List<BodySpec> bodies, List<JointSpec> joints, double[] values, double area, double mass,
    double penalty) {
  public BodyPlan {
    bodies = List.copyOf(bodies);
    joints = List.copyOf(joints);
    values = values.clone();
  }

  /** The file's own body. */
  public static BodyPlan of(List<BodySpec> bodies, List<JointSpec> joints) {
    return new BodyPlan(bodies, joints, new double[0], totalArea(bodies), totalMass(bodies), 0);
  }

  @Override
  public double[] values() {
    return values.clone();
  }

  /** Sum of the bodies' areas. */
  public static double totalArea(List<BodySpec> bodies) {
    double a = 0;
    for (BodySpec b : bodies) {
      a += b.shape().area();
    }
    return a;
  }

  /** Sum of the bodies' masses (area x density). */
  public static double totalMass(List<BodySpec> bodies) {
    double m = 0;
    for (BodySpec b : bodies) {
      m += b.shape().area() * b.density();
    }
    return m;
  }

  public int bodyIndex(String name) {
    return indexOf(bodies, name);
  }

  /** Index of the body named {@code name} in {@code bodies}, or -1. */
  public static int indexOf(List<BodySpec> bodies, String name) {
    for (int i = 0; i < bodies.size(); i++) {
      if (bodies.get(i).name().equals(name)) {
        return i;
      }
    }
    return -1;
  }

  public BodySpec body(String name) {
    int i = bodyIndex(name);
    if (i < 0) {
      throw new IllegalArgumentException("no body '" + name + "'");
    }
    return bodies.get(i);
  }

  public JointSpec joint(String name) {
    return joints.stream().filter(j -> j.name().equals(name)).findFirst()
        .orElseThrow(() -> new IllegalArgumentException("no joint '" + name + "'"));
  }
}
