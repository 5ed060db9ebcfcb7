package org.swim2d.optimize.run;

import java.util.Locale;
import java.util.Map;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.search.SearchSettings;

/**
 * What a run folder records about one optimization and how it is written, shared by the command line and the
 * GUI's Optimize panel so both write the same folder: run.json's subject (character, its file and hash, the
 * experiment, the fluid, step rate and legacy switches), params.csv's comment lines, and the replay of the best
 * vector whose cost terms go into run.json.
 *
 * @param characterFile how the character was named: its ID when it is the character library's file of that ID,
 *     else a path
 */
public record RunRecord(CharacterSpec character, ExperimentSpec experiment, String characterFile,
    EpisodeSettings episode, SearchSettings search) {

  /** The ID when {@code character} is the library's file of that ID, else the file's path. */
  public static String characterFile(CharacterSpec character, CharacterLibrary library) {
    return library.isLibraryFile(character) ? character.id()
        : character.source().toAbsolutePath().normalize().toString();
  }

  /** run.json's subject. */
  public RunSubject subject() {
    return new RunSubject(character.id(), characterFile, character.contentHash(),
        experiment.isDefault() ? null : experiment.name(), character.layout().size(), RunOptions.of(episode, experiment),
        source(character));
  }

  /**
   * The sum of what makes this run the run it is: run.json's subject (character ID and file, the content hash of
   * the file and its parts, experiment, dimension, fluid, step rate, legacy switches, experiment settings; not
   * where the file was found) and its search settings but the thread count (seed, engine, budget, start...).
   * Each checkpoint carries it, so {@code --resume} refuses a state file of another run copied into the folder.
   */
  public String identity() {
    com.fasterxml.jackson.databind.node.ObjectNode subjectTree =
        (com.fasterxml.jackson.databind.node.ObjectNode) RunJson.tree(subject());
    subjectTree.remove("characterSource");
    com.fasterxml.jackson.databind.node.ObjectNode settingsTree =
        (com.fasterxml.jackson.databind.node.ObjectNode) RunJson.tree(search);
    settingsTree.remove("threads");
    String text = "subject " + subjectTree + "\nsettings " + settingsTree + "\n";
    return Digests.of(text.getBytes(java.nio.charset.StandardCharsets.UTF_8));
  }

  /**
   * The file a character was read from: its absolute path, or {@code built in:<path in the jar>} for a character
   * built into the jar.
   */
  public static String source(CharacterSpec character) {
    java.nio.file.Path file = character.source();
    return file.getFileSystem().equals(java.nio.file.FileSystems.getDefault())
        ? file.toAbsolutePath().normalize().toString() : CharacterLibrary.BUILT_IN + ":" + file;
  }

  /**
   * params.csv's comment lines for the winner {@code best}: its cost (the objective value for an experiment of
   * requirements) and, for those, whether it meets them all ({@code feasible}) and its total violation.
   */
  public Map<String, String> metadata(org.swim2d.search.RestartResult best) {
    Map<String, String> m = metadata(best.bestCost());
    if (experiment.gains() != null) { // gains the experiment fixed, no slot of the vector: the stroke's, recorded
      m.put(org.swim2d.optimize.course.RecordedGains.LOOKAHEAD, Double.toString(experiment.gains().lookahead()));
      m.put(org.swim2d.optimize.course.RecordedGains.LEAD, Double.toString(experiment.gains().lead()));
    }
    if (experiment.hasGoals()) {
      m.put("feasible", Boolean.toString(best.best().feasible()));
      m.put("violation", Double.toString(best.best().violation()));
    }
    return m;
  }

  /** params.csv's comment lines: only what is the same for identical runs. */
  public Map<String, String> metadata(double cost) {
    Map<String, String> m = ParameterFile.metadata(character.id(), experiment.name(), cost);
    m.put("seed", Long.toString(search.seed()));
    if (search.strategy() != SearchSettings.Strategy.HANSEN) { // absent for the default
      m.put("strategy", search.strategy().name().toLowerCase(Locale.ROOT));
    }
    m.put("legacy", Legacy.format(episode.legacy()));
    m.put("fluid", FluidLine.describe(episode));
    return m;
  }

  /** The weighted cost terms of eq. 9 by name, as run.json records them. */
  public static Map<String, Double> termsOf(EpisodeResult r) {
    return r.terms().named();
  }


}
