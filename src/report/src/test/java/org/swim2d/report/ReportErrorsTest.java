package org.swim2d.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

/** swim-report follows swim-optimize's error policy: one line, status 2, nothing written, no usage dump. */
class ReportErrorsTest {
  @TempDir Path dir;

  @ParameterizedTest(name = "[{index}] {0}")
  @CsvSource(delimiter = '|', value = {
    "''                                   | swim-report: name a command: best, report, corrections, morphology, goal, "
        + "human-bar, gallery, stroke-plots (see swim-report --help)",
    "--bogus                              | swim-report: Unknown option: '--bogus' (see swim-report --help)",
    "corrections                          | swim-report corrections: Missing required options: '--runs=<runs>', "
        + "'--out=<out>' (see swim-report corrections --help)",
    "corrections --runs {dir}/missing --out {out}/c.csv | swim-report: {dir}/missing: no such file or folder",
    "best {dir}/tadpole_default           | swim-report: {dir}/tadpole_default: no such file or folder",
    "best {dir}/notagroup                 | swim-report: {dir}/notagroup: a group folder is named",
    "morphology --runs {dir} --pair a --docs {out} | swim-report: a pair is FIXED:FREE (two character ids), was 'a'",
    "report --runs {dir}/missing --docs {out} | swim-report: {dir}/missing: no such file or folder",
    "goal {dir}/missing                   | swim-report: {dir}/missing: no such file or folder",
    "goal {dir} --within -1               | swim-report: --x must be finite and --within finite and >= 0",
    "goal {dir} --x five                  | swim-report goal: Invalid value for option '--x': 'five' is not a double",
    "human-bar {dir}                      | swim-report: {dir}: no <character>/params.csv in it",
    "human-bar {dir} humanFlySwim         | swim-report: {dir}/humanFlySwim/params.csv: no such file",
    "human-bar                            | swim-report human-bar: Missing required parameter: 'DIR'",
    "gallery --runs {dir}/missing --docs {out} | swim-report: {dir}/missing/results.csv: no such file (run swim-optimize "
        + "collect {dir}/missing first)",
  })
  void badInputOrOptionsAreOneLineAndStatusTwoAndWriteNothing(String command, String expected) throws Exception {
    Files.createDirectories(dir.resolve("notagroup"));
    Path out = dir.resolve("out");
    String[] args = command.isEmpty() ? new String[0]
        : command.replace("{dir}", dir.toString()).replace("{out}", out.toString()).split(" +");
    ReportCli.Run r = ReportCli.report(args);
    String err = r.err();
    assertEquals(2, r.status(), err);
    assertTrue(err.startsWith(expected.replace("{dir}", dir.toString())), err);
    assertEquals(1, err.lines().count(), err);
    assertFalse(err.contains("Exception"), err);
    assertEquals("", r.out());
    assertFalse(Files.exists(out), "nothing written");
  }

  /** A subcommand's required options do not make {@code --help} or {@code -V} bad input. */
  @ParameterizedTest(name = "[{index}] {0}")
  @ValueSource(strings = {"best", "report", "corrections", "morphology", "goal", "human-bar", "gallery",
      "stroke-plots"})
  void everyCommandHasHelpAndVersion(String command) {
    ReportCli.Run help = ReportCli.report(command, "--help");
    assertEquals(0, help.status(), help.err());
    assertTrue(help.out().startsWith("Usage: swim-report " + command), help.out());
    ReportCli.Run version = ReportCli.report(command, "-V");
    assertEquals(0, version.status(), version.err());
    assertTrue(version.out().startsWith("swim-report"), version.out());
  }
}
