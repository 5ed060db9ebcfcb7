package org.swim2d.optimize.setting;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.EnumSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.function.BiConsumer;
import java.util.function.Function;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.base.Messages;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.Integration;
import org.swim2d.physics.WorldSettings;
import org.swim2d.physics.FluidModel;
import org.swim2d.physics.FluidSetting;
import org.swim2d.search.SearchSettings;

/**
 * The one table of settings: every setting that decides a run's result, with its name in a sweep spec and
 * results.csv ({@link #key}), its option ({@link #option}), its type and bounds, its default and its help. The
 * optimize command's options (and the fluid options of evaluate, follow and render), the sweep keys, the columns of
 * results.csv and the window's Optimize panel are all made from these rows (docs/architecture.md, "Where to add a
 * setting"); pycma's table of options with their defaults and docs is the model.
 *
 * <p>The declaration order is the canonical order: of the options in the help, of a sweep's cartesian product (the
 * first row varies slowest), of the parts of a cell's name and of the columns of results.csv. {@link #SEED} stays
 * last, so it varies fastest. How a run executes rather than what it finds ({@code --threads}, {@code
 * --max-seconds}, {@code --out}) is not a setting here.
 */
public enum Setting {
  STRATEGY(row("strategy", "--strategy", Kind.WORD, Group.SEARCH).label("hansen|commons").example("commons")
      .help("CMA-ES implementation: hansen (also 'original': Hansen's Java CMA-ES 0.99.40 as the original program "
          + "ran it, bit for bit, every generation on all threads and checkpointed) or commons (Commons Math 3.6.1, "
          + "the independent cross-check; one evaluation at a time); see docs/optimizer.md")
      .word(Setting::strategy, SearchSettings.Strategy::parse, SearchSettings.Strategy.class)
      .apply((d, v) -> d.search.strategy((SearchSettings.Strategy) v)).read(e -> e.search().strategy().id())),
  ITERATIONS(row("iterations", "--iterations", Kind.INT, Group.SEARCH).label("N").example("7")
      .range(Range.within(1, Setting.MAX_ITERATIONS)).help("Generation cap of each restart")
      .byDefault("the experiment's").apply((d, v) -> d.search.iterations((Integer) v))
      .read(e -> Integer.toString(e.search().iterations()))),
  POPULATION(row("population", "--population", Kind.INT, Group.SEARCH).label("N").example("6")
      .range(Range.within(2, SearchSettings.MAX_POPULATION)).help("Offspring per generation lambda")
      .byDefault("the experiment's, usually 4 + floor(3 ln n)").apply((d, v) -> d.search.population((Integer) v))
      .read(e -> Integer.toString(e.search().populationOf(0, e.dimension())))),
  RESTARTS(row("restarts", "--restarts", Kind.INT, Group.SEARCH).label("K").example("2")
      .range(Range.within(1, Setting.MAX_RESTARTS)).help("Independent restarts, best one wins")
      .apply((d, v) -> d.search.restarts((Integer) v)).read(e -> Integer.toString(e.search().restarts()))),
  SIGMA(row("sigma", "--sigma", Kind.NUMBER, Group.SEARCH).label("S").example("0.3").range(Range.above(0))
      .help("Initial step size").byDefault("the experiment's, 0.2 (0.3 with requirements)").apply((d, v) -> d.search.sigma((Double) v))
      .read(e -> Numbers.format(e.search().sigma()))),
  IPOP(row("ipop", "--ipop", Kind.FLAG, Group.SEARCH).label("IPOP").example("true")
      .help("Double the population at each restart (IPOP)").byDefault("off")
      .apply((d, v) -> d.search.ipop((Boolean) v)).read(e -> Boolean.toString(e.search().ipop()))),
  BIPOP(row("bipop", "--bipop", Kind.FLAG, Group.SEARCH).label("BIPOP").example("true")
      .help("Restart by BIPOP (Hansen 2009): a large-population regime (doubling as IPOP) and a small-population "
          + "one (random population and sigma), each restart in the one that has used fewer evaluations; one "
          + "restart after another. Needs a budget: --max-evaluations (or --restarts K as a cap)")
      .byDefault("off; on for an experiment of requirements")
      .apply((d, v) -> d.search.bipop((Boolean) v)).read(e -> Boolean.toString(e.search().bipop()))),
  MAX_EVALUATIONS(row("maxEvaluations", "--max-evaluations", Kind.LONG, Group.SEARCH).label("N").example("500")
      .range(Range.atLeast(1)).help("Budget of the whole search: it ends at the first generation that reaches N "
          + "evaluations (restarts then run one after another; deterministic)")
      .byDefault("none; for an experiment of requirements its search.maxEvaluations, 20000 unless given")
      .apply((d, v) -> d.search.maxEvaluations((Long) v)).read(e -> Long.toString(e.search().maxEvaluations()))),
  START(row("start", "--start", Kind.NUMBER, Group.SEARCH).label("X").example("0.1").range(Range.FINITE)
      .help("Every coordinate of the start vector")
      .byDefault("the experiment's, the original's 0.05 (0 with requirements)")
      .apply((d, v) -> d.search.initialValue((Double) v)).read(e -> Numbers.format(e.search().initialValue()))),
  STOP_COST(row("stopCost", "--stop-cost", Kind.NUMBER, Group.SEARCH).label("C").example("0.001")
      .range(Range.finiteOrMinusInfinity()).help("Stop a restart once its best cost is at most C (-Infinity: never)").byDefault("the experiment's, e.g. 1e-10 for the tadpole")
      .apply((d, v) -> d.search.stopCost((Double) v)).read(e -> Numbers.format(e.search().stopCost()))),
  FULL_COVARIANCE(row("fullCovariance", "--full-covariance", Kind.FLAG, Group.SEARCH).label("full covariance")
      .example("true").help("Adapt the full covariance matrix").byDefault("diagonal for the whole run, as the "
          + "original")
      .apply((d, v) -> d.search.covariance((Boolean) v ? SearchSettings.Covariance.FULL
          : SearchSettings.Covariance.DIAGONAL))
      .read(e -> Boolean.toString(e.search().covariance() == SearchSettings.Covariance.FULL))),
  STAGNATION(row("stagnation", "--stagnation", Kind.INT, Group.SEARCH).label("G").example("20")
      .range(Range.within(1, Setting.MAX_ITERATIONS)).help("End a restart once its best cost has improved by at "
          + "most --stagnation-tolerance (relative) over G generations").byDefault("off")
      .apply((d, v) -> d.stagnationGenerations = (Integer) v)
      .read(e -> Integer.toString(e.search().stagnationGenerations()))),
  STAGNATION_TOLERANCE(row("stagnationTolerance", "--stagnation-tolerance", Kind.NUMBER, Group.SEARCH).label("T")
      .example("0.01").range(Range.atLeast(0)).needs(STAGNATION)
      .help("The relative improvement that still counts as none; with --stagnation")
      .apply((d, v) -> d.stagnationTolerance = (Double) v)
      .read(e -> Numbers.format(e.search().stagnationTolerance()))),
  DENSITY(fluid(FluidSetting.DENSITY).label("D").example("1.2")),
  DRAG(fluid(FluidSetting.DRAG).label("C").example("0.5")),
  DRAG_EXPONENT(fluid(FluidSetting.DRAG_EXPONENT).label("P").example("2")),
  BUOYANCY(fluid(FluidSetting.BUOYANCY).label("CB").example("0.8")),
  FLOW(fluid(FluidSetting.FLOW).label("V").example("0.1").byDefault("0, still water")),
  LIFT(fluid(FluidSetting.LIFT).label("L").example("0.3").byDefault("0, no lift")),
  FLUID_MODEL(fluid(FluidSetting.MODEL).label("paper|hydrodynamic").example("hydrodynamic")
      .word(Setting::fluidModel, FluidModel::parse, FluidModel.class)),
  VISCOSITY(fluid(FluidSetting.VISCOSITY).label("NU").example("2.0E-6")),
  PRESSURE_DRAG(fluid(FluidSetting.PRESSURE_DRAG).label("CD").example("1.2")),
  ADDED_MASS(fluid(FluidSetting.ADDED_MASS).label("CA").example("0.5")),
  LIFT_SLOPE(fluid(FluidSetting.LIFT_SLOPE).label("K").example("3")),
  STALL_ANGLE(fluid(FluidSetting.STALL_ANGLE).label("RAD").example("0.35")),
  MAGNUS(fluid(FluidSetting.MAGNUS).label("CM").example("0.5")),
  HZ(row("hz", "--hz", Kind.NUMBER, Group.EPISODE).label("HZ").example("120")
      .range(Range.aboveUpTo(0, Setting.MAX_HZ)).help("Control steps per simulated second: what the controllers "
          + "and the cost see").byDefault("the experiment's, 60")
      .apply((d, v) -> d.world = d.world.withHz((Double) v)).read(e -> Numbers.format(e.episode().world().hz()))),
  SUBSTEPS(row("substeps", "--substeps", Kind.INT, Group.EPISODE).label("N").example("4")
      .range(Range.within(1, WorldSettings.MAX_SUBSTEPS)).help("Physics steps per control step (the physics rate "
          + "is hz x N, at most " + (int) WorldSettings.MAX_PHYSICS_HZ + " Hz; docs/physics.md)")
      .byDefault("the experiment's: 1 for eq.-9 weights, " + ExperimentSpec.GOALS_SUBSTEPS + " for requirements")
      .apply((d, v) -> d.world = d.world.withSubsteps((Integer) v))
      .read(e -> Integer.toString(e.episode().world().substeps()))),
  INTEGRATION(row("integration", "--integration", Kind.WORD, Group.EPISODE).label("explicit|implicit")
      .example("implicit").help("How a physics step integrates the paper's drag: explicit (the original's forward "
          + "Euler) or implicit (linearised backward Euler, stable at any step; docs/physics.md)")
      .byDefault("the experiment's: explicit for eq.-9 weights, " + ExperimentSpec.GOALS_INTEGRATION.key()
          + " for requirements")
      .word(Setting::integration, Integration::of, Integration.class)
      .apply((d, v) -> d.world = d.world.withIntegration((Integration) v))
      .read(e -> e.episode().world().integration().key())),
  DRIVE(row("drive", "--drive", Kind.WORD, Group.EPISODE).label("held|substep")
      .example("substep").help("Where the drives (reference angles, servo speeds, PD torques, balance terms) are "
          + "evaluated: held over the control step (the original's) or at every physics sub-step; docs/physics.md")
      .byDefault("the experiment's: held for eq.-9 weights, " + ExperimentSpec.GOALS_DRIVE.key()
          + " for requirements")
      .word(Setting::drive, DriveUpdate::of, DriveUpdate.class)
      .apply((d, v) -> d.world = d.world.withDrive((DriveUpdate) v))
      .read(e -> e.episode().world().drive().key())),
  LEGACY(row("legacy", "--legacy", Kind.WORD, Group.EPISODE).label("SWITCHES").example("pd-sign")
      .help("Comma-separated legacy switches that put back defects of the original program, or 'all' ('list' "
          + "shows them)").byDefault("none")
      .word(Setting::legacy, null, String.class).commaList().apply((d, v) -> d.legacy = Legacy.parse((String) v))
      .read(e -> legacyText(e.episode().legacy()))),
  SEED(row("seed", "--seed", Kind.LONG, Group.SEARCH).label("S").example("7").range(Range.FINITE)
      .help("Run seed; restart k is seeded from it and k (printed and recorded)")
      .apply((d, v) -> d.search.seed((Long) v)).read(e -> Long.toString(e.search().seed())));

