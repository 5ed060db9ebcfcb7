package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * One optimizer run of an experiment: its run folder ({@code params.csv}, {@code history.csv}) with the
 * {@code eval.json} (evaluate --json of params.csv) and optional {@code trace.csv} that reproduce-paper.sh
 * writes into it.
 *
 * @param seed the run's seed, from the folder name {@code seed<S>}
 * @param dir the run folder
 * @param history convergence
 * @param evaluation the replayed best vector
 */
record SeedRun(int seed, Path dir, History history, Evaluation evaluation) {
  /** Reads {@code dir}, named {@code seed<S>}. */
  public static SeedRun read(Path dir) throws IOException {
    String name = dir.getFileName().toString();
    if (!name.matches("seed\\d+")) {
      throw new IOException(dir + ": a seed folder is named seed<S>");
    }
    return new SeedRun(Integer.parseInt(name.substring(4)), dir, History.read(dir.resolve("history.csv")),
        Evaluation.read(dir.resolve("eval.json")));
  }

  public Path params() {
    return dir.resolve("params.csv");
  }

  /** The trace of the replay, if it was written. */
  public Trace trace() throws IOException {
    Path t = dir.resolve("trace.csv");
    if (!Files.isRegularFile(t)) {
      throw new IOException(t + ": no trace");
    }
    return Trace.read(t);
  }
}
