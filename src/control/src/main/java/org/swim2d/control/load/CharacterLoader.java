package org.swim2d.control.load;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Function;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.base.ParameterLayout;
import org.swim2d.control.spec.BodySpec;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ControllerSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.control.spec.GaitSpec;
import org.swim2d.control.spec.JointSpec;
import org.swim2d.control.spec.Morphology;
import org.swim2d.control.spec.SteeringSpec;

/**
 * Reads and validates a character file ({@code docs/authoring.md}). Every problem is one {@link InputException}
 * line naming the file and the JSON path. Objects may carry {@code "legacy": {"<switch>": {overrides}}}: when that
 * switch is on, the overrides replace the object's fields (this is how the original's defects stay data).
 *
 * <p>The loader only orchestrates: {@link CharacterSource} reads the files (includes, base chains, the hash), one
 * reader per section parses it, {@link CrossReferences} checks every name one section gives another and
 * {@link LayoutBuilder} lays out the parameter vector.
 */
public final class CharacterLoader {
  /**
   * Every top-level section of a character file, each owned by its reader; the files' key whitelists follow from
   * this list. A new section is its reader, one line here and its reading in {@link #build}.
   */
  static final List<Section> SECTIONS =
      List.of(BodyReader.ROOT, BodyReader.SECTION, JointReader.SECTION, ControlReader.SECTION, LayoutBuilder.SECTION,
          MorphologyReader.SECTION, ExperimentReader.SECTION, GaitReader.SECTION,
          SteeringReader.SECTION);

  private CharacterLoader() {}

  /**
   * Loads {@code file} (and the parts it includes) with every correction on; {@link CharacterSpec#forLegacy}
   * gives the same character with legacy switches applied.
   */
  public static CharacterSpec load(Path file) {
    return load(file, Set.of());
  }

  /** Loads {@code file} with the given legacy switches applied. */
  public static CharacterSpec load(Path file, Set<Legacy> legacy) {
    return load(file, legacy, missing -> Optional.empty());
  }

  /**
   * Loads {@code file} with the given legacy switches applied; an included file that does not exist is asked of
   * {@code missingInclude} (given the path it was looked for at) before it is an error.
   */
  public static CharacterSpec load(Path file, Set<Legacy> legacy, Function<Path, Optional<Path>> missingInclude) {
    return new Variants(CharacterSource.read(file, SECTIONS, missingInclude)).apply(legacy);
  }

  /**
   * One character read for any set of legacy switches; readings are cached, so episodes get theirs cheaply (a class,
   * not a record: the specs it caches hold it, so it keeps identity equality).
   */
  private static final class Variants implements Function<Set<Legacy>, CharacterSpec> {
    private final CharacterSource source;
    private final Map<Set<Legacy>, CharacterSpec> cache = new ConcurrentHashMap<>();

    Variants(CharacterSource source) {
      this.source = source;
    }

    @Override
    public CharacterSpec apply(Set<Legacy> legacy) {
      return cache.computeIfAbsent(Set.copyOf(legacy), l -> build(source, l, this));
    }
  }

  /** The path files the experiments' courses read (each resolved as {@link ExperimentReader} resolved it). */
  private static List<Path> coursePaths(JsonNodes experiments, Path file) {
    List<Path> out = new java.util.ArrayList<>();
    for (JsonNodes e : experiments.elements()) {
      List<JsonNodes> named = e.has("path") ? List.of(e.get("path"))
          : e.has("paths") && e.get("paths").node().isArray() ? e.get("paths").elements() : List.of();
      for (JsonNodes n : named) {
        if (n.node().isTextual()) {
          Path p = file.resolveSibling(n.node().asText());
          if (!out.contains(p)) {
            out.add(p);
          }
        }
      }
    }
    return out;
  }