  /** The seed of a run that names none: fixed, so two identical command lines give identical results. */
  public static final long DEFAULT_SEED = 1;
  /** Most generations of a restart. */
  public static final int MAX_ITERATIONS = 10_000_000;
  /** Most restarts (BIPOP's cap when only a budget of evaluations is given). */
  public static final int MAX_RESTARTS = 10_000;
  /** Largest step rate; beyond it an episode of minutes takes hours. */
  public static final double MAX_HZ = WorldSettings.MAX_PHYSICS_HZ;

  /** How a value is written: on the command line, in a spec, in results.csv. */
  public enum Kind {
    /** An integer that fits an int. */
    INT(Integer.class),
    /** An integer. */
    LONG(Long.class),
    /** A double within the row's {@link Range}. */
    NUMBER(Double.class),
    /** An option without a value; {@code true} or {@code false} in a spec. */
    FLAG(Boolean.class),
    /** A word or list of words the row parses itself. */
    WORD(String.class);

    private final Class<?> type;

    Kind(Class<?> type) {
      this.type = type;
    }

    /** The Java type of a given value. */
    public Class<?> type() {
      return type;
    }
  }

  /** What a setting changes: the search (optimize only) or the episode (every command that runs one). */
  public enum Group {
    SEARCH,
    EPISODE
  }

