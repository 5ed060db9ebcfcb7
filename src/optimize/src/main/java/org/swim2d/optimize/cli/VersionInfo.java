package org.swim2d.optimize.cli;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.swim2d.optimize.run.Versions;
import picocli.CommandLine.IVersionProvider;

/** {@code --version}: this project's version and the versions that decide its numbers. */
final class VersionInfo implements IVersionProvider {
  @Override
  public String[] getVersion() {
    Map<String, String> v = Versions.all();
    List<String> lines = new ArrayList<>();
    lines.add("swim-optimize " + v.getOrDefault("swim2d", "unknown"));
    v.forEach((k, value) -> {
      if (!k.equals("swim2d")) {
        lines.add("  " + k + " " + value);
      }
    });
    return lines.toArray(new String[0]);
  }
}
