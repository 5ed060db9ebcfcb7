/** The fluid world: JBox2D bodies plus buoyancy and drag (paper section 3.2, eqs. 1-2). */
package org.swim2d.physics;
