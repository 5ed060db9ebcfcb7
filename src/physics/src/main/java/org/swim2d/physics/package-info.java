/**
 * The simulated world of swim2d: JBox2D rigid bodies in a fluid half-plane that applies buoyancy (paper eq. 1),
 * drag (eq. 2) and optional lift. {@link org.swim2d.physics.SwimWorld} is the entry point;
 * {@link org.swim2d.physics.Submerged} holds the clipping geometry. Nothing here knows about characters or costs.
 */
package org.swim2d.physics;
