package org.swim2d.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Hand-written sentences for the results document, kept apart from the numbers so regenerating the document
 * keeps them: a markdown file of {@code ## <key>} sections ({@code ## paddle_speed1}, {@code ## corrections}),
 * each section's text inserted under that key.
 */
final class Commentary {
  private final Map<String, String> sections;

  private Commentary(Map<String, String> sections) {
    this.sections = sections;
  }

  /** Reads {@code file}; a missing file is an empty commentary. */
  public static Commentary read(Path file) throws IOException {
    return parse(Files.isRegularFile(file) ? Files.readAllLines(file) : List.of());
  }

  static Commentary parse(List<String> lines) {
    Map<String, String> m = new LinkedHashMap<>();
    String key = null;
    StringBuilder text = new StringBuilder();
    for (String line : lines) {
      if (line.startsWith("## ")) {
        if (key != null) {
          m.put(key, text.toString().strip());
        }
        key = line.substring(3).strip();
        text.setLength(0);
      } else if (key != null) {
        text.append(line).append('\n');
      }
    }
    if (key != null) {
      m.put(key, text.toString().strip());
    }
    return new Commentary(m);
  }

  /** The text of {@code key}, or empty. */
  public String get(String key) {
    return sections.getOrDefault(key, "");
  }
}
