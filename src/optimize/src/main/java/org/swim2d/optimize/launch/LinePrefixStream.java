package org.swim2d.optimize.launch;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;

/**
 * Puts a label in front of every line written through it, so the progress lines of pairs optimized in parallel
 * say which pair they belong to: {@code [paddle_speed1] restart 0 gen 50/200 ...}. Lines are written to the target
 * whole, under its lock, so parallel pairs never interleave within a line.
 */
final class LinePrefixStream extends OutputStream {
  private final PrintStream target;
  private final byte[] prefix;
  private final java.io.ByteArrayOutputStream line = new java.io.ByteArrayOutputStream();

  LinePrefixStream(PrintStream target, String prefix) {
    this.target = target;
    this.prefix = prefix.getBytes(StandardCharsets.UTF_8);
  }

  static PrintStream wrap(PrintStream target, String prefix) {
    return new PrintStream(new LinePrefixStream(target, prefix), true, StandardCharsets.UTF_8);
  }

  @Override
  public synchronized void write(int b) throws IOException {
    line.write(b);
    if (b == '\n') {
      emit();
    }
  }

  /** Flushes the target only: a partial line waits for its end, so it is labelled once. */
  @Override
  public synchronized void flush() {
    target.flush();
  }

  @Override
  public synchronized void close() {
    if (line.size() > 0) {
      emit();
    }
  }

  private void emit() {
    synchronized (target) {
      target.write(prefix, 0, prefix.length);
      target.write(line.toByteArray(), 0, line.size());
      target.flush();
    }
    line.reset();
  }
}
