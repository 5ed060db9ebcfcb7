package org.swim2d.gui.ui;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.gui.scene.CameraHint;
import org.swim2d.gui.scene.LoadedScene;
import org.swim2d.gui.scene.Scene;
import org.swim2d.gui.scene.SceneFiles;
import org.swim2d.gui.scene.SceneLoader;
import org.swim2d.gui.scene.SceneRegistry;
import org.swim2d.gui.sim.Simulation;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.WorldSettings;

/**
 * The window's state on the Swing thread: the scene list, the current scene and its {@link Simulation}, rebuilt
 * when the scene, its files on disk or the live settings ({@link LiveSettings}) change. The rest of what the
 * window does has a class of its own, reached from here: {@link Playback}, {@link Display} (camera and drawing),
 * {@link Steering}, {@link Hands}, {@link Recording} and the {@link StatusLine}. The panels and the world view
 * call these actions; nothing here draws.
 */
public final class SwimApp {
  /** Told when the scene, the pause state or the settings change, so the panels can follow. */
  public interface Listener {
    void changed();
  }

  private final SceneRegistry registry;
  private final SceneLoader loader;
  private final List<Scene> scenes = new ArrayList<>();
  private final List<Listener> listeners = new CopyOnWriteArrayList<>();
  private final StatusLine statusLine = new StatusLine();
  private final Display display = new Display(this);
  private final Playback playback = new Playback(this);
  private final Recording recording = new Recording(this);
  private final Steering steering = new Steering(this);
  private final Hands hands = new Hands(this);

  private Scene scene;
  private Simulation sim;
  private LiveSettings live = LiveSettings.DEFAULT;
  private SceneFiles files = SceneFiles.none();
  private String fileError;

  public SwimApp(SceneRegistry registry) {
    this.registry = registry;
    this.loader = new SceneLoader(registry.paths().library());
    scenes.addAll(registry.scan());
    sim = new Simulation(new LoadedScene(Scene.of("empty", "", List.of(), CameraHint.DEFAULT), List.of()),
        settings(), EpisodeSettings.defaults());
    scene = sim.scene().scene();
  }

  public void addListener(Listener l) {
    listeners.add(l);
  }

  /** Tells the listeners that something they show changed. */
  void changed() {
    listeners.forEach(Listener::changed);
  }

  public Playback playback() {
    return playback;
  }

  public Display display() {
    return display;
  }

  public Steering steering() {
    return steering;
  }

  public Hands hands() {
    return hands;
  }

  public Recording recording() {
    return recording;
  }

  public StatusLine statusLine() {
    return statusLine;
  }

  // ---- Scenes ----

  public List<Scene> scenes() {
    return List.copyOf(scenes);
  }

  public Scene scene() {
    return scene;
  }

  public Simulation simulation() {
    return sim;
  }

  public SceneRegistry registry() {
    return registry;
  }

  /** Loads {@code s} and makes it current; on bad input shows the one-line error and keeps the current scene. */
  public boolean load(Scene s) {
    SceneLoader.Outcome outcome = loader.tryLoad(s);
    if (!outcome.ok()) {
      statusLine.error(outcome.error());
      return false;
    }
    show(outcome.scene(), s);
    return true;
  }

  /** Makes an already loaded scene current (the optimizer's best-so-far). */
  public void show(LoadedScene loaded, Scene s) {
    if (!scenes.contains(s) && !s.category().isEmpty()) {
      scenes.add(s);
    }
    boolean sameScene = scene != null && scene.equals(s);
    scene = s;
    live = live.adopt(loaded);
    rebuild(loaded);
    if (!sameScene) {
      display.camera().set(s.camera());
    }
    playback.restartClock();
    changed();
  }

  /** A new simulation of {@code loaded} with the live settings, steered as before; its files watched. */
  private void rebuild(LoadedScene loaded) {
    sim = steering.steered(new Simulation(loaded, settings(), live.reference()));
    files = SceneFiles.of(loaded);
    fileError = null;
  }

