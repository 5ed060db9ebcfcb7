package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.launch.Optimization;
import org.swim2d.optimize.setting.Effective;
import org.swim2d.optimize.setting.Range;
import org.swim2d.optimize.setting.Setting;
import org.swim2d.optimize.sweep.SweepKey;
import org.swim2d.optimize.sweep.SweepSpec;
import org.swim2d.optimize.sweep.SweepTask;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;

/**
 * The one table of settings ({@link Setting}): each row is an option of swim-optimize (its episode rows also of
 * evaluate and follow) and a sweep key, with one default, and a value goes through the command line into the
 * settings a run uses and comes out as the same results.csv column.
 */
class SettingsTableTest {
  @TempDir Path tmp;

  private static final CharacterLibrary LIBRARY = new CharacterLibrary(Cli.root().resolve("characters"));
  /** The subject every case optimizes. */
  private static final List<String> SUBJECT = List.of("paddle", "speed1");
  /** The options that are not settings of the result: how a run executes, and picocli's own. */
  private static final Set<String> NOT_SETTINGS =
      Set.of("--threads", "--max-seconds", "--out", "--quiet", "--resume", "--debug", "--help", "--version");

  /** What a row needs beside it to be accepted alone: a rule between rows. */
  private static final Map<Setting, Map<Setting, String>> COMPANIONS = Map.of(
      Setting.BIPOP, Map.of(Setting.MAX_EVALUATIONS, "100"),
      Setting.STAGNATION_TOLERANCE, Map.of(Setting.STAGNATION, "5"));

  @Test
  void everyRowIsAnOptionAndASweepKeyAndEveryOtherOptionIsNoSetting() {
    CommandLine cl = SwimOptimize.commandLine(System.out, System.err);
    CommandSpec optimize = cl.getCommandSpec();
    for (Setting s : Setting.values()) {
      OptionSpec o = optimize.findOption(s.option());
      assertNotNull(o, s.option());
      String help = String.join(" ", o.description());
      assertTrue(help.endsWith("(default: " + s.byDefault() + ")."), help);
      SweepKey k = SweepKey.of(s.key());
      assertNotNull(k, s.key());
      assertEquals(s, k.setting());
      assertEquals(s.option(), k.option());
      for (String replay : List.of("evaluate", "follow")) {
        OptionSpec r = cl.getSubcommands().get(replay).getCommandSpec().findOption(s.option());
        if (s.group() == Setting.Group.EPISODE) {
          assertNotNull(r, replay + " " + s.option());
        } else {
          assertNull(r, replay + " takes no search setting, had " + s.option());
        }
      }
    }
    for (OptionSpec o : optimize.options()) {
      String name = o.longestName();
      assertTrue(NOT_SETTINGS.contains(name)
          || java.util.Arrays.stream(Setting.values()).anyMatch(s -> s.option().equals(name)),
          name + " is an option of swim-optimize but no row of the table");
    }
    assertEquals(Setting.values().length + 1, SweepKey.values().size(), "the subject and one key per row");
    assertEquals(SweepKey.SEED, SweepKey.values().get(SweepKey.values().size() - 1), "the seed varies fastest");
  }

  @Test
  void theCommandLineAndASweepDefaultEveryRowAlike() {
    Effective planned = effective(plan(List.of()));
    for (Setting s : Setting.values()) {
      // one grid sets the row (and what it needs), another leaves it out: its column is then the default
      SweepSpec spec = spec("{\"name\": \"d\", \"grids\": [{\"subject\": \"paddle speed1\", " + grid(s) + "}, "
          + "{" + companionsOnly(s) + "\"subject\": \"paddle speed1\"}]}");
      SweepTask unset = spec.tasks().get(1);
      assertEquals(s.read(planned), unset.columns().get(s.key()),
          s.key() + ": the default of results.csv is the command line's");
    }
    assertEquals(Numbers.format(1.1), Setting.DENSITY.read(planned), "water, the paddle has no fluid of its own");
    assertEquals("1", Setting.SEED.read(planned));
    assertEquals("hansen", Setting.STRATEGY.read(planned));
  }

  @Test
  void eachRowGoesFromTheCommandLineIntoTheSettingsAndOutAsItsColumn() {
    for (Setting s : Setting.values()) {
      List<String> args = new ArrayList<>();
      COMPANIONS.getOrDefault(s, Map.of()).forEach((c, v) -> args.addAll(c.arguments(v)));
      args.addAll(s.arguments(s.example()));
      Effective e = effective(plan(args));
      assertEquals(s.example(), s.read(e), s.option() + " " + s.example() + " as the run uses it");
      assertTrue(!s.read(effective(plan(List.of()))).equals(s.example()), s.key() + ": the example is no default");

      SweepTask t = spec("{\"name\": \"r\", \"grid\": {\"subject\": \"paddle speed1\", " + grid(s) + "}}")
          .tasks().get(0);
      assertEquals(s.example(), t.columns().get(s.key()), s.key() + " in results.csv");
      List<String> optimize = t.optimizeArguments();
      assertTrue(String.join(" ", optimize).contains(String.join(" ", s.arguments(s.example()))), optimize.toString());
      assertEquals(s.example(), s.read(effective(plan(optimize.subList(2, optimize.size())))),
          s.key() + ": the task's options give the same run");
    }
  }

