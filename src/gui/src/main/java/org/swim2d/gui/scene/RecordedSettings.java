package org.swim2d.gui.scene;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.Legacy;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.WorldSettings;

/**
 * The fluid, step rate and legacy switches a parameter file was optimized with, so the window replays it as it
 * was evaluated: from the run folder's {@code run.json} ({@code subject.options}) beside a {@code params.csv},
 * else from the file's {@code # fluid:} and {@code # legacy:} comment lines. Empty when the file records neither
 * (the original's format, hand-made files).
 */
public final class RecordedSettings {
  private static final Pattern FLUID = Pattern.compile(
      "density ([^,]+), drag ([^,]+), p ([^,]+), C_b ([^,]+), flow ([^,]+), lift ([^,]+), ([^ ]+) Hz");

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

  private static Optional<EpisodeSettings> fromRunJson(Path json) throws IOException {
    JsonNode options = new ObjectMapper().readTree(json.toFile()).path("subject").path("options");
    JsonNode f = options.path("fluid");
    if (!f.isObject() || !options.path("hz").isNumber()) {
      return Optional.empty();
    }
    FluidParams fluid = new FluidParams(f.path("density").asDouble(), f.path("drag").asDouble(),
        f.path("drag_exponent").asDouble(), f.path("buoyancy").asDouble(), f.path("flow").asDouble(),
        f.path("surface").asDouble(FluidParams.water().surfaceHeight()), f.path("lift").asDouble());
    List<String> legacy = new ArrayList<>();
    options.path("legacy").forEach(n -> legacy.add(n.asText()));
    return Optional.of(new EpisodeSettings(fluid, WorldSettings.defaults().withHz(options.path("hz").asDouble()),
        Legacy.parse(String.join(",", legacy))));
  }

  private static Optional<EpisodeSettings> fromComments(Map<String, String> meta) {
    String fluidText = meta.get("fluid");
    String legacyText = meta.get("legacy");
    if (fluidText == null && legacyText == null) {
      return Optional.empty();
    }
    FluidParams fluid = FluidParams.water();
    WorldSettings world = WorldSettings.defaults();
    if (fluidText != null) {
      Matcher m = FLUID.matcher(fluidText);
      if (!m.matches()) {
        return Optional.empty();
      }
      fluid = new FluidParams(num(m, 1), num(m, 2), num(m, 3), num(m, 4), num(m, 5), fluid.surfaceHeight(),
          num(m, 6));
      world = world.withHz(num(m, 7));
    }
    return Optional.of(new EpisodeSettings(fluid, world, Legacy.parse(legacyText)));
  }

  private static double num(Matcher m, int group) {
    return Double.parseDouble(m.group(group).strip());
  }
}
