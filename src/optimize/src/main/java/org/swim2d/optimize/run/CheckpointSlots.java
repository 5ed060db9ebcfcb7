package org.swim2d.optimize.run;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.io.JsonEOFException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.InputFiles;
import org.swim2d.control.base.Messages;
import org.swim2d.search.CmaState;
import org.swim2d.search.RestartState;

/**
 * A run folder's checkpoints, {@code state/restart-K.0.json} and {@code .1.json}: while restart K runs, its whole
 * state after its last two complete generations ({@link SavedState}), written in turn, from which {@code --resume}
 * continues; removed when the restart completes. Two slots written in place, so a write a kill cuts off leaves the
 * other slot whole, with the generation before.
 */
public final class CheckpointSlots {
  /** The format of the state files. */
  public static final String FORMAT = "swim2d-checkpoint/4";
  /**
   * The state files before the augmented Lagrangian kept its own stretch without feasible candidates: the same
   * fields, its transform state one number shorter (read as a stretch of 0 by AugmentedLagrangian#restore).
   */
  static final String FORMAT_3 = "swim2d-checkpoint/3";
  /** The state files before the search kept its infeasible streak (RestartState#infeasibleStreak): 0 then. */
  static final String FORMAT_2 = "swim2d-checkpoint/2";
  /** The state files before the search kept its best, stagnation window, transform and plan beside the engine. */
  static final String FORMAT_1 = "swim2d-checkpoint/1";
  private static final Pattern SLOT = Pattern.compile("restart-(\\d+)\\.([01])\\.json");

  /** A state file: its format and the restart's state. */
  record Checkpoint(String format, RestartState restart) {}

  /** A state file of format 1 and its restart: the engine and its counters only. */
  record Checkpoint1(String format, Restart1 restart) {
    record Restart1(int restart, long seed, int population, CmaState engine, long penalised, long undefined) {
      RestartState current() {
        return new RestartState(restart, seed, population, engine, penalised, undefined);
      }
    }
  }

