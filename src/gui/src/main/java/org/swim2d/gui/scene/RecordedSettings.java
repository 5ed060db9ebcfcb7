package org.swim2d.gui.scene;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Optional;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.optimize.run.FluidLine;
import org.swim2d.optimize.run.RunOptions;

/**
 * The fluid, step rate and legacy switches a parameter file was optimized with, so the window replays it as it
 * was evaluated: from the run folder's {@code run.json} ({@code subject.options}) beside a {@code params.csv},
 * else from the file's {@code # fluid:} and {@code # legacy:} comment lines. Empty when the file records neither
 * (the original's format, hand-made files).
 */
final class RecordedSettings {
  private RecordedSettings() {}

  public static Optional<EpisodeSettings> of(Path params) {
    try {
      Path json = params.resolveSibling("run.json");
      if (params.getFileName().toString().equals("params.csv") && Files.isRegularFile(json)) {
        Optional<EpisodeSettings> fromRun = fromRunJson(json);
        if (fromRun.isPresent()) {
          return fromRun;
        }
      }
      return fromComments(SceneLoader.metadata(params));
    } catch (RuntimeException | IOException e) {
      return Optional.empty(); // unreadable records: replay with the window's settings
    }
  }

  @SuppressWarnings("unchecked")
  private static Optional<EpisodeSettings> fromRunJson(Path json) throws IOException {
    Map<String, Object> run = new ObjectMapper().readValue(json.toFile(), Map.class);
    Object subject = run.get("subject");
    if (!(subject instanceof Map<?, ?> m) || !(m.get("options") instanceof Map<?, ?> options)) {
      return Optional.empty();
    }
    try {
      return Optional.of(RunOptions.episode((Map<String, Object>) options));
    } catch (IllegalArgumentException | ClassCastException e) {
      return Optional.empty(); // not a fluid record: try the comment lines
    }
  }

  private static Optional<EpisodeSettings> fromComments(Map<String, String> meta) {
    return FluidLine.parse(meta.get("fluid"), meta.get("legacy"));
  }
}
