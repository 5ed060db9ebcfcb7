package org.swim2d.optimize.run;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.InputFiles;
import org.swim2d.control.base.Messages;
import org.swim2d.optimize.io.AtomicFiles;
import org.swim2d.search.RestartResult;
import org.swim2d.search.SearchSettings;

/**
 * A run folder's {@code run.json}: its {@link RunInfo}, with the sum of its own content and of the completed
 * restarts' history rows ({@link Digests}), written when the run starts, after each completed restart and at the
 * end, and read back by {@code --resume}, collect and the reports. Older formats are read as they were written.
 */
public final class RunJson {
  private static final ObjectMapper JSON = new ObjectMapper()
      .enable(SerializationFeature.INDENT_OUTPUT)
      .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS) // text after the record: not one this version wrote
      .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES); // later versions may add fields

  private RunJson() {}

  /** run.json of {@code folder}, forced to the disk before the rename. */
  public static void write(Path folder, RunInfo info) {
    write(folder, info, true);
  }

  /**
   * run.json; {@code durable} forces it to the disk before the rename (the final record), else it is only
   * replaced atomically (the progress written while the run goes: a flush to the disk stalls every other write of
   * the file system for milliseconds, the history rows included).
   */
  public static void write(Path folder, RunInfo info, boolean durable) {
    write(folder, info, null, durable);
  }

  /**
   * run.json with the sum of its own content and {@code historyDigest}, the sum of the completed restarts'
   * history rows (null: none kept), by which a resume tells a damaged file from the run's.
   */
  public static void write(Path folder, RunInfo info, String historyDigest, boolean durable) {
    try {
      ObjectNode tree = JSON.valueToTree(info);
      if (historyDigest != null) {
        tree.put(Digests.HISTORY_DIGEST, historyDigest);
      }
      tree.put(Digests.DIGEST, Digests.of(JSON.writeValueAsBytes(tree)));
      byte[] bytes = JSON.writeValueAsBytes(tree);
      if (durable) {
        AtomicFiles.writeBytes(folder.resolve(RunDirectory.RUN_JSON), bytes);
      } else {
        AtomicFiles.replaceBytes(folder.resolve(RunDirectory.RUN_JSON), bytes);
      }
    } catch (JsonProcessingException e) {
      throw new UncheckedIOException(e);
    }
  }

  /**
   * run.json of an earlier run (this format or {@value RunInfo#FORMAT_1}); an {@link InputException} if it is
   * missing, not a run record, or a run of the separable "original" strategy that this version replaced. A run.json
   * whose settings name no strategy was written when Commons Math was the only engine: it is a Commons run.
   */
  public static RunInfo read(Path folder) {
    Path file = folder.resolve(RunDirectory.RUN_JSON);
    if (!Files.exists(file)) {
      throw new InputException(file + ": file not found (is " + folder + " a run folder?)");
    }
    try {
      JsonNode tree = JSON.readTree(InputFiles.read(file, "a run record", RunInfo.MAX_BYTES));
      JsonNode f = tree == null ? null : tree.get("format");
      String format = f == null || !f.isTextual() ? null : f.asText();
      if (!RunInfo.FORMAT.equals(format) && !RunInfo.FORMAT_1.equals(format)) {
        throw new InputException(file + ": not a swim2d run record (" + (f == null ? "it has no format"
            : "its format is " + Messages.value(f.toString())) + "; this version reads " + RunInfo.FORMAT + " and "
            + RunInfo.FORMAT_1 + ")");
      }
      try {
        Digests.verified(tree, JSON);
      } catch (InputException damaged) {
        throw new InputException(file + ": damaged: " + damaged.getMessage() + " (a run record that does not "
            + "match its sum is neither resumed nor collected: it could give another result)");
      }
      if (RunInfo.FORMAT_1.equals(format) && "ORIGINAL".equals(tree.path("settings").path("strategy").asText())) {
        throw new InputException(file + ": a run of the earlier separable 'original' strategy (a MersenneTwister "
            + "CMA-ES that the Hansen engine replaced); it cannot be continued: start a new run");
      }
      if (tree.path("settings") instanceof ObjectNode settings && !settings.has("strategy")) {
        settings.put("strategy", SearchSettings.Strategy.COMMONS.name()); // written when Commons was the only engine
      }
      return JSON.treeToValue(tree, RunInfo.class);
    } catch (IOException | IllegalArgumentException e) {
      throw new InputException(file + ": cannot read the run record (" + ParserMessages.firstLine(e.getMessage())
          + ")");
    }
  }

  /** The restarts an earlier run completed, for {@code --resume}: interrupted ones are run again. */
  public static List<RestartResult> completedRestarts(Path folder) {
    return read(folder).outcome().completedRestarts();
  }

  /**
   * The sum of the completed restarts' history rows that run.json recorded ({@link #write(Path, RunInfo, String,
   * boolean)}), or null if it has none (a record written before, or one with no restart completed).
   */
  public static String historyDigest(Path folder) {
    try {
      JsonNode tree = JSON.readTree(InputFiles.read(folder.resolve(RunDirectory.RUN_JSON), "a run record",
          RunInfo.MAX_BYTES));
      JsonNode h = tree == null ? null : tree.get(Digests.HISTORY_DIGEST);
      return h == null || !h.isTextual() ? null : h.asText();
    } catch (IOException e) {
      throw new InputException(folder.resolve(RunDirectory.RUN_JSON) + ": cannot read the run record ("
          + ParserMessages.firstLine(e.getMessage()) + ")");
    }
  }

  /** SHA-256 of run.json's bytes, to tell whether another process rewrote it. */
  public static String fileDigest(Path folder) {
    try {
      byte[] hash = java.security.MessageDigest.getInstance("SHA-256").digest(
          InputFiles.read(folder.resolve(RunDirectory.RUN_JSON), "a run record", RunInfo.MAX_BYTES));
      return java.util.HexFormat.of().formatHex(hash);
    } catch (java.security.NoSuchAlgorithmException e) {
      throw new IllegalStateException(e);
    }
  }

  /** A value as run.json writes it, as a tree (to compare a run with what it should be). */
  static JsonNode tree(Object value) {
    return JSON.valueToTree(value);
  }

  /** run.json as text, for tests and for printing. */
  static String toJson(RunInfo info) {
    try {
      return JSON.writeValueAsString(info);
    } catch (JsonProcessingException e) {
      throw new UncheckedIOException(e);
    }
  }
}
