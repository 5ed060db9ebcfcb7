package org.swim2d.report;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;

/**
 * What the paper says and what the original program achieves per experiment, from docs/original.md section 13
 * (the resource {@code original.tsv}, one line per experiment key).
 */
public final class OriginalFacts {
  /**
   * One experiment's line; the numbers are text as the facts give them (a median and range, or a range).
   *
   * @param paper what the paper says
   * @param source how the original's numbers were measured ("5 runs", "shipped file", ...)
   */
  public record Entry(String key, String paper, String source, String cost, String meanSpeed, String displacement,
      String energy, String finalAngle) {}

  private final Map<String, Entry> entries;

  private OriginalFacts(Map<String, Entry> entries) {
    this.entries = entries;
  }

  /** The facts shipped with the report. */
  public static OriginalFacts load() {
    try (InputStream in = OriginalFacts.class.getResourceAsStream("original.tsv")) {
      if (in == null) {
        throw new IllegalStateException("original.tsv missing from the report jar");
      }
      return parse(new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8)));
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  static OriginalFacts parse(BufferedReader r) throws IOException {
    Map<String, Entry> m = new LinkedHashMap<>();
    String line;
    while ((line = r.readLine()) != null) {
      if (line.isBlank() || line.startsWith("#")) {
        continue;
      }
      String[] f = line.split("\t", -1);
      if (f.length != 8) {
        throw new IOException("original.tsv: expected 8 columns, got " + f.length + ": " + line);
      }
      m.put(f[0], new Entry(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7]));
    }
    return new OriginalFacts(m);
  }

  /** The entry of {@code key} ({@code tadpole_highIters}), if the facts have one. */
  public Optional<Entry> get(String key) {
    return Optional.ofNullable(entries.get(key));
  }
}