  private final String key;
  private final String option;
  private final Kind kind;
  private final Group group;
  private final String label;
  private final Range range;
  private final String help;
  private final String byDefault;
  private final String example;
  private final Setting needs;
  private final Function<JsonNode, String> specWord;
  private final Function<String, Object> cliWord;
  private final Class<?> cliType;
  private final boolean commaList;
  private final BiConsumer<Draft, Object> apply;
  private final Function<Effective, String> read;

  Setting(Row r) {
    this.key = r.key;
    this.option = r.option;
    this.kind = r.kind;
    this.group = r.group;
    this.label = r.label;
    this.range = r.range;
    this.help = r.help;
    this.byDefault = r.byDefault;
    this.example = r.example;
    this.needs = r.needs;
    this.specWord = r.specWord;
    this.cliWord = r.cliWord;
    this.cliType = r.cliType != null ? r.cliType : r.kind.type();
    this.commaList = r.commaList;
    this.apply = r.apply;
    this.read = r.read;
  }

  /** The name in a sweep spec and the column of results.csv, e.g. {@code maxEvaluations}. */
  public String key() {
    return key;
  }

  /**
   * True if the option takes a comma-separated list ({@code --legacy pd-sign,energy-sum}), split by picocli (also
   * over repeated options); the value is the items joined by commas, as a spec writes it.
   */
  public boolean commaList() {
    return commaList;
  }

