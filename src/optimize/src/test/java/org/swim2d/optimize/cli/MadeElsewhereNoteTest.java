package org.swim2d.optimize.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A parameter file replayed in another fluid or world than the one its {@code # fluid:} line records is replayed
 * as asked, with one note on stderr saying both; a file replayed as it was made, or one that records nothing, gets
 * none. The JSON on stdout is the same either way.
 */
class MadeElsewhereNoteTest {
  @TempDir Path tmp;

  private static String shipped(String name) {
    return Cli.root().resolve("params/" + name).toString();
  }

  @Test
  void aCourseStrokeMadeAt60HzIsReplayedAtTheDefaultWithANote() {
    Cli.Run r = Cli.run("evaluate", "eelCourse", shipped("eelCourse.csv"), "--json");
    assertEquals(0, r.status(), r.toString());
    assertTrue(r.err().contains("was optimized in density 1.1, drag 0.7, p 2, C_b 1, flow 0, lift 0, 60 Hz, "
        + "legacy none; replayed in density 1.1, drag 0.7, p 2, C_b 1, flow 0, lift 0, 60 Hz x 16 substeps, "
        + "implicit drag"), r.err());
    assertEquals(1, r.err().lines().filter(l -> l.startsWith("note: ")).count(), r.err());
    Cli.Run asMade = Cli.run("evaluate", "eelCourse", shipped("eelCourse.csv"), "--json", "--substeps", "1",
        "--integration", "explicit");
    assertFalse(asMade.err().contains("note: "), asMade.err());
  }

  @Test
  void thePapersFilesReplayAsMadeWithoutANote() {
    Cli.Run r = Cli.run("evaluate", "tadpole", shipped("tadpole.csv"), "--json");
    assertEquals(0, r.status(), r.toString());
    assertFalse(r.err().contains("note: "), r.err());
  }

  @Test
  void aHydrodynamicStrokeReplayedInThePapersFluidSaysSo() throws IOException {
    // The eel's course stroke as if made in the hydrodynamic model (its fluid line's model part as FluidLine
    // writes it, read back from a replay with --model hydrodynamic).
    Cli.Run hydro = Cli.run("evaluate", "eelCourse", shipped("eelCourse.csv"), "--json", "--substeps", "1",
        "--integration", "explicit", "--model", "hydrodynamic", "--seconds", "0.5");
    String note = hydro.err().lines().filter(l -> l.startsWith("note: ")).findFirst().orElseThrow();
    String made = note.substring(note.indexOf("; replayed in ") + "; replayed in ".length(), note.lastIndexOf(", legacy"));
    assertTrue(made.contains("hydrodynamic: viscosity"), note);
    Path f = tmp.resolve("eel_hydro.csv");
    Files.writeString(f, Files.readString(Path.of(shipped("eelCourse.csv")))
        .replaceFirst("(?m)^# fluid: .*$", "# fluid: " + made));
    Cli.Run paper = Cli.run("evaluate", "eelCourse", f.toString(), "--json", "--substeps", "1",
        "--integration", "explicit", "--seconds", "0.5");
    assertTrue(paper.err().contains("was optimized in " + made + ", legacy none; replayed in density 1.1, drag "
        + "0.7, p 2, C_b 1, flow 0, lift 0, 60 Hz, legacy none"), paper.err());
    Cli.Run asMade = Cli.run("evaluate", "eelCourse", f.toString(), "--json", "--substeps", "1",
        "--integration", "explicit", "--model", "hydrodynamic", "--seconds", "0.5");
    assertFalse(asMade.err().contains("note: "), asMade.err());
    assertEquals(hydro.out().replace(shipped("eelCourse.csv"), "P"), asMade.out().replace(f.toString(), "P"),
        "the note changes nothing replayed");
  }
}
