/**
 * CMA-ES behind one ask/tell interface, its restart strategies, budgets, constraint handling and the evaluation
 * pool; it minimizes a {@code double[] -> double} and knows nothing of swimmers (the API: see the package doc).
 */
module org.swim2d.search {
  // Commons Math 3.6.1 (its CMAESOptimizer and MersenneTwister, behind CommonsCma and the seeded generators) has no
  // module descriptor and no Automatic-Module-Name: it is the automatic module commons.math3, named after its jar
  // commons-math3-3.6.1.jar. Stable for the same reason as JBox2D's: the version is pinned and 3.6.1 (2016) is the
  // last 3.x release. No Commons Math type is part of this module's API, so the requirement is not transitive.
  requires commons.math3;

  exports org.swim2d.search;
}
