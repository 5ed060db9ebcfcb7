package org.swim2d.optimize.run;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicReference;
import org.swim2d.optimize.search.RestartState;

/**
 * Writes the restarts' checkpoints on a thread of its own, so a generation's worker never waits for the file
 * system: {@link #offer} hands over the newest state (a value) and returns. Should the disk be slower than the
 * generations, only each restart's newest state is written, which is what {@code --resume} reads anyway; the
 * history row of every generation is written by the search's thread before, so a row may only run ahead of the
 * state, and a resume drops such rows and writes them again.
 *
 * @implNote Thread-safe. A failure to write is reported by the next {@link #offer} or {@link #drain}.
 */
final class CheckpointWriter implements AutoCloseable {
  private final RunDirectory dir;
  private final ExecutorService thread = Executors.newSingleThreadExecutor(r -> {
    Thread t = new Thread(r, "swim-checkpoint-writer");
    t.setDaemon(true);
    return t;
  });
  private final Map<Integer, AtomicReference<RestartState>> newest = new ConcurrentHashMap<>();
  private final AtomicReference<RuntimeException> failure = new AtomicReference<>();

  CheckpointWriter(RunDirectory dir) {
    this.dir = dir;
  }

  /** Schedules {@code state} to be written, replacing any older state of its restart not yet written. */
  void offer(RestartState state) {
    rethrow();
    AtomicReference<RestartState> slot = newest.computeIfAbsent(state.restart(), k -> new AtomicReference<>());
    if (slot.getAndSet(state) == null) { // nothing of this restart queued yet: queue one write
      thread.execute(() -> {
        RestartState s = slot.getAndSet(null);
        if (s != null && failure.get() == null) {
          try {
            dir.writeState(s);
          } catch (RuntimeException e) {
            failure.compareAndSet(null, e);
          }
        }
      });
    }
  }

  /** Waits until every state offered so far is written. */
  void drain() {
    try {
      thread.submit(() -> {}).get();
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    } catch (ExecutionException e) {
      throw new IllegalStateException(e.getCause());
    }
    rethrow();
  }

  private void rethrow() {
    RuntimeException e = failure.get();
    if (e != null) {
      throw e;
    }
  }

  @Override
  public void close() {
    thread.shutdown();
  }
}
