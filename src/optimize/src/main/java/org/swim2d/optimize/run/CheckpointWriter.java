package org.swim2d.optimize.run;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicReference;

/**
 * Does a running optimization's file writing on a thread of its own, in the order it is asked for, so a
 * generation's worker never waits for the file system (on this machine's ext4 an append can stall for
 * milliseconds while the journal commits another file's flush). {@link #offer} hands over a restart's newest state
 * (a value); should the disk be slower than the generations, only each restart's newest state is written, which
 * is what {@code --resume} reads anyway. {@link #write} queues any other write (a history row, run.json's
 * progress), never skipped; a history row queued before a state is written before it, so a row may only run ahead
 * of the state, and a resume drops such rows and writes them again.
 *
 * @implNote Thread-safe. A failure to write is reported by the next {@link #offer}, {@link #write} or
 * {@link #drain}; the writes after it are skipped.
 */
final class CheckpointWriter implements AutoCloseable {
  private final RunDirectory dir;
  private final ExecutorService thread = Executors.newSingleThreadExecutor(r -> {
    Thread t = new Thread(r, "swim-checkpoint-writer");
    t.setDaemon(true);
    return t;
  });
  private final Map<Integer, AtomicReference<SavedState>> newest = new ConcurrentHashMap<>();
  private final AtomicReference<RuntimeException> failure = new AtomicReference<>();

  CheckpointWriter(RunDirectory dir) {
    this.dir = dir;
  }

  /** Schedules {@code state} to be written, replacing any older state of its restart not yet written. */
  void offer(SavedState state) {
    AtomicReference<SavedState> slot = newest.computeIfAbsent(state.state().restart(), k -> new AtomicReference<>());
    if (slot.getAndSet(state) == null) { // nothing of this restart queued yet: queue one write
      write(() -> {
        SavedState s = slot.getAndSet(null);
        if (s != null) {
          CheckpointSlots.write(dir.folder(), s);
        }
      });
    } else {
      rethrow();
    }
  }

  /** Queues a write; it runs after everything queued before it. */
  void write(Runnable io) {
    rethrow();
    thread.execute(() -> {
      if (failure.get() == null) {
        try {
          io.run();
        } catch (RuntimeException e) {
          failure.compareAndSet(null, e);
        }
      }
    });
  }

  /** Waits until everything queued so far is written. */
  void drain() {
    try {
      if (thread.isShutdown()) {
        thread.awaitTermination(Long.MAX_VALUE, java.util.concurrent.TimeUnit.NANOSECONDS);
      } else {
        thread.submit(() -> {}).get();
      }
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
