package org.swim2d.optimize.cli;

import java.util.ArrayList;
import java.util.List;
import org.swim2d.control.base.InputException;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.replay.Replay;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;

/**
 * The words and the length every command that replays a parameter file shares (evaluate, follow, swim-gui's
 * render): {@code <character> [<experiment>] <params.csv>} and {@code --seconds}.
 */
public final class ReplayOptions {
  /** Longest episode {@code --seconds} accepts: a simulated day. */
  static final double MAX_SECONDS = 86_400;

  @Parameters(arity = "0..*", paramLabel = "<character> [<experiment>] <params.csv>", hideParamSyntax = true,
      description = "A character ID from characters/ (or a path to a .json character file), optionally one of "
          + "its experiments, and the parameter file to replay.")
  List<String> words = new ArrayList<>();

  @Option(names = "--seconds", paramLabel = "T",
      description = "Simulate T seconds, 0 < T <= 86400 (default: the experiment's episode; follow: the path's "
          + "last time limit, else 120).")
  Double seconds;

  /** The words as given (unchecked: follow --strokes takes {@code <character> [<experiment>]}). */
  public List<String> words() {
    return words;
  }

  /** {@code --seconds}, or null if it was not given. */
  public Double seconds() {
    return seconds;
  }

  /** The words, checked: a character, an optional experiment and a parameter file. */
  public List<String> replayWords(CommandSpec spec) {
    if (words.size() < 2 || words.size() > 3) {
      throw new ParameterException(spec.commandLine(), "expected <character> [<experiment>] <params.csv>, got "
          + words.size() + " word" + (words.size() == 1 ? "" : "s")
          + (words.isEmpty() ? "" : ": " + String.join(" ", words)));
    }
    return words;
  }

  /** The words checked first, then the fluid options, then the files. */
  Replay replay(CommandSpec spec, FluidOptions fluid) {
    List<String> checked = replayWords(spec);
    return Replay.read(checked, fluid.settings(), fluid::settings);
  }

  /** {@code --seconds} checked, or {@code fallback} if it was not given. */
  double seconds(double fallback) {
    if (seconds == null) {
      return fallback;
    }
    double length = FluidOptions.finite("--seconds", seconds);
    if (length <= 0 || length > MAX_SECONDS) {
      throw new InputException("--seconds must be in (0, " + Numbers.format(MAX_SECONDS) + "], was "
          + Numbers.format(length));
    }
    return length;
  }
}
