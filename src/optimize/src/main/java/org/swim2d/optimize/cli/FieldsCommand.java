package org.swim2d.optimize.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.InputFiles;
import org.swim2d.optimize.io.InputPaths;
import org.swim2d.optimize.run.EvaluationRecord;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code fields <eval.json|-> <key>...}: values of an evaluate --json object, read through its type
 * ({@link EvaluationRecord}), for scripts that would otherwise take JSON apart with sed.
 */
@Command(
    name = "fields",
    mixinStandardHelpOptions = true,
    versionProvider = VersionInfo.class,
    usageHelpAutoWidth = true,
    description = {
      "Print named values of an evaluate --json object.",
      "",
      "Prints the named values of an evaluate --json object (a sweep task's eval.json, or standard input with "
          + "'-') on one line, separated by spaces: numbers as the file has them, true or false, null for an "
          + "undefined statistic. Nested keys take dots: terms.speed, fluid.drag, requirements.speed.holds, "
          + "requirements.depth.atLeast.margin, objective.value, body.area (docs/formats.md, \"evaluate --json\")."
    },
    footer = {"", "Examples:",
      "  swim-optimize fields runs/example/paddle_speed1/seed1/eval.json cost mean_speed",
      "  swim-optimize evaluate tadpole params/tadpole.csv --json \\",
      "      | swim-optimize fields - final_x net_speed"})
final class FieldsCommand implements Callable<Integer> {
  private static final ObjectMapper JSON = new ObjectMapper();

  @Spec CommandSpec spec;

  @Parameters(index = "0", paramLabel = "FILE", description = "An evaluate --json file, or - for standard input.")
  String file;

  @Parameters(index = "1..*", arity = "1..*", paramLabel = "KEY", description = "The keys to print, in order.")
  List<String> keys = new ArrayList<>();

  @Mixin DebugOption debug;

  @Override
  public Integer call() {
    EvaluationRecord r;
    String where = file.equals("-") ? "standard input" : file;
    try {
      if (file.equals("-")) {
        byte[] in = System.in.readNBytes((int) EvaluationRecord.MAX_BYTES + 1); // never an endless stream whole
        if (in.length > EvaluationRecord.MAX_BYTES) {
          throw new InputException(where + ": larger than " + InputFiles.size(EvaluationRecord.MAX_BYTES)
              + ", more than an evaluate --json object can hold (not read further)");
        }
        r = EvaluationRecord.parse(new String(in, StandardCharsets.UTF_8));
      } else {
        Path p = InputPaths.existingFile("an evaluate --json file", file);
        r = EvaluationRecord.read(p);
      }
    } catch (IllegalArgumentException e) {
      throw new InputException(where + ": " + e.getMessage(), e);
    } catch (IOException e) {
      throw new InputException(e.getMessage(), e);
    }
    Map<String, Object> m = r.toMap();
    List<String> values = new ArrayList<>();
    for (String k : keys) {
      values.add(text(lookup(m, k, where)));
    }
    PrintWriter out = spec.commandLine().getOut();
    out.println(String.join(" ", values));
    out.flush();
    return 0;
  }

  /**
   * The value at dotted path {@code key}; a key that itself has dots (a band's {@code depth.atLeast}) is found by
   * trying the longest name first at each level.
   */
  static Object lookup(Map<String, Object> m, String key, String where) {
    String[] parts = key.split("\\.", -1);
    Object at = m;
    int i = 0;
    while (i < parts.length) {
      if (!(at instanceof Map<?, ?> map)) {
        throw new InputException(where + ": no key '" + key + "' ('" + String.join(".", List.of(parts).subList(0, i))
            + "' is a value)");
      }
      int j = parts.length;
      while (j > i && !map.containsKey(String.join(".", List.of(parts).subList(i, j)))) {
        j--;
      }
      if (j == i) {
        throw new InputException(where + ": no key '" + key + "' (at this level: "
            + String.join(", ", map.keySet().stream().map(Object::toString).toList()) + ")");
      }
      at = map.get(String.join(".", List.of(parts).subList(i, j)));
      i = j;
    }
    return at;
  }

  private static String text(Object v) {
    if (v == null) {
      return "null";
    }
    if (v instanceof Map<?, ?> || v instanceof List<?>) {
      try {
        return JSON.writeValueAsString(v);
      } catch (JsonProcessingException e) {
        throw new UncheckedIOException(e);
      }
    }
    return v.toString();
  }
}
