package org.swim2d.optimize.replay;

import java.nio.file.Path;
import java.util.List;
import java.util.function.Function;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.io.InputPaths;
import org.swim2d.optimize.io.ParameterFile;
import org.swim2d.optimize.io.ParameterSet;

/**
 * What {@code evaluate} and {@code follow} replay, from their words {@code <character> [<experiment>]
 * <params.csv>}: the character, the experiment (the one named, else the one the file's {@code # experiment:} line
 * records if the character has it, else the default) and the parameter file, read and checked; the settings are
 * the experiment's own fluid with the fluid options over it.
 */
public record Replay(CharacterSpec character, ExperimentSpec experiment, Path file, ParameterSet params,
    EpisodeSettings settings) {
  /**
   * The replay of {@code words} ({@code <character> [<experiment>] <params.csv>}, their count checked by the
   * caller): the character read with {@code base}'s legacy switches, then the files; the settings are
   * {@code settingsOf} the experiment (its own fluid with the options over it).
   */
  public static Replay read(List<String> words, EpisodeSettings base,
      Function<ExperimentSpec, EpisodeSettings> settingsOf) {
    CharacterSpec character = CharacterLibrary.locate().load(words.get(0), base.legacy());
    String experimentName = words.size() == 3 ? words.get(1) : null;
    Path file = InputPaths.existingFile("a parameter file", words.get(words.size() - 1));
    ParameterSet params = ParameterFile.read(file, character.layout());
    if (experimentName == null) {
      experimentName = params.get("experiment").filter(n -> character.findExperiment(n).isPresent()).orElse(null);
    }
    ExperimentSpec experiment = character.experiment(experimentName);
    return new Replay(character, experiment, file, params, settingsOf.apply(experiment));
  }
}
