/**
 * The Swing testbed and the headless render command.
 *
 * <p>Exported are the packages the report draws with: the entry point ({@code org.swim2d.gui}), the scenes
 * ({@code scene}), the simulation the window steps ({@code sim}) and the drawing ({@code view}); the window's
 * panels ({@code ui}, {@code optimize}), recording ({@code record}) and the render command ({@code render}) are
 * its own.
 */
module org.swim2d.gui {
  requires transitive org.swim2d.optimize;
  requires com.fasterxml.jackson.databind;
  requires com.formdev.flatlaf;
  requires xchart;

  exports org.swim2d.gui;
  exports org.swim2d.gui.scene;
  exports org.swim2d.gui.sim;
  exports org.swim2d.gui.view;

  // picocli sets the annotated fields of swim-gui and render.
  opens org.swim2d.gui to info.picocli;
  opens org.swim2d.gui.render to info.picocli;
}
