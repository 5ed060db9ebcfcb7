package org.swim2d.optimize.cli;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Legacy;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.io.ParameterSet;
import org.swim2d.optimize.replay.Replay;
import org.swim2d.optimize.run.FluidLine;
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
    Replay replay = Replay.read(checked, fluid.settings(), fluid::settings);
    madeElsewhere(replay).ifPresent(note -> {
      spec.commandLine().getErr().println(note);
      spec.commandLine().getErr().flush();
    });
    return replay;
  }

  /**
   * A note when the file's {@code # fluid:} or {@code # legacy:} line records a fluid, step or legacy switches
   * other than those it is replayed in (the experiment's, with the options over them): a stroke optimized in the
   * hydrodynamic model or at 60 Hz x 1 swims otherwise in another world, and nothing else would say so. Empty
   * when they agree or the file records neither (a hand-made file, the original's format).
   */
  static Optional<String> madeElsewhere(Replay replay) {
    ParameterSet p = replay.params();
    return FluidLine.parse(p.get("fluid").orElse(null), p.get("legacy").orElse(null))
        .filter(made -> !describe(made).equals(describe(replay.settings())))
        .map(made -> "note: " + replay.file() + " was optimized in " + describe(made) + "; replayed in "
            + describe(replay.settings()) + " (the experiment's, with the options given); options for what "
            + "differs replay it as made");
  }

  private static String describe(EpisodeSettings s) {
    return FluidLine.describe(s) + ", legacy " + Legacy.format(s.legacy());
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
