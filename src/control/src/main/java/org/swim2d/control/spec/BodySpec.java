package org.swim2d.control.spec;

/**
 * One rigid body of a character.
 *
 * @param name unique within the character
 * @param shape outline in the body frame
 * @param position body origin in the build frame, m (the root's is moved to the water line at start)
 * @param angle build angle, rad (joint angles are measured from the build pose)
 * @param density areal density, kg/m² (mass = area x density); the fluid's is 1.1
 * @param color drawing colour as {@code #rrggbb}, or null for the scene's colour
 */
public record BodySpec(String name, ShapeSpec shape, Point position, double angle, double density, String color) {}