  /**
   * The content hash: the character files' ({@link CharacterSource}), extended by the bytes of the path files its
   * courses follow, so a run resumed after a course's path changed is refused as for any changed file.
   */
  private static String hash(String files, List<Path> courses) {
    if (courses.isEmpty()) {
      return files;
    }
    try {
      java.security.MessageDigest d = java.security.MessageDigest.getInstance("SHA-256");
      d.update(files.getBytes(java.nio.charset.StandardCharsets.UTF_8));
      for (Path p : courses) {
        d.update(java.nio.file.Files.readAllBytes(p));
      }
      return java.util.HexFormat.of().formatHex(d.digest());
    } catch (java.io.IOException e) {
      throw new InputException(e.getMessage() + ": cannot read");
    } catch (java.security.NoSuchAlgorithmException e) {
      throw new IllegalStateException(e);
    }
  }

  private static CharacterSpec build(CharacterSource src, Set<Legacy> switches,
      Function<Set<Legacy>, CharacterSpec> variants) {
    LegacyOverrides legacy = new LegacyOverrides(switches);
    Listed<BodySpec> bodies = BodyReader.read(src.files(), legacy);
    Listed<JointSpec> joints = JointReader.read(src.files(), legacy);
    JsonNodes gaitNode = src.field(GaitReader.SECTION.key());
    // A gait given by a file derived from the creature's re-drives it: the base's controllers are not used.
    boolean redriven = gaitNode != null && !src.creature().has(GaitReader.SECTION.key());
    Listed<ControllerSpec> controllers = redriven ? Listed.none() : ControlReader.read(src.files(), legacy);
    String id = src.top().text("id");
    JsonNodes creatureFile = src.creature();
    Creature creature = new Creature(creatureFile.text(BodyReader.ROOT.key()), creatureFile.get(BodyReader.ROOT.key()),
        bodies, joints, controllers);
    JsonNodes morphologyNode = src.field(MorphologyReader.SECTION.key());
    CrossReferences.check(creature, morphologyNode);
    GaitSpec gait = GaitReader.read(gaitNode, joints.values(),
        controllers.values().stream().map(ControllerSpec::joint).collect(java.util.stream.Collectors.toSet()));
    List<Integer> unused = LayoutBuilder.originalUnusedSlots(creatureFile);
    Morphology morphology = MorphologyReader.read(morphologyNode, creature);
    SteeringSpec steering = SteeringReader.read(src.field(SteeringReader.SECTION.key()),
        gait != null && gait.balance().active());
    ParameterLayout layout = LayoutBuilder.build(controllers.values(), gait, steering, unused, morphology,
        morphologyNode);
    if (layout.size() > CharacterSpec.MAX_PARAMETERS) {
      throw src.top().error("has " + layout.size() + " parameters, more than the " + CharacterSpec.MAX_PARAMETERS
          + " a search of it can hold (CMA-ES keeps an n x n covariance)");
    }
    String experimentsKey = ExperimentReader.SECTION.key();
    boolean steerable = gait != null && gait.balance().active();
    List<ExperimentSpec> experiments = ExperimentReader.read(src.required(experimentsKey), legacy,
        src.fileOf(experimentsKey), steerable);
    if (steerable && experiments.stream().noneMatch(e -> e.name().equals(CourseReader.STEER))) {
      // Every steerable creature steers: a steering experiment from its defaults, beside its straight goal.
      experiments = new java.util.ArrayList<>(experiments);
      Path params = src.fileOf(experimentsKey).resolveSibling("../params/" + id + ".csv").normalize();
      experiments.add(CourseReader.steer(experiments.stream().filter(ExperimentSpec::isDefault).findFirst()
          .orElseThrow(), steering != null, java.nio.file.Files.isRegularFile(params) ? params : null));
    }
    JsonNodes description = src.field("description");
    List<Path> files = new java.util.ArrayList<>(src.paths());
    List<Path> courses = coursePaths(src.required(experimentsKey), src.fileOf(experimentsKey));
    files.addAll(courses);
    return new CharacterSpec(id, description == null ? "" : description.node().asText(), src.file(),
        hash(src.hash(), courses), files, creature.root(), bodies.values(), joints.values(), controllers.values(), gait, steering, layout, morphology,
        experiments, switches, variants);
  }
}
