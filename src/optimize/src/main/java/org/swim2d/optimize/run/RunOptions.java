package org.swim2d.optimize.run;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.base.SetPoint;
import org.swim2d.control.spec.Disturbance;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.PathSpec;
import org.swim2d.control.spec.RandomPaths;
import org.swim2d.control.spec.RequirementSpec;
import org.swim2d.control.spec.Waypoint;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.FluidParams;
import org.swim2d.physics.FluidSetting;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;

/**
 * run.json's {@code subject.options}: the episode settings a run used (fluid, step rate, sub-steps, integration,
 * drive, legacy switches) and the experiment's own settings, written as maps in a fixed order (the same run gives the
 * same bytes) and read back for a resume and a replay; the path, disturbance and fluid maps are those
 * {@code follow --json} and {@code evaluate --json} print too.
 */
public final class RunOptions {
  private RunOptions() {}

  /** run.json's {@code subject.options}: fluid, step rate, legacy switches and the experiment's cost settings. */
  public static Map<String, Object> of(EpisodeSettings episode, ExperimentSpec e) {
    Map<String, Object> m = new LinkedHashMap<>();
    m.put("fluid", fluidMap(episode.fluid()));
    m.put("hz", episode.world().hz());
    m.put("substeps", episode.world().substeps());
    m.put("integration", episode.world().integration().key());
    m.put("drive", episode.world().drive().key());
    m.put("legacy", episode.legacy().stream().sorted().map(Legacy::id).toList());
    Map<String, Object> x = new LinkedHashMap<>();
    x.put("seconds", e.seconds());
    x.put("goalSpeed", e.goalSpeed());
    x.put("goalDisplacement", e.goalDisplacement());
    x.put("weights", e.weights().values());
    x.put("orientationThreshold", e.orientationThreshold());
    x.put("depthThreshold", e.depthThreshold());
    x.put("settle", e.settleSeconds());
    x.put("fluidVariants", e.fluidVariants().stream().map(v -> { // in this order (Map.of's order varies by JVM)
      Map<String, Object> f = new LinkedHashMap<>();
      f.put("density", v.densityScale());
      f.put("drag", v.dragScale());
      return f;
    }).toList());
    if (e.hasGoals()) { // beyond the paper: only an experiment of requirements has these keys
      Map<String, Object> rs = new LinkedHashMap<>();
      for (RequirementSpec r : e.requirements()) {
        Map<String, Object> b = new LinkedHashMap<>();
        if (r.hasAtLeast()) {
          b.put("atLeast", r.atLeast());
        }
        if (r.hasAtMost()) {
          b.put("atMost", r.atMost());
        }
        b.putAll(r.parameters());
        rs.put(r.quantity(), b);
      }
      x.put("requirements", rs);
      x.put("objective", Map.of(e.objective().sense(), e.objective().quantity()));
    }
    if (e.isManyPaths()) { // every path swum: its file (or how it was drawn), hash and limits
      x.put("paths", e.paths().stream().map(RunOptions::pathMap).toList());
    } else if (e.isCourse()) { // the path file swum, its content hash and every waypoint with its time limit
      x.put("path", pathMap(e.path()));
    }
    if (e.randomPaths() != null) {
      RandomPaths r = e.randomPaths();
      Map<String, Object> rp = new LinkedHashMap<>();
      rp.put("seed", r.seed());
      rp.put("count", r.count());
      rp.put("waypoints", List.of(r.minWaypoints(), r.maxWaypoints()));
      rp.put("ahead", List.of(r.minAhead(), r.maxAhead()));
      rp.put("depth", List.of(r.minDepth(), r.maxDepth()));
      rp.put("slope", r.slope());
      rp.put("back", r.back());
      rp.put("radius", r.radius());
      x.put("randomPaths", rp);
    }
    if (e.limits() != null) {
      Map<String, Object> w = new LinkedHashMap<>();
      w.put("speed", e.limits().speed());
      w.put("slack", e.limits().slack());
      x.put("within", w);
    }
    if (e.gains() != null) {
      Map<String, Object> g = new LinkedHashMap<>();
      g.put("lookahead", e.gains().lookahead());
      g.put("lead", e.gains().lead());
      x.put("steering", g);
    }
    if (e.disturbance() != null) {
      x.put("disturbance", disturbanceMap(e.disturbance()));
    }
    if (!e.fluid().isEmpty()) { // the keys the experiment's own fluid gives (subject.options.fluid is the effect)
      x.put("fluid", e.fluid().given());
    }
    if (!e.setPoint().equals(SetPoint.SURFACE)) {
      Map<String, Object> sp = new LinkedHashMap<>();
      sp.put("pitch", e.setPoint().pitch());
      sp.put("depth", e.setPoint().depth());
      x.put("setPoint", sp);
    }
    m.put("experiment", x);
    return m;
  }