  @Test
  void theCommandLineAndASpecRefuseTheSameBounds() {
    for (Setting s : Setting.values()) {
      Range r = s.range();
      boolean numeric = s.kind() == Setting.Kind.INT || s.kind() == Setting.Kind.LONG
          || s.kind() == Setting.Kind.NUMBER;
      if (!numeric || r.equals(Range.FINITE) || r.min() == Double.NEGATIVE_INFINITY) {
        continue;
      }
      double below = r.minOpen() ? r.min() : r.min() - 1;
      String bad = Numbers.format(below);
      List<String> args = new ArrayList<>(SUBJECT);
      COMPANIONS.getOrDefault(s, Map.of()).forEach((c, v) -> args.addAll(c.arguments(v)));
      args.addAll(List.of(s.option(), bad, "--threads", "1", "--quiet", "--out", tmp.resolve(s.key()).toString()));
      Cli.Run run = Cli.run(args.toArray(new String[0]));
      assertEquals(2, run.status(), run.toString());
      assertEquals("swim-optimize: " + s.option() + " must be " + r.text() + ", was " + bad, run.err().strip(), run.toString());
      Exception e = org.junit.jupiter.api.Assertions.assertThrows(org.swim2d.control.base.InputException.class,
          () -> spec("{\"name\": \"b\", \"grid\": {\"subject\": \"paddle speed1\", \"" + s.key() + "\": " + bad
              + "}}"));
      assertTrue(e.getMessage().endsWith("$.grid." + s.key() + ": must be " + r.text() + ", was " + bad),
          e.getMessage());
    }
  }

  @Test
  void aRowsTitleAndChoicesAreMadeFromItsKeyAndItsEnum() {
    assertEquals("Max evaluations", Setting.MAX_EVALUATIONS.title());
    assertEquals("Stop cost", Setting.STOP_COST.title());
    assertEquals("IPOP", Setting.IPOP.title(), "a flag's label");
    assertEquals(List.of("hansen", "commons"), Setting.STRATEGY.choices(), "the enum's constants the option reads");
    assertEquals(List.of(), Setting.LEGACY.choices(), "a list of words is no choice");
    for (Setting s : Setting.values()) {
      for (String w : s.choices()) {
        assertEquals(w, s.read(effective(plan(s.arguments(w)))), s.option() + " " + w);
      }
    }
  }

  @Test
  void theDocsNameEveryRowAsOptionAndAsSweepKey() throws java.io.IOException {
    String optimizer = java.nio.file.Files.readString(Cli.root().resolve("docs/optimizer.md"));
    String authoring = java.nio.file.Files.readString(Cli.root().resolve("docs/authoring.md"));
    String sweepKeys = authoring.substring(authoring.indexOf("## Sweep spec"));
    for (Setting s : Setting.values()) {
      assertTrue(optimizer.contains("`" + s.option()) || optimizer.contains(" " + s.option() + " "),
          "docs/optimizer.md's table of options lacks " + s.option());
      assertTrue(sweepKeys.contains("`" + s.key() + "`"), "docs/authoring.md's sweep spec lacks " + s.key());
    }
  }

  private SweepSpec spec(String json) {
    return SweepSpec.parse(tmp.resolve("s.json"), json.getBytes(StandardCharsets.UTF_8), LIBRARY,
        SweepCommand.planCheck());
  }

  /** The grid entries of a row's example and its companions. */
  private static String grid(Setting s) {
    return companionsOnly(s) + "\"" + s.key() + "\": " + json(s, s.example());
  }

  private static String companionsOnly(Setting s) {
    StringBuilder b = new StringBuilder();
    COMPANIONS.getOrDefault(s, Map.of()).forEach((c, v) -> b.append("\"").append(c.key()).append("\": ")
        .append(json(c, v)).append(", "));
    return b.toString();
  }

  private static String json(Setting s, String canonical) {
    return s.kind() == Setting.Kind.WORD ? "\"" + canonical + "\"" : canonical;
  }

  /** The optimize command's plan of the subject with {@code options}; nothing runs or is written. */
  private static Optimization.Job plan(List<String> options) {
    List<String> args = new ArrayList<>(SUBJECT);
    args.addAll(options);
    args.addAll(List.of("--threads", "1", "--quiet"));
    CommandLine cl = SwimOptimize.commandLine(System.out, System.err);
    cl.parseArgs(args.toArray(new String[0]));
    return Optimization.plan(((SwimOptimize) cl.getCommand()).request()).jobs().get(0);
  }

  private static Effective effective(Optimization.Job job) {
    return new Effective(job.search(), job.episode(), job.character().layout().size());
  }
}
