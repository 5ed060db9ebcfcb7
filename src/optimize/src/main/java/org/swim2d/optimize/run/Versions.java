package org.swim2d.optimize.run;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Properties;
import java.util.TreeMap;

/**
 * Versions that decide a run's numbers, for run.json: this project's, the libraries' (from a resource Maven
 * fills in at build time, so it works in tests and in the shaded jar alike) and the JVM's.
 */
public final class Versions {
  private static final String RESOURCE = "/org/swim2d/optimize/versions.properties";

  private Versions() {}

  /** Name to version, e.g. {@code swim2d=0.1.0-SNAPSHOT, commons-math3=3.6.1, java=17.0.15+6-...}. */
  public static Map<String, String> all() {
    return ALL;
  }

  /** Read once: run.json's progress is rewritten every second while a run goes. */
  private static final Map<String, String> ALL = read();

  private static Map<String, String> read() {
    Properties p = new Properties();
    try (InputStream in = Versions.class.getResourceAsStream(RESOURCE)) {
      if (in == null) {
        throw new IllegalStateException(RESOURCE + " is missing from the build");
      }
      p.load(in);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
    Map<String, String> out = new LinkedHashMap<>();
    new TreeMap<>(p).forEach((k, v) -> out.put((String) k, (String) v));
    out.put("java", System.getProperty("java.runtime.version", System.getProperty("java.version")));
    out.put("java.vendor", System.getProperty("java.vendor"));
    out.put("os", System.getProperty("os.name") + " " + System.getProperty("os.arch"));
    return java.util.Collections.unmodifiableMap(out);
  }


  /** This project's version. */
  public static String project() {
    return all().get("swim2d");
  }
}
