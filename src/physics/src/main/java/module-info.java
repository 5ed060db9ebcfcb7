/**
 * The world and the fluid: JBox2D 2.2.1.1 plus buoyancy and drag (paper section 3.2, eqs. 1-2).
 *
 * <p>Its one package is its API, and JBox2D's types are part of it (a {@code SwimWorld} is a JBox2D {@code World}
 * with the fluid), so every module that reads this one reads JBox2D too.
 */
module org.swim2d.physics {
  // JBox2D 2.2.1.1 has no module descriptor and no Automatic-Module-Name: on the module path it is the automatic
  // module Java names after its jar, jbox2d-library-2.2.1.1.jar -> jbox2d.library (the version is dropped, the
  // dash becomes a dot). The name is stable: Maven always names the jar <artifactId>-<version>.jar, the version is
  // pinned in the parent pom, and 2.2.1.1 (2014) is JBox2D's last release on Central, so no later jar can bring
  // another name. An automatic module opens every package, which RecycledWorld's reflection needs.
  requires transitive jbox2d.library;

  exports org.swim2d.physics;
}
