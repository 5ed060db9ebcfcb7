package org.swim2d.optimize.launch;

import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;

/**
 * Turns the optimize command's words into character-experiment pairs.
 *
 * <p>The rule: the first word is a character; after it, a word that names a character (an ID in
 * the character library or a path to a {@code .json} file) starts a new group, unless the current character has an
 * experiment of that name; every other word is an experiment of the current character. A group without
 * experiments runs the character's default one. So {@code paddle speed1 speed2 tadpole highIters} is
 * paddle/speed1, paddle/speed2 and tadpole/highIters, and {@code paddle tadpole} is both defaults.
 */
final class Targets {
  /** One thing to optimize. */
  record Target(CharacterSpec character, ExperimentSpec experiment) {
    /** {@code tadpole} for a default experiment, else {@code tadpole_highIters}. */
    String runName() {
      return character.runName(experiment);
    }
  }

  private Targets() {}

  /** The pairs named by {@code words}, in order; duplicates are an error (they would write the same folder). */
  static List<Target> parse(CharacterLibrary library, List<String> words, Set<Legacy> legacy) {
    if (words == null || words.isEmpty()) {
      throw new InputException("name a character to optimize (valid: " + String.join(", ", library.ids())
          + "), or a command: evaluate, list, sweep, collect");
    }
    List<Target> out = new ArrayList<>();
    CharacterSpec current = null;
    List<String> experiments = new ArrayList<>();
    for (String word : words) {
      boolean experimentOfCurrent = current != null && current.findExperiment(word).isPresent();
      if (current == null || (!experimentOfCurrent && isCharacter(library, word))) {
        if (current != null) {
          add(out, current, experiments);
        }
        current = library.load(word, legacy);
        experiments = new ArrayList<>();
      } else {
        experiments.add(word);
      }
    }
    add(out, current, experiments);
    Set<String> seen = new LinkedHashSet<>();
    for (Target t : out) {
      String key = t.character().source().toAbsolutePath().normalize() + "#" + t.experiment().name();
      if (!seen.add(key)) {
        throw new InputException(t.character().id() + " " + t.experiment().name() + " is named twice");
      }
    }
    return out;
  }

  private static void add(List<Target> out, CharacterSpec character, List<String> experiments) {
    if (experiments.isEmpty()) {
      out.add(new Target(character, character.experiment(null)));
    }
    for (String e : experiments) {
      out.add(new Target(character, character.experiment(e)));
    }
  }

  /** True if {@code word} names a character file (by ID or path). */
  static boolean isCharacter(CharacterLibrary library, String word) {
    if (word.endsWith(".json") && Files.isRegularFile(Paths.get(word))) {
      return true;
    }
    return library.contains(word);
  }
}
