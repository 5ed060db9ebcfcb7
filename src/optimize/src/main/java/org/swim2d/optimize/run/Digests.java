package org.swim2d.optimize.run;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import org.swim2d.control.base.InputException;
import org.swim2d.search.GenerationStats;

/**
 * The SHA-256 sums that make a run folder tell damage from content: run.json and each checkpoint carry the sum of
 * their own content (a byte changed on the disk no longer matches), and the sums of the history rows a resume
 * keeps (those of the completed restarts in run.json, those of an interrupted restart up to its checkpoint in the
 * checkpoint), so a resume never continues from a file that changed after it was written: it either gives the
 * uninterrupted run's files or refuses.
 */
final class Digests {
  static final String PREFIX = "sha256:";
  /** run.json's and a state file's sum of the rest of its content. */
  static final String DIGEST = "digest";
  /** run.json's sum of the completed restarts' history rows; a state file's of its restart's rows so far. */
  static final String HISTORY_DIGEST = "historyDigest";
  /** A state file's sum of the identity of the run that wrote it ({@link RunRecord#identity()}). */
  static final String RUN_DIGEST = "runDigest";

  private Digests() {}

  static MessageDigest sha256() {
    try {
      return MessageDigest.getInstance("SHA-256");
    } catch (NoSuchAlgorithmException e) {
      throw new IllegalStateException(e);
    }
  }

  /** {@code sha256:<hex>} of {@code bytes}. */
  static String of(byte[] bytes) {
    return PREFIX + HexFormat.of().formatHex(sha256().digest(bytes));
  }

  /** {@code sha256:<hex>} of what {@code running} has seen so far (it can go on). */
  static String sofar(MessageDigest running) {
    try {
      return PREFIX + HexFormat.of().formatHex(((MessageDigest) running.clone()).digest());
    } catch (CloneNotSupportedException e) {
      throw new IllegalStateException(e);
    }
  }

  /** Adds one history row, as history.csv writes it, to a restart's running sum. */
  static void add(MessageDigest running, GenerationStats row) {
    running.update(HistoryCsv.row(row, false).getBytes(StandardCharsets.UTF_8)); // the columns of every run
  }

  /** The sum of one restart's rows, in generation order. */
  static String rows(List<GenerationStats> rowsOfOneRestart) {
    MessageDigest md = sha256();
    rowsOfOneRestart.forEach(r -> add(md, r));
    return sofar(md);
  }

  /** One sum over the completed restarts' row sums, by restart ({@code restart:sum} lines). */
  static String completed(Map<Integer, String> byRestart) {
    StringBuilder b = new StringBuilder();
    new java.util.TreeMap<>(byRestart).forEach((k, v) -> b.append(k).append(':').append(v).append('\n'));
    return of(b.toString().getBytes(StandardCharsets.UTF_8));
  }

  /**
   * Checks a file's own sum and takes it and the history sum out of {@code tree} (the rest is the record): returns
   * the history sum (null if none). A file without a sum (written before they were kept) is taken as it is.
   *
   * @throws InputException if the sum does not match: the file changed after it was written
   */
  static String verified(JsonNode tree, ObjectMapper mapper) throws JsonProcessingException {
    if (tree == null || !tree.isObject()) {
      return null;
    }
    ObjectNode o = (ObjectNode) tree;
    JsonNode digest = o.remove(DIGEST);
    if (digest != null && !(digest.isTextual() && digest.asText().equals(of(mapper.writeValueAsBytes(o))))) {
      throw new InputException("its content does not match its digest: it changed after it was written");
    }
    JsonNode history = o.remove(HISTORY_DIGEST);
    return history == null || !history.isTextual() ? null : history.asText();
  }
}