  /** Checkpoints are read back by this version only: every field must be there, and nothing after the object. */
  private static final ObjectMapper STATE_JSON = new ObjectMapper()
      .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
      .enable(DeserializationFeature.FAIL_ON_MISSING_CREATOR_PROPERTIES)
      .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS);

  private CheckpointSlots() {}

  /**
   * The checkpoint of a restart after a complete generation g, into {@code state/restart-K.<g mod 2>.json}, so the
   * other slot always holds the generation before; {@link #read} takes the other one if this one does not parse.
   * No rename and no flush to the disk: a checkpoint after every generation must cost far less than the
   * generation (docs/performance.md).
   */
  public static void write(Path folder, RestartState state) {
    write(folder, new SavedState(state, null));
  }

  /** {@link #write(Path, RestartState)} with the sum of the restart's history rows up to its generation. */
  public static void write(Path folder, SavedState saved) {
    RestartState state = saved.state();
    byte[] bytes;
    try {
      ObjectNode tree = STATE_JSON.valueToTree(new Checkpoint(FORMAT, state));
      if (tree.path("restart").path("best").path("evaluation") instanceof ObjectNode e) {
        e.remove("cause"); // an incumbent has none (Evaluation#penalised): the format stays as it was
      }
      if (saved.history() != null) {
        tree.put(Digests.HISTORY_DIGEST, saved.history());
      }
      if (saved.run() != null) {
        tree.put(Digests.RUN_DIGEST, saved.run());
      }
      tree.put(Digests.DIGEST, Digests.of(STATE_JSON.writeValueAsBytes(tree)));
      bytes = STATE_JSON.writeValueAsBytes(tree);
    } catch (JsonProcessingException e) {
      throw new UncheckedIOException(e);
    }
    Path slot = slot(folder, state.restart(), (int) (state.engine().iteration() % 2));
    try {
      Files.createDirectories(slot.getParent());
      try (FileChannel channel = FileChannel.open(slot, StandardOpenOption.CREATE, StandardOpenOption.WRITE,
          StandardOpenOption.TRUNCATE_EXISTING)) {
        ByteBuffer buffer = ByteBuffer.wrap(bytes);
        while (buffer.hasRemaining()) {
          channel.write(buffer);
        }
      }
    } catch (IOException e) {
      throw new UncheckedIOException(slot + ": cannot write the checkpoint (" + e.getMessage() + ")", e);
    }
  }

  /** Removes the checkpoint of a completed restart (and the state folder once it is empty). */
  public static void delete(Path folder, int restart) {
    try {
      Files.deleteIfExists(slot(folder, restart, 0));
      Files.deleteIfExists(slot(folder, restart, 1));
      Path dir = folder.resolve(RunDirectory.STATE);
      if (Files.isDirectory(dir)) {
        try (var left = Files.list(dir)) {
          if (left.findAny().isEmpty()) {
            Files.delete(dir);
          }
        }
      }
    } catch (IOException e) {
      throw new UncheckedIOException(folder + ": cannot remove the checkpoint of restart " + restart, e);
    }
  }

  /**
   * The checkpoints of an earlier run, by restart: of each restart's two slots the later generation that reads
   * back whole. A slot a kill cut off (it ends early, or is empty) is passed over; an {@link InputException} names
   * a slot that is damaged otherwise (unless the other slot reads), or holds another restart's state or another
   * format.
   */
  public static List<RestartState> states(Path folder) {
    return states(folder, 4096);
  }

  /**
   * {@link #states(Path)} for a run of {@code dimension} parameters, whose state files are at most
   * {@link #maxBytes} long (a larger one is refused unread).
   */
  public static List<RestartState> states(Path folder, int dimension) {
    return read(folder, dimension).stream().map(SavedState::state).toList();
  }

  /** {@link #states(Path, int)} with each state's sum of its history rows (null in older files). */
  public static List<SavedState> read(Path folder, int dimension) {
    long limit = maxBytes(dimension);
    Path dir = folder.resolve(RunDirectory.STATE);
    if (!Files.isDirectory(dir)) {
      return List.of();
    }
    Map<Integer, List<Path>> slots = new TreeMap<>();
    try (var list = Files.list(dir)) {
      list.forEach(p -> {
        Matcher m = SLOT.matcher(p.getFileName().toString());
        if (m.matches()) {
          slots.computeIfAbsent(Integer.parseInt(m.group(1)), k -> new ArrayList<>()).add(p);
        }
      });
    } catch (IOException e) {
      throw new InputException(dir + ": cannot list (" + e.getMessage() + ")");
    }
    List<SavedState> states = new ArrayList<>();
    slots.forEach((restart, files) -> {
      SavedState newest = null;
      String damage = null;
      for (Path f : files.stream().sorted().toList()) {
        SavedState s;
        try {
          s = readSlot(f, restart, dimension, limit);
        } catch (JsonEOFException cutOff) {
          continue; // a write stopped half-way by a kill: the other slot has the generation before
        } catch (IOException | IllegalArgumentException | Damaged e) {
          damage = f + ": damaged checkpoint (" + ParserMessages.firstLine(e.getMessage()) + ")";
          continue;
        }
        if (s != null && (newest == null || s.state().engine().iteration() > newest.state().engine().iteration())) {
          newest = s;
        }
      }
      if (damage != null && (newest == null || files.size() == 1)) {
        // Both slots (or the only one) are gone: the restart can only run again from its seed, which gives the
        // same result (the search is deterministic), and the completed restarts are kept.
        throw new InputException(damage + ", and restart " + restart + " has no other whole checkpoint: remove "
            + dir.resolve("restart-" + restart + ".*.json") + " and --resume again to run it from its seed to the "
            + "same result (completed restarts are kept)");
      }
      if (newest != null) { // none when the only write so far was cut off: the restart starts from its seed
        states.add(newest);
      }
    });
    return states;
  }

  /** A slot whose bytes do not read back as they were written (an {@link InputException} while parsing). */
  private static final class Damaged extends Exception {
    Damaged(InputException e) {
      super(e.getMessage(), e);
    }
  }

  /**
   * One slot's checkpoint, or null for an empty file (truncated for a write a kill stopped before it began).
   *
   * @throws InputException if it is no swim2d checkpoint or holds another restart
   */
  private static SavedState readSlot(Path f, int restart, int dimension, long limit) throws IOException, Damaged {
    Checkpoint c;
    String history;
    String run;
    try {
      byte[] bytes = InputFiles.read(f, "a checkpoint of " + dimension + " parameters", limit);
      if (bytes.length == 0) {
        return null;
      }
      JsonNode tree = STATE_JSON.readTree(bytes);
      history = Digests.verified(tree, STATE_JSON); // a byte changed since it was written: damaged, like a torn one
      JsonNode runSum = tree.isObject() ? ((ObjectNode) tree).remove(Digests.RUN_DIGEST) : null;
      run = runSum == null || !runSum.isTextual() ? null : runSum.asText();
      c = checkpoint(tree);
    } catch (InputException e) {
      throw new Damaged(e);
    }
    if (c == null || c.restart() == null) {
      throw new InputException(f + ": not a swim2d checkpoint (" + (c == null || c.format() == null
          ? "no format" : "format \"" + Messages.value(c.format()) + "\"") + "; this version reads "
          + FORMAT + ", " + FORMAT_3 + ", " + FORMAT_2 + " and " + FORMAT_1 + ")");
    }
    if (c.restart().restart() != restart) {
      throw new InputException(f + ": holds restart " + c.restart().restart());
    }
    return new SavedState(c.restart(), history, run);
  }

  /**
   * The checkpoint a state file's tree holds, in this format, format 3, 2 or 1; one without a restart if it names
   * neither (null for no object at all).
   */
  private static Checkpoint checkpoint(JsonNode tree) throws IOException {
    if (tree == null || !tree.isObject()) {
      return null;
    }
    String format = tree.path("format").asText(null);
    if (FORMAT.equals(format) || FORMAT_3.equals(format) || FORMAT_2.equals(format)) {
      if (FORMAT_2.equals(format) && tree.path("restart") instanceof ObjectNode r) {
        if (!r.has("causes")) {
          r.putObject("causes"); // written before penalised evaluations were counted by cause: none counted
        }
        r.put("infeasibleStreak", 0); // written before the streak was kept (it could run unbounded then)
      }
      if (tree.path("restart").path("best").path("evaluation") instanceof ObjectNode e && !e.has("cause")) {
        e.putNull("cause");
      }
      return STATE_JSON.treeToValue(tree, Checkpoint.class);
    }
    if (FORMAT_1.equals(format)) {
      if (tree.path("restart") instanceof ObjectNode r && !r.has("undefined")) {
        r.put("undefined", 0L); // written before impossible bodies were counted apart from blow-ups: none counted
      }
      Checkpoint1 old = STATE_JSON.treeToValue(tree, Checkpoint1.class);
      return new Checkpoint(format, old.restart() == null ? null : old.restart().current());
    }
    return new Checkpoint(format, null);
  }

  private static Path slot(Path folder, int restart, int slot) {
    return folder.resolve(RunDirectory.STATE).resolve("restart-" + restart + "." + slot + ".json");
  }

  /** The most bytes a state file of a run of {@code dimension} parameters has (its full covariance and axes). */
  static long maxBytes(int dimension) {
    long n = Math.max(1, dimension);
    return InputFiles.MIB + 64 * (2 * n * n + 32 * n);
  }
}
