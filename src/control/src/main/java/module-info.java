/**
 * Motors, trajectories, PD and phase (paper section 4), characters as data and the episode loop.
 *
 * <p>Every package is exported: the optimizer, the window, the benchmarks and the report all read characters
 * ({@code load}, {@code spec}), step episodes (the root package), share the leaf types ({@code base}) and name
 * cost terms, measures and steering layers ({@code cost}, {@code measure}, {@code steer}). The readers inside
 * {@code load} stay package-private.
 */
module org.swim2d.control {
  requires transitive org.swim2d.physics;
  // Character files are JSON read as trees (no data binding), so nothing here is opened to Jackson.
  requires com.fasterxml.jackson.databind;

  exports org.swim2d.control;
  exports org.swim2d.control.base;
  exports org.swim2d.control.cost;
  exports org.swim2d.control.load;
  exports org.swim2d.control.measure;
  exports org.swim2d.control.spec;
  exports org.swim2d.control.steer;
}