  /** The command-line option, e.g. {@code --max-evaluations}. */
  public String option() {
    return option;
  }

  public Kind kind() {
    return kind;
  }

  public Group group() {
    return group;
  }

  /** The option's parameter label ({@code N}); for a flag, its name in words ({@code IPOP}). */
  public String label() {
    return label;
  }

  /**
   * The setting's name in words, as the window shows it: a flag's label ({@code IPOP}), else the key in words
   * ({@code maxEvaluations}: {@code Max evaluations}).
   */
  public String title() {
    if (kind == Kind.FLAG) {
      return label;
    }
    String words = key.replaceAll("([A-Z])", " $1").toLowerCase(Locale.ROOT);
    return Character.toUpperCase(words.charAt(0)) + words.substring(1);
  }

  /**
   * The words of a row whose command-line value is an enum ({@code --strategy}): each constant's name in lower
   * case that {@link #convert} reads back as that constant ({@code hansen}, {@code commons}); empty for other rows.
   */
  public List<String> choices() {
    if (!converts() || !cliType.isEnum()) {
      return List.of();
    }
    List<String> words = new java.util.ArrayList<>();
    for (Object c : cliType.getEnumConstants()) {
      String w = ((Enum<?>) c).name().toLowerCase(Locale.ROOT);
      try {
        if (convert(w) == c) {
          words.add(w);
        }
      } catch (IllegalArgumentException e) {
        // a constant the command line names otherwise: not offered
      }
    }
    return List.copyOf(words);
  }

  /** The bounds of a number (every value for other kinds). */
  public Range range() {
    return range;
  }

  /** What the setting is, without its bounds and default. */
  public String help() {
    return help;
  }

  /** The setting that must be given with this one, or null. */
  public Setting needs() {
    return needs;
  }

  /** A value the setting accepts, in canonical text (tests and docs use it). */
  public String example() {
    return example;
  }

  /** The type of the command line's value (after a word's own conversion). */
  public Class<?> cliType() {
    return cliType;
  }

  /**
   * The default in words: the row's own text (e.g. {@code the experiment's}), else what {@link #read} gives for the
   * default settings of no experiment.
   */
  public String byDefault() {
    String value = byDefault != null ? byDefault
        : read(new Effective(SearchSettings.builder().seed(DEFAULT_SEED).build(),
            org.swim2d.control.EpisodeSettings.defaults(), 0));
    // An experiment's own "fluid" (docs/formats.md) replaces the default fluid's keys before any option does.
    return fluid() ? "the experiment's fluid, else " + value : value;
  }

