package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.function.ToDoubleFunction;
import java.util.stream.Stream;

/**
 * All seeds of one experiment: the folder {@code <character>_<experiment>[.legacy-<switches>]/} holding one
 * {@code seed<S>/} run folder per seed.
 *
 * @param character character id
 * @param experiment experiment name ({@code default} for the default one)
 * @param legacy legacy switches, empty for none
 * @param strategy the CMA-ES engine when it is not the default ({@code commons}), else empty
 * @param runs by seed
 */
record RunGroup(String character, String experiment, String legacy, String strategy, List<SeedRun> runs) {
  public RunGroup {
    runs = runs.stream().sorted(Comparator.comparingInt(SeedRun::seed)).toList();
    if (runs.isEmpty()) {
      throw new IllegalArgumentException(character + "_" + experiment + ": no seed runs");
    }
  }

  /** A group of the default engine. */
  public RunGroup(String character, String experiment, String legacy, List<SeedRun> runs) {
    this(character, experiment, legacy, "", runs);
  }

  /**
   * Reads a group folder: from the table of the sweep it belongs to (results.csv in its parent, written by
   * {@code swim-optimize collect}), else from its seed folders' eval.json.
   */
  public static RunGroup read(Path dir) throws IOException {
    String name = dir.getFileName().toString();
    Path parent = dir.toAbsolutePath().getParent();
    if (parent != null && SweepTable.isSweep(parent)) {
      for (RunGroup g : SweepTable.read(parent)) {
        Path cell = g.runs().get(0).dir().toAbsolutePath().normalize().getParent();
        if (cell.equals(dir.toAbsolutePath().normalize())) { // the group whose seed folders are in dir
          return g;
        }
      }
      throw new IOException(dir + ": no task of the sweep in " + parent + " belongs to this group");
    }
    String strategy = "";
    int st = name.indexOf(".strategy-");
    if (st >= 0) {
      strategy = name.substring(st + ".strategy-".length());
      name = name.substring(0, st);
    }
    String legacy = "";
    int l = name.indexOf(".legacy-");
    if (l >= 0) {
      legacy = name.substring(l + ".legacy-".length());
      name = name.substring(0, l);
    }
    int u = name.lastIndexOf('_');
    if (u <= 0) {
      throw new IOException(dir + ": a group folder is named <character>_<experiment>[.legacy-<switches>]");
    }
    List<SeedRun> runs = new ArrayList<>();
    try (Stream<Path> s = Files.list(dir)) {
      for (Path p : s.filter(Files::isDirectory).filter(p -> p.getFileName().toString().matches("seed\\d+"))
          .toList()) {
        runs.add(SeedRun.read(p));
      }
    }
    return new RunGroup(name.substring(0, u), name.substring(u + 1), legacy, strategy, runs);
  }

  /** Every group under {@code root}, by name: a collected sweep's table, else every group folder. */
  public static List<RunGroup> readAll(Path root) throws IOException {
    if (SweepTable.isSweep(root)) {
      return SweepTable.read(root);
    }
    List<RunGroup> groups = new ArrayList<>();
    try (Stream<Path> s = Files.list(root)) {
      for (Path p : s.filter(Files::isDirectory).sorted().toList()) {
        groups.add(read(p));
      }
    }
    return groups;
  }

  /**
   * {@code tadpole_highIters}, {@code humanFlyRefTraj_default.legacy-reaction-torque},
   * {@code paddle_speed2.strategy-commons}.
   */
  public String key() {
    return character + "_" + experiment + (legacy.isEmpty() ? "" : ".legacy-" + legacy)
        + (strategy.isEmpty() ? "" : ".strategy-" + strategy);
  }

  /** The run with the lowest replayed cost, ties to the lower seed. */
  public SeedRun best() {
    return runs.stream().min(Comparator.comparingDouble((SeedRun r) -> r.evaluation().cost())
        .thenComparingInt(SeedRun::seed)).orElseThrow();
  }

  /** Median and range over the seeds of one number of the replay. */
  public Summary summary(ToDoubleFunction<Evaluation> what) {
    return Summary.of(runs.stream().map(r -> what.applyAsDouble(r.evaluation())).toList());
  }

  public List<Integer> seeds() {
    return runs.stream().map(SeedRun::seed).toList();
  }
}
