package org.swim2d.control.spec;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.HexFormat;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.Function;
import org.swim2d.control.InputException;
import org.swim2d.control.Legacy;
import org.swim2d.control.ParameterLayout;

/**
 * Reads and validates a character file ({@code docs/formats.md}). Every problem is one {@link InputException}
 * line naming the file and the JSON path. Objects may carry {@code "legacy": {"<switch>": {overrides}}}: when that
 * switch is on, the overrides replace the object's fields (this is how the original's defects stay data).
 */
public final class CharacterLoader {
  private static final ObjectMapper JSON =
      new ObjectMapper().enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION);

  private static final Set<String> TOP =
      Set.of("id", "description", "include", "root", "bodies", "joints", "controllers", "experiments",
          "originalUnusedSlots", "base", "morphology");
  /** A file with a base takes its creature from it and may only name itself, describe, free the body, re-aim. */
  private static final Set<String> DERIVED = Set.of("id", "description", "base", "morphology", "experiments");
  private static final Set<String> MORPHOLOGY = Set.of("bodies", "joints", "hold");
  private static final Set<String> HOLD = Set.of("total", "by", "weight");
  private static final Set<String> BODY_SLOT = Set.of("offset", "scale", "abs", "floor", "bounds");
  private static final Set<String> PART = Set.of("description", "include", "bodies", "joints", "controllers");
  private static final Set<String> BODY =
      Set.of("name", "box", "polygon", "circle", "position", "angle", "density", "color", "legacy");
  private static final Set<String> JOINT =
      Set.of("name", "parent", "child", "anchor", "limits", "copies", "legacy");
  private static final Set<String> CONTROLLER =
      Set.of("joint", "trajectory", "motor", "params", "phase", "kp", "kd", "phaseShift", "meanShift",
          "reaction", "passive", "feedback", "deep", "legacy");
  /** A deep gait: a trajectory controller of the same joint (no joint, motor or deep gait of its own) + depths. */
  private static final Set<String> DEEP =
      Set.of("trajectory", "params", "phase", "kp", "kd", "phaseShift", "feedback", "depths");
  private static final Set<String> FEEDBACK = Set.of("angle", "rate", "depth");
  private static final Set<String> BASIS = Set.of("type", "terms", "degree", "maxTorque", "map");
  private static final Set<String> MAPPING = Set.of("fixed", "scale", "offset", "abs", "floor");
  private static final Set<String> EXPERIMENT =
      Set.of("name", "description", "seconds", "goalSpeed", "goalDisplacement", "weights",
          "orientationThreshold", "iterations", "stopCost", "printEvery", "population", "sigma",
          "initialValue", "depthThreshold", "settle", "fluidVariants", "legacy");
  private static final Set<String> WEIGHTS = Set.of("speed", "displacement", "energy", "orientation", "depth");
  private static final Set<String> FLUID_VARIANT = Set.of("density", "drag", "weights");

  private final Set<Legacy> legacy;

  private CharacterLoader(Set<Legacy> legacy) {
    this.legacy = Set.copyOf(legacy);
  }

  /**
   * Loads {@code file} (and the parts it includes) with every correction on; {@link CharacterSpec#forLegacy}
   * gives the same character with legacy switches applied.
   */
  public static CharacterSpec load(Path file) {
    return load(file, Set.of());
  }

  /** Loads {@code file} with the given legacy switches applied. */
  public static CharacterSpec load(Path file, Set<Legacy> legacy) {
    return read(file, missing -> Optional.empty()).resolve(legacy);
  }

  /**
   * Loads {@code file} with the given legacy switches applied; an included file that does not exist is asked of
   * {@code missingInclude} (given the path it was looked for at) before it is an error.
   */
  public static CharacterSpec load(Path file, Set<Legacy> legacy, Function<Path, Optional<Path>> missingInclude) {
    return read(file, missingInclude).resolve(legacy);
  }

  private static Source read(Path file, Function<Path, Optional<Path>> missingInclude) {
    MessageDigest digest = sha256();
    List<Path> paths = new ArrayList<>();
    List<JsonNodes> tops = new ArrayList<>();
    JsonNodes top = parse(file, digest, paths).requireObject(TOP);
    tops.add(top);
    Path current = file;
    Set<Path> chain = new HashSet<>();
    chain.add(file.toAbsolutePath().normalize());
    while (top.has("base")) { // the creature comes from the base file (and its base ...)
      top.requireObject(DERIVED);
      JsonNodes b = top.get("base");
      if (!b.node().isTextual()) {
        throw b.error("must be a character file name relative to this file");
      }
      Path beside = current.resolveSibling(b.node().asText());
      // Like an include, a base missing beside the file is looked up in the later folders (the built-in ones).
      Path baseFile = Files.isRegularFile(beside) ? beside : missingInclude.apply(beside).orElse(null);
      if (baseFile == null) {
        throw b.error("base file " + beside + " does not exist");
      }
      if (!chain.add(baseFile.toAbsolutePath().normalize())) {
        throw b.error("is based on itself (cycle through " + baseFile.getFileName() + ")");
      }
      top = parse(baseFile, digest, paths).requireObject(TOP);
      tops.add(top);
      current = baseFile;
    }
    List<JsonNodes> files = new ArrayList<>();
    collectFiles(current, top, files, digest, new HashSet<>(), missingInclude, paths);
    return new Source(file, tops, files, HexFormat.of().formatHex(digest.digest()), paths);
  }

  /**
   * The parsed files of one character (includes first, the top file last), resolvable for any set of legacy
   * switches; resolutions are cached, so episodes can ask for their variant cheaply.
   */
  static final class Source {
    private final Path file;
    /** The file itself, then its base, the base's base ...: the first that has a field gives it. */
    private final List<JsonNodes> tops;
    private final List<JsonNodes> files;
    private final String hash;
    private final List<Path> paths;
    private final Map<Set<Legacy>, CharacterSpec> cache = new java.util.concurrent.ConcurrentHashMap<>();

    Source(Path file, List<JsonNodes> tops, List<JsonNodes> files, String hash, List<Path> paths) {
      this.file = file;
      this.tops = List.copyOf(tops);
      this.files = files;
      this.hash = hash;
      this.paths = List.copyOf(paths);
    }

    /** The field from the file or the nearest base that has it, or null. */
    JsonNodes field(String key) {
      for (JsonNodes t : tops) {
        if (t.has(key)) {
          return t.get(key);
        }
      }
      return null;
    }

    CharacterSpec resolve(Set<Legacy> legacy) {
      return cache.computeIfAbsent(Set.copyOf(legacy), l -> new CharacterLoader(l).build(this));
    }
  }

  /** Collected parts of one character and everything it includes, in build order (includes first). */
  private static final class Parts {
    final List<BodySpec> bodies = new ArrayList<>();
    final List<JsonNodes> bodyNodes = new ArrayList<>();
    final List<JointSpec> joints = new ArrayList<>();
    final List<JsonNodes> jointNodes = new ArrayList<>();
    final List<ControllerSpec> controllers = new ArrayList<>();
    final List<JsonNodes> controllerNodes = new ArrayList<>();
  }

  private CharacterSpec build(Source src) {
    Parts parts = new Parts();
    for (JsonNodes f : src.files) {
      collect(f, parts);
    }
    JsonNodes top = src.tops.get(0);
    JsonNodes base = src.tops.get(src.tops.size() - 1);
    String id = top.text("id");
    String root = base.text("root");
    validate(parts);
    if (parts.bodies.stream().noneMatch(b -> b.name().equals(root))) {
      throw base.get("root").error("unknown body '" + root + "'");
    }
    List<Integer> unused = new ArrayList<>();
    if (base.has("originalUnusedSlots")) {
      for (JsonNodes n : base.get("originalUnusedSlots").elements()) {
        unused.add((int) n.asDouble());
      }
    }
    JsonNodes morphologyNode = src.field("morphology");
    Morphology morphology = morphologyNode == null ? Morphology.NONE : morphology(morphologyNode, parts, root);
    ParameterLayout layout = layout(parts, unused, morphology, morphologyNode);
    List<ExperimentSpec> experiments = new ArrayList<>();
    Set<String> names = new HashSet<>();
    JsonNodes experimentsNode = src.field("experiments");
    if (experimentsNode == null) {
      experimentsNode = base.get("experiments"); // throws: missing field
    }
    for (JsonNodes e : experimentsNode.elements()) {
      ExperimentSpec x = experiment(overridden(e, EXPERIMENT));
      if (!names.add(x.name())) {
        throw e.error("duplicate experiment name '" + x.name() + "'");
      }
      experiments.add(x);
    }
    if (!names.contains(ExperimentSpec.DEFAULT)) {
      throw experimentsNode.error("needs one experiment named 'default'");
    }
    JsonNodes description = src.field("description");
    return new CharacterSpec(id, description == null ? "" : description.node().asText(),
        src.file, src.hash, src.paths, root, parts.bodies, parts.joints, parts.controllers, layout, morphology,
        experiments, legacy, src::resolve);
  }

  private static JsonNodes parse(Path file, MessageDigest digest, List<Path> paths) {
    String name = file.getFileName().toString();
    paths.add(file);
    byte[] bytes;
    try {
      bytes = Files.readAllBytes(file);
    } catch (NoSuchFileException e) {
      throw new InputException(file + ": no such file");
    } catch (IOException e) {
      throw new InputException(file + ": cannot read (" + e.getMessage() + ")");
    }
    digest.update(bytes);
    try {
      return new JsonNodes(name, "", JSON.readTree(bytes));
    } catch (JsonProcessingException e) {
      JsonLocation loc = e.getLocation();
      String where = loc == null ? "" : ":" + loc.getLineNr() + ":" + loc.getColumnNr();
      throw new InputException(name + where + ": invalid JSON (" + e.getOriginalMessage() + ")");
    } catch (IOException e) {
      throw new InputException(name + ": cannot read (" + e.getMessage() + ")");
    }
  }

  /** Every file in build order: each file's includes (recursively) before the file itself. */
  private static void collectFiles(Path file, JsonNodes node, List<JsonNodes> out, MessageDigest digest,
      Set<Path> visiting, Function<Path, Optional<Path>> missingInclude, List<Path> paths) {
    Path real = file.toAbsolutePath().normalize();
    if (!visiting.add(real)) {
      throw node.error("includes itself (cycle through " + file.getFileName() + ")");
    }
    if (node.has("include")) {
      for (JsonNodes inc : node.get("include").elements()) {
        if (!inc.node().isTextual()) {
          throw inc.error("must be a file name relative to this file");
        }
        Path beside = file.resolveSibling(inc.node().asText());
        Path partFile = Files.isRegularFile(beside) ? beside : missingInclude.apply(beside).orElse(null);
        if (partFile == null) {
          throw inc.error("included file " + beside + " does not exist");
        }
        JsonNodes part = parse(partFile, digest, paths).requireObject(PART);
        collectFiles(partFile, part, out, digest, visiting, missingInclude, paths);
      }
    }
    out.add(node);
    visiting.remove(real);
  }

  private void collect(JsonNodes node, Parts parts) {
    if (node.has("bodies")) {
      for (JsonNodes b : node.get("bodies").elements()) {
        JsonNodes o = overridden(b, BODY);
        parts.bodies.add(body(o));
        parts.bodyNodes.add(o);
      }
    }
    if (node.has("joints")) {
      for (JsonNodes j : node.get("joints").elements()) {
        JsonNodes o = overridden(j, JOINT);
        parts.joints.add(joint(o));
        parts.jointNodes.add(o);
      }
    }
    if (node.has("controllers")) {
      for (JsonNodes c : node.get("controllers").elements()) {
        JsonNodes o = overridden(c, CONTROLLER);
        parts.controllers.add(controller(o));
        parts.controllerNodes.add(o);
      }
    }
  }

  /** The object with the overrides of every active legacy switch applied, and its "legacy" field removed. */
  private JsonNodes overridden(JsonNodes n, Set<String> allowed) {
    n.requireObject(allowed);
    if (!n.has("legacy")) {
      return n;
    }
    JsonNodes overrides = n.get("legacy");
    if (!overrides.node().isObject()) {
      throw overrides.error("must be an object of switch name -> field overrides");
    }
    ObjectNode copy = ((ObjectNode) n.node()).deepCopy();
    copy.remove("legacy");
    for (Iterator<Map.Entry<String, JsonNode>> it = overrides.node().fields(); it.hasNext(); ) {
      Map.Entry<String, JsonNode> e = it.next();
      Legacy sw;
      try {
        sw = Legacy.byId(e.getKey());
      } catch (InputException ex) {
        throw new JsonNodes(n.file(), overrides.childPath(e.getKey()), null).error(ex.getMessage());
      }
      JsonNodes o = new JsonNodes(n.file(), overrides.childPath(e.getKey()), e.getValue());
      Set<String> fields = new HashSet<>(allowed);
      fields.remove("legacy");
      o.requireObject(fields);
      if (legacy.contains(sw)) {
        copy.setAll((ObjectNode) e.getValue());
      }
    }
    return new JsonNodes(n.file(), n.path(), copy);
  }

  private static BodySpec body(JsonNodes b) {
    String name = b.text("name");
    int kinds = (b.has("box") ? 1 : 0) + (b.has("polygon") ? 1 : 0) + (b.has("circle") ? 1 : 0);
    if (kinds != 1) {
      throw b.error("needs exactly one shape: box, polygon or circle");
    }
    ShapeSpec shape;
    if (b.has("box")) {
      JsonNodes box = b.get("box");
      Point size = box.point();
      if (!(size.x() > 0 && size.y() > 0)) {
        throw box.error("width and height must be > 0, were " + size.x() + ", " + size.y());
      }
      shape = new ShapeSpec.Box(size.x(), size.y());
    } else if (b.has("circle")) {
      shape = new ShapeSpec.Circle(b.positive("circle"));
    } else {
      shape = polygon(b.get("polygon"));
    }
    double density = b.positive("density");
    String color = b.text("color", null);
    if (color != null && !color.matches("#[0-9a-fA-F]{6}")) {
      throw b.get("color").error("must be #rrggbb, was " + color);
    }
    Point pos = b.has("position") ? b.get("position").point() : Point.ORIGIN;
    return new BodySpec(name, shape, pos, b.number("angle", 0), density, color);
  }

  /** A convex polygon with 3 to 8 vertices; clockwise input is reversed to counter-clockwise. */
  private static ShapeSpec.Polygon polygon(JsonNodes p) {
    List<Point> v = new ArrayList<>();
    for (JsonNodes e : p.elements()) {
      v.add(e.point());
    }
    if (v.size() < 3 || v.size() > ShapeSpec.MAX_VERTICES) {
      throw p.error("needs 3 to " + ShapeSpec.MAX_VERTICES + " vertices, has " + v.size());
    }
    ShapeSpec.Polygon poly = new ShapeSpec.Polygon(v);
    if (poly.area() < 0) {
      v = new ArrayList<>(v);
      java.util.Collections.reverse(v);
      poly = new ShapeSpec.Polygon(v);
    }
    int bad = poly.notConvexAt();
    if (bad >= 0) {
      throw p.error("is not strictly convex (at vertex " + bad + ")");
    }
    return poly;
  }

  private static JointSpec joint(JsonNodes j) {
    Double lower = null;
    Double upper = null;
    if (j.has("limits")) {
      JsonNodes l = j.get("limits");
      Point lim = l.point();
      if (lim.x() > lim.y()) {
        throw l.error("lower limit must be <= upper, were " + lim.x() + ", " + lim.y());
      }
      lower = lim.x();
      upper = lim.y();
    }
    int copies = j.integer("copies", 1, 1);
    if (copies > 2) {
      throw j.get("copies").error("must be 1 or 2, was " + copies);
    }
    return new JointSpec(j.text("name"), j.text("parent"), j.text("child"), j.get("anchor").point(), lower,
        upper, copies);
  }

  private static ControllerSpec controller(JsonNodes c) {
    ControllerSpec surface = controller(c, c.text("joint"), c.text("params", c.text("joint")));
    if (!c.has("deep")) {
      return surface;
    }
    JsonNodes d = c.get("deep").requireObject(DEEP);
    if (surface.kind() != ControllerSpec.Kind.TRAJECTORY) {
      throw c.get("deep").error("only a trajectory controller can have a deep gait");
    }
    if (!d.has("depths")) {
      throw d.error("needs \"depths\": [from, to], the root depths (m) over which the deep gait takes over");
    }
    Point depths = d.get("depths").point();
    if (!(depths.x() < depths.y())) {
      throw d.get("depths").error("from must be < to, were " + depths.x() + ", " + depths.y());
    }
    ControllerSpec deep = controller(d, surface.joint(), d.text("params", surface.block() + "Deep"));
    if (deep.block().equals(surface.block())) {
      throw d.get("params").error("the deep gait needs its own parameter block, not '" + surface.block() + "'");
    }
    return new ControllerSpec(surface.joint(), surface.kind(), surface.block(), surface.basis(),
        surface.phaseJoint(), surface.kp(), surface.kd(), surface.maxTorque(), surface.phaseShift(),
        surface.meanShift(), surface.reaction(), surface.passive(), surface.feedback(),
        new DeepGait(depths.x(), depths.y(), deep));
  }

  /** One controller of {@code joint} reading block {@code block} (the object's own fields otherwise). */
  private static ControllerSpec controller(JsonNodes c, String joint, String block) {
    boolean traj = c.has("trajectory");
    if (traj == c.has("motor")) {
      throw c.error("needs exactly one of trajectory or motor");
    }
    ControllerSpec.Kind kind = traj ? ControllerSpec.Kind.TRAJECTORY : ControllerSpec.Kind.MOTOR;
    JsonNodes basisNode = c.get(traj ? "trajectory" : "motor").requireObject(BASIS);
    BasisSpec basis = basis(basisNode, kind);
    double maxTorque = kind == ControllerSpec.Kind.MOTOR ? basisNode.positive("maxTorque") : 0;
    if (kind == ControllerSpec.Kind.TRAJECTORY && basisNode.has("maxTorque")) {
      throw basisNode.get("maxTorque").error("only torque motors have a torque limit (PD torques are unlimited)");
    }
    String phaseJoint = null;
    if (c.has("phase")) {
      JsonNodes ph = c.get("phase");
      if (ph.node().isTextual() && ph.node().asText().equals("time")) {
        phaseJoint = null;
      } else if (ph.node().isObject()) {
        phaseJoint = ph.requireObject(Set.of("joint")).text("joint");
      } else {
        throw ph.error("must be \"time\" or {\"joint\": \"<joint name>\"}");
      }
    }
    if (kind == ControllerSpec.Kind.MOTOR && (c.has("kp") || c.has("kd"))) {
      throw c.error("kp and kd belong to trajectory controllers, not motors");
    }
    if (kind == ControllerSpec.Kind.TRAJECTORY && !(c.has("kp") && c.has("kd"))) {
      throw c.error("a trajectory controller needs kp and kd");
    }
    Mapping kp = kind == ControllerSpec.Kind.TRAJECTORY ? pdGain(c, "kp") : Mapping.fixedAt(0);
    Mapping kd = kind == ControllerSpec.Kind.TRAJECTORY ? pdGain(c, "kd") : Mapping.fixedAt(0);
    FeedbackSpec feedback = FeedbackSpec.NONE;
    if (c.has("feedback")) {
      if (kind == ControllerSpec.Kind.MOTOR) {
        throw c.get("feedback").error("feedback changes a reference angle; only trajectory controllers have one");
      }
      feedback = feedback(c.get("feedback"));
    }
    return new ControllerSpec(joint, kind, block, basis, phaseJoint, kp, kd, maxTorque,
        c.number("phaseShift", 0), c.number("meanShift", 0), c.bool("reaction", true), c.bool("passive", false),
        feedback);
  }

  /** kp or kd: a number >= 0 (fixed) or a mapping object (optimized unless fixed; use a floor to keep it >= 0). */
  private static Mapping pdGain(JsonNodes c, String key) {
    JsonNodes g = c.get(key);
    if (g.node().isObject()) {
      Mapping m = mapping(g);
      if (!Double.isFinite(m.scale()) || !Double.isFinite(m.offset()) || (!m.optimized() && !(m.apply(0) >= 0))) {
        throw g.error("must be finite (and a fixed gain >= 0)");
      }
      return m;
    }
    return Mapping.fixedAt(c.nonNegative(key, 0));
  }

  /** {"angle": g, "rate": g, "depth": g}: each a number (fixed gain) or a mapping (optimized unless fixed). */
  private static FeedbackSpec feedback(JsonNodes f) {
    f.requireObject(FEEDBACK);
    return new FeedbackSpec(gain(f, "angle"), gain(f, "rate"), gain(f, "depth"));
  }

  private static Mapping gain(JsonNodes f, String key) {
    if (!f.has(key)) {
      return Mapping.fixedAt(0);
    }
    JsonNodes g = f.get(key);
    if (g.node().isNumber()) {
      return Mapping.fixedAt(f.number(key, 0));
    }
    if (!g.node().isObject()) {
      throw g.error("must be a gain (number) or a mapping object ({\"scale\": s, ...} optimizes it)");
    }
    Mapping m = mapping(g);
    if (!Double.isFinite(m.apply(0)) || !Double.isFinite(m.scale()) || !Double.isFinite(m.offset())) {
      throw g.error("must be finite");
    }
    return m;
  }

  private static BasisSpec basis(JsonNodes b, ControllerSpec.Kind kind) {
    String t = b.text("type");
    BasisSpec.Type type =
        switch (t) {
          case "sine" -> BasisSpec.Type.SINE;
          case "polynomial" -> BasisSpec.Type.POLYNOMIAL;
          case "gaussian" -> BasisSpec.Type.GAUSSIAN;
          default -> throw b.get("type").error("must be sine, polynomial or gaussian, was '" + t + "'");
        };
    if (type == BasisSpec.Type.GAUSSIAN && kind == ControllerSpec.Kind.TRAJECTORY) {
      throw b.get("type").error("gaussian is a torque motor basis (eq. 3); trajectories are sine or polynomial");
    }
    if (type == BasisSpec.Type.POLYNOMIAL && kind == ControllerSpec.Kind.MOTOR) {
      throw b.get("type").error("polynomial is a trajectory basis (eq. 6); motors are gaussian or sine");
    }
    int terms;
    if (type == BasisSpec.Type.POLYNOMIAL) {
      if (b.has("terms")) {
        throw b.get("terms").error("a polynomial has a degree, not terms");
      }
      terms = b.integer("degree", -1, 0);
      if (terms < 0) {
        throw b.error("a polynomial needs its degree");
      }
    } else {
      terms = b.integer("terms", -1, 1);
      if (terms < 1) {
        throw b.error("needs the number of terms");
      }
    }
    Map<String, Mapping> maps = new LinkedHashMap<>();
    BasisSpec probe = new BasisSpec(type, terms, Map.of());
    Set<String> keys = new HashSet<>(probe.allSlots());
    probe.allSlots().forEach(s -> keys.add(BasisSpec.kind(s)));
    if (b.has("map")) {
      JsonNodes m = b.get("map").requireObject(keys);
      for (Iterator<String> it = m.node().fieldNames(); it.hasNext(); ) {
        String k = it.next();
        maps.put(k, mapping(m.get(k)));
      }
    }
    return new BasisSpec(type, terms, maps);
  }

  private static Mapping mapping(JsonNodes m) {
    m.requireObject(MAPPING);
    if (m.has("fixed")) {
      if (m.node().size() != 1) {
        throw m.error("a fixed value takes no scale, offset, abs or floor");
      }
      return Mapping.fixedAt(m.get("fixed").asDouble());
    }
    return new Mapping(null, m.number("scale", 1), m.number("offset", 0), m.bool("abs", false),
        m.number("floor", Double.NEGATIVE_INFINITY));
  }

  private static ExperimentSpec experiment(JsonNodes e) {
    // the original fitness function's defaults (docs/original.md section 6)
    double w1 = 10, w2 = 0, w3 = 1, w4 = 1, w5 = 0;
    if (e.has("weights")) {
      JsonNodes w = e.get("weights").requireObject(WEIGHTS);
      w1 = w.nonNegative("speed", 0);
      w2 = w.nonNegative("displacement", 0);
      w3 = w.nonNegative("energy", 0);
      w4 = w.nonNegative("orientation", 0);
      w5 = w.nonNegative("depth", 0);
    }
    List<ExperimentSpec.FluidVariant> variants = new ArrayList<>();
    if (e.has("fluidVariants")) {
      for (JsonNodes v : e.get("fluidVariants").elements()) {
        v.requireObject(FLUID_VARIANT);
        double density = v.has("density") ? v.positive("density") : 1;
        ExperimentSpec.Weights vw = null;
        if (v.has("weights")) {
          JsonNodes w = v.get("weights").requireObject(WEIGHTS);
          vw = new ExperimentSpec.Weights(w.nonNegative("speed", 0), w.nonNegative("displacement", 0),
              w.nonNegative("energy", 0), w.nonNegative("orientation", 0), w.nonNegative("depth", 0));
        }
        variants.add(new ExperimentSpec.FluidVariant(density, v.nonNegative("drag", 1), vw));
      }
    }
    int iterations = e.integer("iterations", 100, 1);
    int population = e.integer("population", 0, 0);
    if (population == 1) {
      throw e.get("population").error("must be 0 (default) or >= 2, was 1");
    }
    double seconds = e.has("seconds") ? e.positive("seconds") : 5;
    if (e.has("settle") && e.nonNegative("settle", 0) >= seconds) {
      throw e.get("settle").error("must be shorter than the episode (" + seconds + " s), was "
          + e.nonNegative("settle", 0));
    }
    return new ExperimentSpec(e.text("name"), e.text("description", ""), seconds,
        e.number("goalSpeed", 0.2), e.number("goalDisplacement", 0), w1, w2, w3, w4,
        e.nonNegative("orientationThreshold", 0.1 * Math.PI), iterations, e.number("stopCost", 0),
        e.integer("printEvery", 10, 1), population, e.has("sigma") ? e.positive("sigma") : 0.2,
        e.number("initialValue", 0.05), w5, e.nonNegative("depthThreshold", 0), e.nonNegative("settle", 0),
        variants);
  }

  /** Cross-checks: unique names, joints between known bodies, one controller per known joint. */
  private static void validate(Parts p) {
    Map<String, Integer> bodies = new HashMap<>();
    for (int i = 0; i < p.bodies.size(); i++) {
      if (bodies.put(p.bodies.get(i).name(), i) != null) {
        throw p.bodyNodes.get(i).error("duplicate body name '" + p.bodies.get(i).name() + "'");
      }
    }
    if (p.bodies.isEmpty()) {
      throw new InputException("character has no bodies");
    }
    Set<String> joints = new HashSet<>();
    for (int i = 0; i < p.joints.size(); i++) {
      JointSpec j = p.joints.get(i);
      JsonNodes n = p.jointNodes.get(i);
      if (!joints.add(j.name())) {
        throw n.error("duplicate joint name '" + j.name() + "'");
      }
      if (!bodies.containsKey(j.parent())) {
        throw n.get("parent").error("unknown body '" + j.parent() + "'");
      }
      if (!bodies.containsKey(j.child())) {
        throw n.get("child").error("unknown body '" + j.child() + "'");
      }
      if (j.parent().equals(j.child())) {
        throw n.error("parent and child are the same body '" + j.parent() + "'");
      }
    }
    Set<String> driven = new HashSet<>();
    for (int i = 0; i < p.controllers.size(); i++) {
      ControllerSpec c = p.controllers.get(i);
      JsonNodes n = p.controllerNodes.get(i);
      if (!joints.contains(c.joint())) {
        throw n.get("joint").error("unknown joint '" + c.joint() + "'");
      }
      if (!driven.add(c.joint())) {
        throw n.get("joint").error("joint '" + c.joint() + "' already has a controller");
      }
      if (c.phaseJoint() != null && !joints.contains(c.phaseJoint())) {
        throw n.get("phase").error("unknown joint '" + c.phaseJoint() + "'");
      }
      if (c.deep() != null) {
        String deepPhase = c.deep().controller().phaseJoint();
        if (deepPhase != null && !joints.contains(deepPhase)) {
          throw n.get("deep").get("phase").error("unknown joint '" + deepPhase + "'");
        }
      }
    }
  }

  /**
   * Slots of every parameter block in order of first use, the deep gaits' blocks after all the others (so a
   * character that adds deep gaits keeps its surface stroke's slots in place); shared blocks must have the same
   * slots.
   */
  private static ParameterLayout layout(Parts p, List<Integer> unused, Morphology morphology,
      JsonNodes morphologyNode) {
    List<String> names = new ArrayList<>();
    Map<String, List<String>> blocks = new LinkedHashMap<>();
    for (ControllerSpec.Owned o : ControllerSpec.inParameterOrder(p.controllers)) {
      ControllerSpec c = o.controller();
      int i = o.owner();
      List<String> slots = c.freeSlots();
      List<String> seen = blocks.get(c.block());
      if (seen == null) {
        blocks.put(c.block(), slots);
        slots.forEach(s -> names.add(c.block() + "." + s));
      } else if (!seen.equals(slots)) {
        throw p.controllerNodes.get(i).error("shares parameter block '" + c.block()
            + "' but its optimized slots " + slots + " differ from " + seen);
      }
    }
    int originalSize = names.size() + unused.size();
    for (int u : unused) {
      if (u < 0 || u >= originalSize) {
        throw new InputException("originalUnusedSlots: index " + u + " outside 0.." + (originalSize - 1));
      }
    }
    if (morphology.active()) {
      if (!unused.isEmpty()) {
        throw morphologyNode.error("cannot be combined with originalUnusedSlots (the original program's vectors "
            + "have no body slots)");
      }
      for (String n : morphology.names()) {
        if (names.contains(n)) {
          throw morphologyNode.error("slot name '" + n + "' is also a controller slot: rename the block or body");
        }
        names.add(n);
      }
    }
    return new ParameterLayout(names, unused.stream().sorted().distinct().toList());
  }

  /**
   * {@code "morphology": {"bodies": {<body>: {<key>: slot, ...}}, "joints": {<joint>: {...}}, "hold": {...}}}:
   * the optimized body dimensions in canonical order (bodies, then joints, in the file's order; keys as
   * {@link BodySlot.Kind} lists them, vertices by index) and the total held fixed (docs/formats.md).
   */
  private static Morphology morphology(JsonNodes m, Parts parts, String root) {
    m.requireObject(MORPHOLOGY);
    List<BodySlot> slots = new ArrayList<>();
    if (m.has("bodies")) {
      JsonNodes bs = requireNames(m.get("bodies"), parts.bodies.stream().map(BodySpec::name).toList(), "body");
      for (BodySpec b : parts.bodies) {
        if (bs.has(b.name())) {
          slots.addAll(bodySlots(bs.get(b.name()), b));
        }
      }
    }
    if (m.has("joints")) {
      JsonNodes js = requireNames(m.get("joints"), parts.joints.stream().map(JointSpec::name).toList(), "joint");
      for (JointSpec j : parts.joints) {
        if (js.has(j.name())) {
          slots.addAll(jointSlots(js.get(j.name()), j));
        }
      }
    }
    if (slots.isEmpty()) {
      throw m.error("frees nothing: name at least one body or joint dimension");
    }
    Morphology.Hold hold = null;
    if (m.has("hold")) {
      hold = hold(m.get("hold"), parts, slots, root);
    }
    return new Morphology(slots, hold);
  }

  /** An object keyed by body or joint names, each one the character has. */
  private static JsonNodes requireNames(JsonNodes n, List<String> names, String what) {
    if (!n.node().isObject()) {
      throw n.error("must be an object of " + what + " name -> its free dimensions");
    }
    for (Iterator<String> it = n.node().fieldNames(); it.hasNext(); ) {
      String k = it.next();
      if (!names.contains(k)) {
        throw new JsonNodes(n.file(), n.childPath(k), null).error("unknown " + what + " '" + k + "' (the "
            + (what.equals("body") ? "bodies" : what + "s") + ": " + String.join(", ", names) + ")");
      }
    }
    return n;
  }

  private static List<BodySlot> bodySlots(JsonNodes n, BodySpec b) {
    List<String> allowed = new ArrayList<>(List.of("density"));
    List<BodySlot.Kind> kinds = new ArrayList<>();
    ShapeSpec shape = b.shape();
    if (shape instanceof ShapeSpec.Box) {
      kinds.addAll(List.of(BodySlot.Kind.LENGTH, BodySlot.Kind.WIDTH));
    } else if (shape instanceof ShapeSpec.Circle) {
      kinds.add(BodySlot.Kind.RADIUS);
    } else {
      kinds.addAll(List.of(BodySlot.Kind.SCALE, BodySlot.Kind.SCALE_X, BodySlot.Kind.SCALE_Y));
      allowed.add("mirror");
      for (int i = 0; i < ((ShapeSpec.Polygon) shape).vertices().size(); i++) {
        allowed.add("vertex" + i + ".x");
        allowed.add("vertex" + i + ".y");
      }
    }
    kinds.forEach(k -> allowed.add(k.key()));
    n.requireObject(new HashSet<>(allowed));
    List<BodySlot> out = new ArrayList<>();
    for (BodySlot.Kind k : kinds) {
      if (n.has(k.key())) {
        double file = switch (k) {
          case LENGTH -> ((ShapeSpec.Box) shape).width();
          case WIDTH -> ((ShapeSpec.Box) shape).height();
          case RADIUS -> ((ShapeSpec.Circle) shape).radius();
          default -> 1;
        };
        out.add(slot(n.get(k.key()), k, b.name(), -1, -1, file));
      }
    }
    if (n.has("scale") && (n.has("scaleX") || n.has("scaleY"))) {
      throw n.error("frees scale and scaleX/scaleY together: free one uniform scale or the two axes");
    }
    if (shape instanceof ShapeSpec.Polygon poly) {
      boolean mirror = n.bool("mirror", false);
      List<Point> v = poly.vertices();
      Set<Integer> freed = new HashSet<>();
      for (int i = 0; i < v.size(); i++) {
        for (BodySlot.Kind k : List.of(BodySlot.Kind.VERTEX_X, BodySlot.Kind.VERTEX_Y)) {
          String key = "vertex" + i + "." + k.key();
          if (!n.has(key)) {
            continue;
          }
          JsonNodes sn = n.get(key);
          int partner = -1;
          if (mirror) {
            partner = mirrorOf(v, i);
            if (partner < 0) {
              throw sn.error("with mirror, vertex " + i + " " + pointText(v.get(i)) + " needs its mirror image "
                  + pointText(new Point(v.get(i).x(), -v.get(i).y())) + " among the vertices");
            }
            if (partner == i && k == BodySlot.Kind.VERTEX_Y) {
              throw sn.error("vertex " + i + " lies on the body's x axis: with mirror it moves along x only");
            }
            if (partner != i && freed.contains(partner)) {
              throw sn.error("vertex " + i + " is the mirror image of vertex " + partner + ": free one of them");
            }
          }
          freed.add(i);
          Point p = v.get(i);
          out.add(slot(sn, k, b.name(), i, partner, k == BodySlot.Kind.VERTEX_X ? p.x() : p.y()));
        }
      }
    }
    if (n.has("density")) {
      out.add(slot(n.get("density"), BodySlot.Kind.DENSITY, b.name(), -1, -1, b.density()));
    }
    return out;
  }

  /** The vertex at (x, -y) of vertex {@code i}: {@code i} itself on the axis, -1 if there is none. */
  private static int mirrorOf(List<Point> v, int i) {
    Point p = v.get(i);
    if (Math.abs(p.y()) <= 1e-12) {
      return i;
    }
    for (int j = 0; j < v.size(); j++) {
      if (j != i && Math.abs(v.get(j).x() - p.x()) <= 1e-12 && Math.abs(v.get(j).y() + p.y()) <= 1e-12) {
        return j;
      }
    }
    return -1;
  }

  private static String pointText(Point p) {
    return "[" + BodySlot.format(p.x()) + ", " + BodySlot.format(p.y()) + "]";
  }

  private static List<BodySlot> jointSlots(JsonNodes n, JointSpec j) {
    n.requireObject(Set.of("limit", "lower", "upper"));
    if (!j.limited()) {
      throw n.error("joint '" + j.name() + "' has no limits to optimize (give it \"limits\" in joints)");
    }
    if (n.has("limit") && (n.has("lower") || n.has("upper"))) {
      throw n.error("frees limit and lower/upper together: free the symmetric range or its two ends");
    }
    List<BodySlot> out = new ArrayList<>();
    if (n.has("limit")) {
      if (j.lower() != -j.upper()) {
        throw n.get("limit").error("frees a symmetric range, but the file's limits [" + BodySlot.format(j.lower())
            + ", " + BodySlot.format(j.upper()) + "] are not symmetric: free lower and upper");
      }
      out.add(slot(n.get("limit"), BodySlot.Kind.LIMIT, j.name(), -1, -1, j.upper()));
    }
    if (n.has("lower")) {
      out.add(slot(n.get("lower"), BodySlot.Kind.LOWER, j.name(), -1, -1, j.lower()));
    }
    if (n.has("upper")) {
      out.add(slot(n.get("upper"), BodySlot.Kind.UPPER, j.name(), -1, -1, j.upper()));
    }
    return out;
  }

  /**
   * One slot: {@code {"bounds": [min, max], "offset": o, "scale": s, "abs": a, "floor": f}}, the mapping of
   * {@link Mapping} with offset defaulting to the file's value and scale to its magnitude (x is then a relative
   * change); bounds are required and must hold the file's value.
   */
  private static BodySlot slot(JsonNodes s, BodySlot.Kind kind, String owner, int vertex, int mirror,
      double file) {
    s.requireObject(BODY_SLOT);
    if (!s.has("bounds")) {
      throw s.error("needs hard bounds: \"bounds\": [min, max]");
    }
    JsonNodes bn = s.get("bounds");
    Point b = bn.point();
    if (!(b.x() <= b.y())) {
      throw bn.error("min must be <= max, were " + b.x() + ", " + b.y());
    }
    boolean positive = kind.isSize() && kind != BodySlot.Kind.VERTEX_X && kind != BodySlot.Kind.VERTEX_Y
        || kind == BodySlot.Kind.DENSITY;
    if (positive && !(b.x() > 0)) {
      throw bn.error("a " + kind.key() + " must stay > 0: min must be > 0, was " + b.x());
    }
    if (kind == BodySlot.Kind.LIMIT && b.x() < 0) {
      throw bn.error("a symmetric limit is >= 0: min must be >= 0, was " + b.x());
    }
    if (!(file >= b.x() && file <= b.y())) {
      throw bn.error("do not contain the file's value " + file);
    }
    if (!s.has("scale") && file == 0) {
      throw s.error("needs a scale (the file's value is 0, so the default scale, its magnitude, would be 0)");
    }
    double scale = s.has("scale") ? s.get("scale").asDouble() : Math.abs(file);
    if (scale == 0) {
      throw s.get("scale").error("must not be 0");
    }
    Mapping m = new Mapping(null, scale, s.number("offset", file), s.bool("abs", false),
        s.number("floor", Double.NEGATIVE_INFINITY));
    return new BodySlot(kind, owner, vertex, mirror, m, b.x(), b.y(), file);
  }

  /** {@code {"total": "area"|"mass", "by": "normalise"|"penalty", "weight": w}}. */
  private static Morphology.Hold hold(JsonNodes h, Parts parts, List<BodySlot> slots, String root) {
    h.requireObject(HOLD);
    String total = h.text("total");
    Morphology.Quantity q = switch (total) {
      case "area" -> Morphology.Quantity.AREA;
      case "mass" -> Morphology.Quantity.MASS;
      default -> throw h.get("total").error("must be area or mass, was '" + total + "'");
    };
    String by = h.text("by");
    Morphology.Method method = switch (by) {
      case "normalise", "normalize" -> Morphology.Method.NORMALISE;
      case "penalty" -> Morphology.Method.PENALTY;
      default -> throw h.get("by").error("must be normalise or penalty, was '" + by + "'");
    };
    double weight = 0;
    if (method == Morphology.Method.PENALTY) {
      weight = h.positive("weight");
    } else if (h.has("weight")) {
      throw h.get("weight").error("only a penalty has a weight");
    }
    double target = q == Morphology.Quantity.AREA ? BodyPlan.totalArea(parts.bodies)
        : BodyPlan.totalMass(parts.bodies);
    Morphology m = new Morphology(slots, new Morphology.Hold(q, method, weight, target));
    if (method == Morphology.Method.NORMALISE
        && !new BodyBuilder(m, parts.bodies, parts.joints, root).rescales()) {
      throw h.error("normalising needs a free size (or, holding the mass, a free density) to rescale");
    }
    return m.hold();
  }

  private static MessageDigest sha256() {
    try {
      return MessageDigest.getInstance("SHA-256");
    } catch (NoSuchAlgorithmException e) {
      throw new IllegalStateException(e);
    }
  }
}