  /** Whether this is a key of the fluid, which an experiment's own {@code fluid} may set. */
  public boolean fluid() {
    return this == DENSITY || this == DRAG || this == DRAG_EXPONENT || this == BUOYANCY || this == FLOW
        || this == LIFT;
  }

  /** The option's help: what it is, its bounds, its default. */
  public String description() {
    String bounds = kind == Kind.INT || kind == Kind.LONG || kind == Kind.NUMBER ? range.text() : "";
    return help + (bounds.isEmpty() ? "" : ", " + bounds) + " (default: " + byDefault() + ").";
  }

  /** The value a run uses, in canonical text, e.g. {@code 0.5}, {@code true}, {@code hansen}. */
  public String read(Effective e) {
    return read.apply(e);
  }

  /**
   * A command-line value as the search or episode takes it: a word converted ({@code --strategy}), a number
   * checked against the bounds; an {@link InputException} naming the option otherwise.
   */
  public Object check(Object value) {
    if (value instanceof Number n && kind != Kind.WORD) {
      String problem = range.problem(n.doubleValue());
      if (problem != null) {
        throw new InputException(option + " " + problem);
      }
    }
    return value;
  }

  /** A command-line word converted to its value (e.g. a strategy); an IllegalArgumentException if it is not one. */
  public Object convert(String text) {
    return cliWord == null ? text : cliWord.apply(text);
  }

  /** Whether the command line converts this row's words itself ({@link #convert}). */
  public boolean converts() {
    return cliWord != null;
  }

  void apply(Draft d, Object value) {
    apply.accept(d, check(value));
  }

  /**
   * One value of this setting from a sweep spec, checked and in canonical text (what folder names, options and
   * results.csv show); an {@link InputException} with the problem (the caller adds file and path).
   */
  public String parse(JsonNode v) {
    return switch (kind) {
      case INT, LONG -> {
        if (!v.isIntegralNumber() || !v.canConvertToLong()) {
          throw new InputException("expected an integer, was " + Messages.value(v.toString()));
        }
        long n = v.asLong();
        boolean unbounded = range.equals(Range.FINITE);
        if (!unbounded && (!range.contains(n) || (kind == Kind.INT && (n < Integer.MIN_VALUE || n > Integer.MAX_VALUE)))) {
          throw new InputException("must be " + range.text() + ", was " + n);
        }
        yield Long.toString(n);
      }
      case NUMBER -> {
        if (!v.isNumber() || !Double.isFinite(v.asDouble())) {
          throw new InputException("expected a finite number, was " + Messages.value(v.toString()));
        }
        String problem = range.problem(v.asDouble());
        if (problem != null) {
          throw new InputException(problem);
        }
        yield Numbers.format(v.asDouble());
      }
      case FLAG -> {
        if (!v.isBoolean()) {
          throw new InputException("expected true or false, was " + Messages.value(v.toString()));
        }
        yield Boolean.toString(v.asBoolean());
      }
      case WORD -> specWord.apply(v);
    };
  }

  /** The optimize command's arguments for one canonical value: a flag only when true. */
  public List<String> arguments(String value) {
    if (kind == Kind.FLAG) {
      return value.equals("true") ? List.of(option) : List.of();
    }
    return List.of(option, value);
  }

  /** The value in words, for figures and tables: {@code drag 0.5}, {@code IPOP}, {@code no IPOP}. */
  public String words(String value) {
    if (kind == Kind.FLAG) {
      return value.equals("true") ? label : "no " + label;
    }
    return key + " " + value;
  }

  /** The row whose spec key is {@code key}, or null. */
  public static Setting ofKey(String key) {
    for (Setting s : values()) {
      if (s.key.equals(key)) {
        return s;
      }
    }
    return null;
  }

  private static String strategy(JsonNode v) {
    String s = v.isTextual() ? v.asText().trim().toLowerCase(Locale.ROOT) : "";
    try {
      SearchSettings.Strategy.parse(s); // the optimizer's names: hansen (also original) and commons
      return s;
    } catch (IllegalArgumentException e) {
      throw new InputException("expected one of [\"hansen\", \"original\", \"commons\"], was "
          + Messages.value(v.toString()));
    }
  }

