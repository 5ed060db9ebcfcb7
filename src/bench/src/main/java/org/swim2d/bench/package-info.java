/** JMH benchmarks of episodes, bare JBox2D and the fluid controller (docs/performance.md). */
package org.swim2d.bench;
