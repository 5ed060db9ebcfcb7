package org.swim2d.gui.view;

/**
 * What the window adds to a frame besides the world: title, state banners and the frame rate.
 *
 * @param title the scene's name
 * @param paused draw the pause banner
 * @param recording draw the recording mark
 * @param speed playback speed, times real time
 * @param fps frames per second drawn (0 when unknown, e.g. offline rendering)
 * @param status one line about a running optimization, or null
 * @param fileError the one-line error of a scene file that changed on disk and no longer loads (the scene shown is
 *     the last good one), or null
 */
public record Overlay(String title, boolean paused, boolean recording, double speed, double fps, String status,
    String fileError) {
  public Overlay(String title, boolean paused, boolean recording, double speed, double fps, String status) {
    this(title, paused, recording, speed, fps, status, null);
  }

  public static Overlay offline(String title) {
    return new Overlay(title, false, false, 1, 0, null, null);
  }
}
