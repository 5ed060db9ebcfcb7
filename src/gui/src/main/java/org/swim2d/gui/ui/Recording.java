package org.swim2d.gui.ui;

import java.io.IOException;
import java.nio.file.Path;
import org.swim2d.gui.record.Recorder;
import org.swim2d.gui.scene.SceneLoader;

/**
 * Recording the window's frames (PNG frames and a GIF, {@link Recorder}) while it plays; pausing stops it, as in
 * the original.
 */
public final class Recording {
  private final SwimApp app;
  private Recorder recorder;

  Recording(SwimApp app) {
    this.app = app;
  }

  public boolean active() {
    return recorder != null;
  }

  /** Starts recording PNG frames and a GIF into {@code folder} (created if missing) and resumes playback. */
  public boolean start(Path folder) {
    stop();
    try {
      String name = app.scene().name().replaceAll("\\s+\\(.*\\)$", "").strip();
      recorder = new Recorder(folder, name.isEmpty() ? "frames" : name, 2, 3);
    } catch (IOException | RuntimeException e) {
      app.statusLine().error(folder + ": cannot record there (" + SceneLoader.message(e) + ")");
      return false;
    }
    app.playback().setPaused(false);
    return true;
  }

  /** Stops recording and finishes the files; returns a one-line summary or null if none was running. */
  public String stop() {
    if (recorder == null) {
      return null;
    }
    Recorder r = recorder;
    recorder = null;
    String summary;
    try {
      int n = r.stop();
      summary = "recorded " + n + " frames and " + r.gifFile().getFileName() + " in " + r.folder();
    } catch (IOException | RuntimeException e) {
      summary = null;
      app.statusLine().error("recording failed: " + SceneLoader.message(e));
    }
    app.statusLine().set(summary);
    app.changed();
    return summary;
  }

  /** Adds the frame just stepped to, if recording; a failure stops the recording with its one-line error. */
  void capture() {
    if (recorder != null) {
      try {
        recorder.capture(app.display().frame(false));
      } catch (RuntimeException e) {
        stop();
        app.statusLine().error("recording stopped: " + SceneLoader.message(e));
      }
    }
  }
}
