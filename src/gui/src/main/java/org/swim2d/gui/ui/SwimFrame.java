package org.swim2d.gui.ui;

import java.awt.BorderLayout;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import javax.swing.JFrame;
import javax.swing.JScrollPane;
import javax.swing.ScrollPaneConstants;
import javax.swing.Timer;
import javax.swing.WindowConstants;

/**
 * The window "Swimmer App": the world view in the centre, the scrollable side panel on the right, and the frame
 * loop, a Swing timer at about 60 frames per second that advances the simulation by the real time elapsed times
 * the playback speed and repaints, and a slower one that reloads the scene when one of its files changes on disk.
 * Closing it stops a running optimization (which writes its run folder) and
 * finishes a recording first.
 */
public final class SwimFrame extends JFrame {
  private final SwimApp app;
  private final WorldView view;
  private final OptimizePanel optimize;
  private final Timer timer;
  private final Timer watcher;
  private long lastNanos;
  private double fps;
  /** Where the frame loop reads the time; a test sets its own to step the window a known amount. */
  private java.util.function.LongSupplier nanos = System::nanoTime;

  public SwimFrame(SwimApp app) {
    super("Swimmer App");
    this.app = app;
    this.view = new WorldView(app);
    this.optimize = new OptimizePanel(app);
    ControlsPanel controls = new ControlsPanel(app, optimize);
    JScrollPane side = new JScrollPane(controls, ScrollPaneConstants.VERTICAL_SCROLLBAR_AS_NEEDED,
        ScrollPaneConstants.HORIZONTAL_SCROLLBAR_NEVER);
    side.getVerticalScrollBar().setUnitIncrement(16);
    setLayout(new BorderLayout());
    add(view, BorderLayout.CENTER);
    add(side, BorderLayout.EAST);
    app.statusLine().setDialogParent(this);
    app.addListener(view::repaint);
    setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
    addWindowListener(new WindowAdapter() {
      @Override
      public void windowClosing(WindowEvent e) {
        shutdown();
      }
    });
    timer = new Timer(15, e -> frame());
    timer.setCoalesce(true);
    watcher = new Timer(500, e -> app.checkFiles()); // edit a character file in any editor: the scene follows
    watcher.setCoalesce(true);
    pack();
    java.awt.Rectangle screen = getGraphicsConfiguration().getBounds();
    setSize(Math.min(getWidth(), screen.width), Math.min(getHeight(), screen.height - 40));
    setLocationByPlatform(true);
  }

  /** Starts the frame loop. */
  public void start() {
    lastNanos = nanos.getAsLong();
    timer.start();
    watcher.start();
    view.requestFocusInWindow();
  }

  /**
   * Reads the time of every frame from {@code clock} (nanoseconds) instead of the system's: a test moves it by
   * hand and calls {@link #frame()}, so the window advances exactly as far as the clock, whatever the machine's
   * load. Call before {@link #start()}, on the event thread.
   */
  public void useClock(java.util.function.LongSupplier clock) {
    nanos = clock;
    lastNanos = clock.getAsLong();
  }

  /** One frame: the simulation advanced by the time since the last one (times the speed), then a repaint. */
  public void frame() {
    long now = nanos.getAsLong();
    double dt = (now - lastNanos) / 1e9;
    lastNanos = now;
    if (dt > 0) {
      fps = 0.9 * fps + 0.1 / dt;
    }
    app.playback().setFps(fps);
    app.playback().tick(dt);
    view.repaint();
  }

  public SwimApp app() {
    return app;
  }

  public WorldView view() {
    return view;
  }

  public OptimizePanel optimizePanel() {
    return optimize;
  }

  /** Stops the loop, a recording and an optimization (waiting until its run folder is written). */
  public void shutdown() {
    timer.stop();
    watcher.stop();
    app.recording().stop();
    var job = optimize.job();
    if (job != null && job.running()) {
      job.stop();
      try {
        job.join(120_000);
      } catch (InterruptedException ex) {
        Thread.currentThread().interrupt();
      }
    }
    dispose();
  }
}
