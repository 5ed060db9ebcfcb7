package org.swim2d.optimize.run;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import org.swim2d.control.base.Messages;
import org.swim2d.search.SearchSettings;

/**
 * Whether a run folder holds the run a task asks for: the same character (its file and the content hash of it and
 * its parts), experiment, fluid, step rate, legacy switches and experiment settings (run.json's subject), the same
 * search settings but the thread count (the engine included), and the same versions of this program and its
 * libraries (not of the JVM or the system, which change no bit). A sweep keeps a task's folder only if it does,
 * so its table never mixes runs of other settings.
 *
 * @param subject the task's subject, as the optimize command plans it now
 * @param settings the task's search settings
 * @param versions this build's versions ({@link Versions#all()})
 */
public record RunMatch(RunSubject subject, SearchSettings settings, Map<String, String> versions) {
  /** Versions that describe the machine, not the program: a job array may run on different ones. */
  private static final Set<String> MACHINE = Set.of("java", "java.vendor", "os");

  /** The first difference between {@code run} and this task, in words, or null if {@code run} is its run. */
  public String firstDifference(RunInfo run) {
    String d = difference("", subjectTree(run.subject()), subjectTree(subject));
    if (d == null) {
      d = difference("", settingsTree(run.settings()), settingsTree(settings));
    }
    if (d == null) {
      d = difference("version of ", versionsTree(run.versions()), versionsTree(versions));
    }
    return d;
  }

  private static JsonNode subjectTree(RunSubject s) {
    ObjectNode t = (ObjectNode) RunJson.tree(s);
    t.remove("characterSource"); // where the file was found: the hash says whether it is the same
    return t;
  }

  private static JsonNode settingsTree(SearchSettings s) {
    ObjectNode t = (ObjectNode) RunJson.tree(s);
    t.remove("threads"); // never changes a result
    return t;
  }

  private static JsonNode versionsTree(Map<String, String> v) {
    Map<String, String> program = new TreeMap<>(v == null ? Map.of() : v);
    program.keySet().removeAll(MACHINE);
    return RunJson.tree(program);
  }

  /** The first leaf where {@code run} and {@code task} differ, depth first in the task's order, or null. */
  private static String difference(String path, JsonNode run, JsonNode task) {
    if (run != null && task != null && run.isObject() && task.isObject()) {
      Set<String> names = new LinkedHashSet<>();
      task.fieldNames().forEachRemaining(names::add);
      run.fieldNames().forEachRemaining(names::add);
      for (String name : names) {
        String d = difference(path + name + ".", run.get(name), task.get(name));
        if (d != null) {
          return d;
        }
      }
      return null;
    }
    if (run != null && task != null && run.isArray() && task.isArray() && run.size() == task.size()) {
      for (int i = 0; i < run.size(); i++) {
        String d = difference(path + i + ".", run.get(i), task.get(i));
        if (d != null) {
          return d;
        }
      }
      return null;
    }
    if (same(run, task)) {
      return null;
    }
    String name = path.endsWith(".") ? path.substring(0, path.length() - 1) : path;
    if (name.equals("characterHash")) {
      return "the character file changed since the run (hash " + brief(run) + "... then, " + brief(task) + "... now)";
    }
    return name + " " + shown(run) + " in the run, " + shown(task) + " in the task";
  }

  private static boolean same(JsonNode a, JsonNode b) {
    boolean aNull = a == null || a.isNull();
    boolean bNull = b == null || b.isNull();
    if (aNull || bNull) {
      return aNull && bNull;
    }
    if (a.isNumber() && b.isNumber()) {
      return Double.compare(a.asDouble(), b.asDouble()) == 0; // 60 and 60.0 are one step rate
    }
    return a.equals(b);
  }

  private static String brief(JsonNode hash) {
    String h = hash == null || hash.isNull() ? "none" : hash.asText();
    return h.substring(0, Math.min(12, h.length()));
  }

  private static String shown(JsonNode n) {
    if (n == null || n.isNull()) {
      return "none";
    }
    return Messages.value(n.isTextual() ? n.asText() : n.toString());
  }
}
