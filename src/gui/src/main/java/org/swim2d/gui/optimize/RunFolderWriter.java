package org.swim2d.gui.optimize;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.Legacy;
import org.swim2d.control.spec.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.run.RunDirectory;
import org.swim2d.optimize.run.RunInfo;
import org.swim2d.optimize.run.RunSubject;
import org.swim2d.optimize.run.RunTimes;
import org.swim2d.optimize.search.GenerationStats;
import org.swim2d.optimize.search.SearchResult;
import org.swim2d.optimize.search.SearchSettings;
import org.swim2d.physics.FluidParams;

/**
 * Writes a run folder the way {@code swim-optimize} does (params.csv with the same comment lines, history.csv,
 * run.json with the same subject options, convergence.png), through the optimize module's {@link RunDirectory}.
 * The command line's own writer is package-private, so its few lines of content are mirrored here; the
 * {@code RunFolderWriterTest} compares the two folders' params.csv and run.json subjects.
 */
public final class RunFolderWriter {
  private final CharacterSpec character;
  private final ExperimentSpec experiment;
  private final EpisodeSettings episode;
  private final SearchSettings search;
  private final String characterFile;

  public RunFolderWriter(CharacterSpec character, ExperimentSpec experiment, EpisodeSettings episode,
      SearchSettings search, CharacterLibrary library) {
    this.character = character;
    this.experiment = experiment;
    this.episode = episode;
    this.search = search;
    Path inLibrary = library.folder().resolve(character.id() + ".json").toAbsolutePath().normalize();
    Path source = character.source().toAbsolutePath().normalize();
    this.characterFile = source.equals(inLibrary) ? character.id() : source.toString();
  }

  /** Writes (or rewrites, as a checkpoint) the folder; returns the best vector's evaluation, or null. */
  public EpisodeResult write(RunDirectory dir, SearchResult result, List<GenerationStats> rows, RunTimes times,
      boolean plot) {
    Evaluator evaluator = new Evaluator(character, experiment, episode);
    EpisodeResult best = null;
    Map<String, Double> terms = Map.of();
    if (result.best().isPresent()) {
      double[] x = result.bestVector();
      best = evaluator.evaluate(x);
      terms = new LinkedHashMap<>();
      terms.put("speed", best.terms().speed());
      terms.put("displacement", best.terms().displacement());
      terms.put("energy", best.terms().energy());
      terms.put("orientation", best.terms().orientation());
      terms.put("depth", best.terms().depth());
      dir.writeParams(character.layout(), x, metadata(result.bestCost()));
    }
    dir.writeHistory(rows);
    dir.writeRunInfo(RunInfo.of(subject(), search, result, terms, times));
    if (plot) {
      dir.writePlot(rows, character.id() + " " + experiment.name() + ", seed " + search.seed());
    }
    return best;
  }

  /** run.json's subject, as the command line records it. */
  public RunSubject subject() {
    return new RunSubject(character.id(), characterFile, character.contentHash(),
        experiment.isDefault() ? null : experiment.name(), character.layout().size(), options());
  }

  /** params.csv's comment lines: character, experiment, cost, seed, legacy, fluid. */
  Map<String, String> metadata(double cost) {
    Map<String, String> m = ParameterFile.metadata(character.id(), experiment.name(), cost);
    m.put("seed", Long.toString(search.seed()));
    m.put("legacy", Legacy.format(episode.legacy()));
    m.put("fluid", describe(episode));
    return m;
  }

  private Map<String, Object> options() {
    Map<String, Object> m = new LinkedHashMap<>();
    FluidParams f = episode.fluid();
    Map<String, Object> fluid = new LinkedHashMap<>();
    fluid.put("density", f.density());
    fluid.put("drag", f.dragCoefficient());
    fluid.put("drag_exponent", f.dragExponent());
    fluid.put("buoyancy", f.buoyancyScale());
    fluid.put("flow", f.flowVelocity());
    fluid.put("lift", f.liftCoefficient());
    fluid.put("surface", f.surfaceHeight());
    m.put("fluid", fluid);
    m.put("hz", episode.world().hz());
    m.put("legacy", episode.legacy().stream().sorted().map(Legacy::id).toList());
    Map<String, Object> x = new LinkedHashMap<>();
    x.put("seconds", experiment.seconds());
    x.put("goalSpeed", experiment.goalSpeed());
    x.put("goalDisplacement", experiment.goalDisplacement());
    Map<String, Object> w = new LinkedHashMap<>();
    w.put("speed", experiment.speedWeight());
    w.put("displacement", experiment.displacementWeight());
    w.put("energy", experiment.energyWeight());
    w.put("orientation", experiment.orientationWeight());
    w.put("depth", experiment.depthWeight());
    x.put("weights", w);
    x.put("orientationThreshold", experiment.orientationThreshold());
    x.put("depthThreshold", experiment.depthThreshold());
    x.put("settle", experiment.settleSeconds());
    x.put("fluidVariants", experiment.fluidVariants().stream()
        .map(v -> Map.of("density", v.densityScale(), "drag", v.dragScale())).toList());
    m.put("experiment", x);
    return m;
  }

  static String describe(EpisodeSettings s) {
    FluidParams f = s.fluid();
    return "density " + format(f.density()) + ", drag " + format(f.dragCoefficient()) + ", p "
        + format(f.dragExponent()) + ", C_b " + format(f.buoyancyScale()) + ", flow " + format(f.flowVelocity())
        + ", lift " + format(f.liftCoefficient()) + ", " + format(s.world().hz()) + " Hz";
  }

  private static String format(double v) {
    if (v == Math.rint(v) && Math.abs(v) < 1e15) {
      return Long.toString((long) v);
    }
    return String.format(Locale.ROOT, "%s", Double.toString(v));
  }
}
