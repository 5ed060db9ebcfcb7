/**
 * Control (paper section 4): torque motors, reference trajectories tracked by PD control, phase sources, characters
 * as data and the {@link org.swim2d.control.Episode} that steps them in the fluid.
 */
package org.swim2d.control;