  private static String integration(JsonNode v) {
    try {
      return Integration.of(v.isTextual() ? v.asText() : "").key();
    } catch (IllegalArgumentException e) {
      throw new InputException("expected one of [\"explicit\", \"implicit\"], was " + Messages.value(v.toString()));
    }
  }

  private static String drive(JsonNode v) {
    try {
      return DriveUpdate.of(v.isTextual() ? v.asText() : "").key();
    } catch (IllegalArgumentException e) {
      throw new InputException("expected one of [\"held\", \"substep\"], was " + Messages.value(v.toString()));
    }
  }

  private static String legacy(JsonNode v) {
    if (!v.isTextual()) {
      throw new InputException("expected a string of comma-separated legacy switches, \"all\" or \"none\", was "
          + Messages.value(v.toString()));
    }
    return legacyText(Legacy.parse(v.asText()));
  }

  private static String legacyText(Set<Legacy> set) {
    return set.equals(EnumSet.allOf(Legacy.class)) ? "all" : Legacy.format(set);
  }

  private static Row row(String key, String option, Kind kind, Group group) {
    return new Row(key, option, kind, group);
  }

  /**
   * A row made from the fluid table's: its key, option, bounds and help are the {@link FluidSetting}'s, it sets and
   * reads the episode's fluid through it.
   */
  private static Row fluid(FluidSetting f) {
    Row r = row(f.key(), f.option(), f.kind() == FluidSetting.Kind.WORD ? Kind.WORD : Kind.NUMBER, Group.EPISODE)
        .help(f.help()).read(e -> f.kind() == FluidSetting.Kind.WORD ? f.text(e.episode().fluid())
            : Numbers.format(f.value(e.episode().fluid())));
    if (f.kind() == FluidSetting.Kind.WORD) {
      return r.apply((d, v) -> d.fluid = f.withText(d.fluid, v instanceof FluidModel m ? m.id() : (String) v));
    }
    double lo = f.min();
    double hi = f.max();
    r.range(lo == Double.NEGATIVE_INFINITY && hi == Double.POSITIVE_INFINITY ? Range.FINITE
        : hi == Double.POSITIVE_INFINITY ? Range.atLeast(lo) : Range.within(lo, hi));
    return r.apply((d, v) -> d.fluid = f.with(d.fluid, (Double) v));
  }

  private static String fluidModel(JsonNode v) {
    try {
      return FluidModel.parse(v.isTextual() ? v.asText() : "").id();
    } catch (IllegalArgumentException e) {
      throw new InputException("expected one of [" + FluidModel.names() + "], was " + Messages.value(v.toString()));
    }
  }

  /** A row being written: the constructor's arguments by name. */
  private static final class Row {
    final String key;
    final String option;
    final Kind kind;
    final Group group;
    String label;
    Range range = Range.FINITE;
    String help;
    String byDefault;
    String example;
    Setting needs;
    Function<JsonNode, String> specWord;
    Function<String, Object> cliWord;
    Class<?> cliType;
    boolean commaList;
    BiConsumer<Draft, Object> apply;
    Function<Effective, String> read;

    Row(String key, String option, Kind kind, Group group) {
      this.key = key;
      this.option = option;
      this.kind = kind;
      this.group = group;
    }

    Row label(String v) {
      label = v;
      return this;
    }

    Row range(Range v) {
      range = v;
      return this;
    }

    Row help(String v) {
      help = v;
      return this;
    }

    Row byDefault(String v) {
      byDefault = v;
      return this;
    }

    Row example(String v) {
      example = v;
      return this;
    }

    Row needs(Setting v) {
      needs = v;
      return this;
    }

    Row commaList() {
      commaList = true;
      return this;
    }

    Row word(Function<JsonNode, String> spec, Function<String, Object> cli, Class<?> type) {
      specWord = spec;
      cliWord = cli;
      cliType = type;
      return this;
    }

    Row apply(BiConsumer<Draft, Object> v) {
      apply = v;
      return this;
    }

    Row read(Function<Effective, String> v) {
      read = v;
      return this;
    }
  }
}
