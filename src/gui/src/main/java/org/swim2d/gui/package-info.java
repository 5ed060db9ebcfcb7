/** The Swing swim testbed (paper section 6, Figure 3): replays an optimized stroke live in the fluid. */
package org.swim2d.gui;