  /** The next or previous scene of the list, round. */
  public boolean next(int direction) {
    if (scenes.isEmpty()) {
      return false;
    }
    int i = scenes.indexOf(scene);
    int n = scenes.size();
    int k = Math.floorMod((i < 0 ? 0 : i) + direction, n);
    return load(scenes.get(k));
  }

  /** Opens a parameter file picked by the user: its character from its comments or name, else the current one. */
  public boolean openParameters(Path file) {
    String character = "tadpole";
    String experiment = ExperimentSpec.DEFAULT;
    if (!sim.scene().parts().isEmpty()) {
      LoadedScene.Part p = sim.scene().parts().get(0);
      character = p.spec().id();
      experiment = p.experiment().name();
    }
    return load(registry.forFile(file, character, experiment));
  }

  /** Scans the folders again (new runs appear). */
  public void rescan() {
    List<Scene> extra = scenes.stream().filter(s -> s.category().equals(SceneRegistry.OPENED)).toList();
    scenes.clear();
    scenes.addAll(registry.scan());
    scenes.addAll(extra);
    changed();
  }

  /**
   * Reloads the scene if one of its files (the character file, the files it includes or is based on, the
   * parameter file) changed on disk since it was loaded: the scene rebuilds with the new file, the camera and the
   * pause state stay. A file that no longer loads leaves the last good scene running and its one-line error on
   * the screen ({@link #fileError()}) until it loads again. The window calls this twice a second; returns true if
   * something changed.
   */
  public boolean checkFiles() {
    if (!files.changed()) {
      return false;
    }
    files = files.now(); // report each change once
    SceneLoader.Outcome outcome = loader.tryLoad(scene);
    if (outcome.ok()) {
      live = live.adopt(outcome.scene());
      rebuild(outcome.scene());
      statusLine.set("reloaded " + scene.name() + " (a file changed on disk)");
      playback.restartClock();
    } else {
      fileError = outcome.error();
      statusLine.remember(fileError);
    }
    changed();
    return true;
  }

  /** The one-line error of a scene file edited into something that does not load, or null. */
  public String fileError() {
    return fileError;
  }

  /** The original's reset: re-reads the scene's files and starts again; on bad input restarts what is loaded. */
  public void reset() {
    SceneLoader.Outcome outcome = scenes.contains(scene) ? loader.tryLoad(scene) : null;
    if (outcome != null && outcome.ok()) {
      rebuild(outcome.scene());
    } else {
      if (outcome != null) {
        statusLine.error(outcome.error());
      }
      sim.reset();
    }
    playback.restartClock();
    changed();
  }

  // ---- Live settings (kept across scenes, as the original's sliders) ----

  public FluidParams fluid() {
    return live.fluid();
  }

  public void setFluid(FluidParams f) {
    live = live.withFluid(f);
    sim.setFluid(f);
    changed();
  }

  public WorldSettings world() {
    return live.world();
  }

  public void setWorld(WorldSettings w) {
    live = live.withWorld(w);
    sim.setWorldSettings(w);
    changed();
  }

  /** The legacy switches the scene runs with (the file's record, or what the user ticked). */
  public Set<Legacy> legacy() {
    return live.legacy();
  }

  /**
   * Runs the scene with these legacy switches (the original's defects, docs/architecture.md): they change how the
   * characters are built, so the episode starts again.
   */
  public void setLegacy(Set<Legacy> switches) {
    live = live.withLegacy(switches);
    sim = steering.steered(new Simulation(sim.scene(), settings(), live.reference()));
    playback.restartClock();
    changed();
  }

  /** The episode settings scenes run with: the live fluid and stepping, and the scene file's legacy switches. */
  public EpisodeSettings settings() {
    return live.episode();
  }

  /** The settings {@code swim-optimize evaluate} would use for the current scene's file. */
  public EpisodeSettings reference() {
    return live.reference();
  }
}
