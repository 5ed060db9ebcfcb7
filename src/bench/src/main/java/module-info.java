/** JMH benchmarks and timing harnesses. Nothing is exported: each is a main of its own (docs/performance.md). */
module org.swim2d.bench {
  requires org.swim2d.optimize;
  requires com.fasterxml.jackson.databind;
  // JMH 1.37 has no descriptor and no Automatic-Module-Name: the automatic module jmh.core, after jmh-core-1.37.jar.
  requires jmh.core;

  // JMH instantiates the benchmarks and their states reflectively.
  opens org.swim2d.bench to jmh.core;
}