  /**
   * A course's path as run.json records it: {@code name}, {@code file} (the path file, or how a random course was
   * drawn), {@code sha256} (the file's bytes; null for a path from no file) and {@code waypoints} with each one's
   * {@code x}, {@code depth}, {@code radius} and {@code within} (the time limit the course uses).
   */
  public static Map<String, Object> pathMap(PathSpec p) {
    Map<String, Object> m = new LinkedHashMap<>();
    m.put("name", p.name());
    m.put("file", p.source());
    m.put("sha256", p.contentHash());
    List<Map<String, Object>> ws = new ArrayList<>();
    for (Waypoint w : p.waypoints()) {
      Map<String, Object> o = new LinkedHashMap<>();
      o.put("x", w.x());
      o.put("depth", w.depth());
      o.put("radius", w.radius());
      o.put("within", w.hasLimit() ? w.within() : null);
      ws.add(o);
    }
    m.put("waypoints", ws);
    return m;
  }

  /** A disturbance as run.json and {@code follow --json} record it: {@code push} and {@code current}, or null. */
  public static Map<String, Object> disturbanceMap(Disturbance d) {
    Map<String, Object> m = new LinkedHashMap<>();
    if (d.hasPush()) {
      Map<String, Object> p = new LinkedHashMap<>();
      p.put("at", d.pushAt());
      p.put("impulse", List.of(d.pushX(), d.pushY()));
      m.put("push", p);
    } else {
      m.put("push", null);
    }
    m.put("current", d.hasCurrent() ? List.of(d.currentX(), d.currentY()) : null);
    return m;
  }

  /** The fluid as run.json and {@code evaluate --json} name its fields: {@link FluidSetting#record}. */
  public static Map<String, Object> fluidMap(FluidParams f) {
    return FluidSetting.record(f);
  }

  /**
   * The episode settings that {@link #of} recorded; IllegalArgumentException (or ClassCastException) if the
   * map does not describe them.
   */
  public static EpisodeSettings episode(Map<String, Object> options) {
    @SuppressWarnings("unchecked")
    Map<String, Object> f = (Map<String, Object>) options.get("fluid");
    if (f == null || !(options.get("hz") instanceof Number hz)) {
      throw new IllegalArgumentException("no fluid and hz");
    }
    FluidParams fluid = FluidSetting.fromRecord(f::get);
    // A run recorded before sub-steps existed ran one physics step per control step.
    int substeps = options.get("substeps") instanceof Number n ? n.intValue() : 1;
    WorldSettings world = WorldSettings.defaults().withHz(hz.doubleValue()).withSubsteps(substeps);
    // ... and, before the integration was a setting, the original's explicit drag.
    if (options.get("integration") instanceof String i) {
      world = world.withIntegration(Integration.of(i));
    }
    // ... and, before the drive's update was a setting, the drives held over the control step.
    if (options.get("drive") instanceof String d) {
      world = world.withDrive(DriveUpdate.of(d));
    }
    @SuppressWarnings("unchecked")
    List<String> legacy = (List<String>) options.get("legacy");
    return new EpisodeSettings(fluid, world, Legacy.parse(legacy == null ? "" : String.join(",", legacy)));
  }
}
