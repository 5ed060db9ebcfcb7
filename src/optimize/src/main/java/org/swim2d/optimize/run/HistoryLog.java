package org.swim2d.optimize.run;

import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import org.swim2d.search.GenerationStats;

/**
 * history.csv while a run goes on: every row is written and flushed as its generation completes, so a running
 * job can be watched ({@code tail -f}) and a killed one keeps what it did. Restarts running at once interleave
 * their rows; {@link RunDirectory} rewrites the file in restart order at the end.
 *
 * @implNote Thread-safe.
 */
final class HistoryLog implements AutoCloseable {
  private final Path file;
  private final OutputStream out;
  private final boolean constrained;

  HistoryLog(Path file, boolean constrained) {
    this.file = file;
    this.constrained = constrained;
    try {
      this.out = Files.newOutputStream(file, StandardOpenOption.WRITE, StandardOpenOption.APPEND);
    } catch (IOException e) {
      throw new UncheckedIOException(file + ": cannot open for appending (" + e.getMessage() + ")", e);
    }
  }

  /** Appends one row, whole, in one write. */
  public synchronized void append(GenerationStats row) {
    try {
      out.write(HistoryCsv.row(row, constrained).getBytes(StandardCharsets.UTF_8));
      out.flush();
    } catch (IOException e) {
      throw new UncheckedIOException(file + ": cannot append (" + e.getMessage() + ")", e);
    }
  }

  @Override
  public synchronized void close() {
    try {
      out.close();
    } catch (IOException e) {
      throw new UncheckedIOException(file + ": cannot close (" + e.getMessage() + ")", e);
    }
  }
}
