package org.swim2d.control;

import java.util.ArrayList;
import java.util.List;
import org.swim2d.control.spec.BodyPlan;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ImpossibleBodyException;
import org.swim2d.physics.DriveUpdate;
import org.swim2d.physics.SwimWorld;

/**
 * One simulated episode: a fresh world with one or more characters, stepped at a fixed control step dt in the
 * original's order of operations (docs/original.md section 1):
 *
 * <ol>
 *   <li>fluid forces (buoyancy and drag) from the current state;
 *   <li>each character's controllers apply their torques at character time t = k dt, starting at 0;
 *   <li>the world step (dt, 8 velocity and 3 position iterations);
 *   <li>observers sample the state after the step (what the cost sees).
 * </ol>
 *
 * With {@code substeps} n > 1 ({@link org.swim2d.physics.WorldSettings}) steps 1 to 3 run n times per control step
 * with a physics step h = dt / n: the fluid forces from each physics step's state, the controllers' torques held
 * over the control step (applied again each physics step, since JBox2D clears them; a servo keeps its commanded
 * speed) or, in a world of {@link DriveUpdate#SUBSTEP} drive, computed again at each sub-step k for time t + k h
 * ({@link Swimmer#redrive}), the world step of h. The swimmers total energy and work over the physics steps and the {@link
 * PhysicsObserver}s see each; the {@link StepObserver}s see the control step.
 *
 * The same inputs give bit-identical results: every episode builds its own world, and the per-step path uses
 * StrictMath and no shared state. An episode whose state becomes non-finite, runs away, tears a joint apart, hits
 * JBox2D's per-step caps or gains energy from nowhere (checked after every physics step: {@link BlowUpDetector})
 * stops and reports {@link #blownUp()} and its {@link #blowUp() cause}; it never throws.
 */
public final class Episode {
  /** A body farther than this from the origin (m) counts as a blown-up simulation. */
  public static final double RUNAWAY_DISTANCE = 1e5;

  /** A character and its parameter vector. */
  public record Entry(CharacterSpec spec, double[] params) {}

  private final EpisodeSettings settings;
  private final SwimWorld world;
  private final Swimmer[] swimmers;
  private final List<StepObserver> observers = new ArrayList<>();
  private StepObserver[] observerArray = new StepObserver[0];
  private PhysicsObserver[] physicsObservers = new PhysicsObserver[0];
  private int substep;

  private long steps;
  private long stepsAtBase;
  private double timeAtBase;
  private double time;
  private BlowUp blowUp;
  private boolean stopped; // a PhysicsObserver said the simulation blew up
  private BlowUp tolerated;
  private final int[] ending;

  /**
   * Builds the world and its characters.
   *
   * @throws ImpossibleBodyException if a vector's body cannot be built; thrown before any world exists, so nothing
   *     is left half-made
   */
  public Episode(EpisodeSettings settings, List<Entry> entries) {
    BodyPlan[] plans = new BodyPlan[entries.size()];
    for (int i = 0; i < plans.length; i++) {
      Entry e = entries.get(i);
      plans[i] = e.spec().forLegacy(settings.legacy()).bodyPlan(e.params());
    }
    this.settings = settings;
    this.world = new SwimWorld(settings.world(), settings.fluid());
    this.swimmers = new Swimmer[entries.size()];
    this.ending = new int[entries.size()];
    java.util.Arrays.fill(ending, BlowUp.ALL);
    for (int i = 0; i < swimmers.length; i++) {
      Entry e = entries.get(i);
      swimmers[i] = Swimmer.build(world, e.spec(), plans[i], e.params(), settings.legacy(), 0);
    }
  }

  public static Episode of(CharacterSpec spec, double[] params, EpisodeSettings settings) {
    return new Episode(settings, List.of(new Entry(spec, params)));
  }

  /** Number of steps of length {@code dt} in {@code seconds} (600 for 10 s at 60 Hz). */
  public static long stepsFor(double seconds, double dt) {
    return Math.round(seconds / dt);
  }

  public Episode observe(StepObserver o) {
    observers.add(o);
    observerArray = observers.toArray(new StepObserver[0]);
    return this;
  }

  /** Adds an observer of every physics step (see {@link PhysicsObserver}). */
  public Episode observePhysics(PhysicsObserver o) {
    PhysicsObserver[] a = java.util.Arrays.copyOf(physicsObservers, physicsObservers.length + 1);
    a[a.length - 1] = java.util.Objects.requireNonNull(o, "observer");
    physicsObservers = a;
    return this;
  }

  /**
   * Which causes end this episode as blown up, a set of {@link BlowUp#bit}s, for every swimmer (every cause unless
   * told otherwise; an experiment of eq.-9 weights keeps the original's, {@link BlowUp#ORIGINAL}). The others are
   * only noted ({@link #tolerated}). Non-finite and runaway states always end it.
   */
  public Episode endOn(int causes) {
    for (int i = 0; i < ending.length; i++) {
      endOn(i, causes);
    }
    return this;
  }

  /** As {@link #endOn(int)} for swimmer {@code i} alone (a scene of characters of several experiments). */
  public Episode endOn(int i, int causes) {
    if ((causes & ~BlowUp.ALL) != 0) {
      throw new IllegalArgumentException("unknown blow-up causes " + Integer.toBinaryString(causes));
    }
    ending[i] = causes | BlowUp.ORIGINAL;
    return this;
  }

  /**
   * Advances one control step (its physics sub-steps); returns false (and does nothing) once the simulation has blown
   * up.
   */
  public boolean step() {
    if (blownUp()) {
      return false;
    }
    int n = world.substeps();
    double h = world.physicsDt();
    boolean redrive = world.settings().drive() == DriveUpdate.SUBSTEP; // only read when n > 1
    for (int k = 0; k < n; k++) {
      substep = k;
      world.applyFluidForces();
      if (k == 0) {
        for (Swimmer s : swimmers) {
          s.actuate(time);
        }
        for (StepObserver o : observerArray) {
          o.beforeStep(this);
        }
      } else if (redrive) {
        double t = time + k * h;
        for (Swimmer s : swimmers) {
          s.redrive(t);
        }
      } else {
        for (Swimmer s : swimmers) {
          s.reapply();
        }
      }
      for (PhysicsObserver p : physicsObservers) {
        p.beforePhysicsStep(this);
      }
      for (Swimmer s : swimmers) {
        s.blowUps().before();
      }
      world.stepWorld();
      for (Swimmer s : swimmers) {
        s.sense(h);
      }
      if (!checked(h)) {
        steps++; // the step that blew up counts, as it always did
        time = timeAtBase + (steps - stepsAtBase) * world.dt();
        return false;
      }
      for (PhysicsObserver p : physicsObservers) {
        if (!p.afterPhysicsStep(this)) {
          stopped = true;
          return false;
        }
      }
    }
    steps++;
    time = timeAtBase + (steps - stepsAtBase) * world.dt();
    for (StepObserver o : observerArray) {
      o.afterStep(this);
    }
    return true;
  }

  /** The blow-up detectors after a physics step of {@code h} s: false (and the cause kept) if one ends the episode. */
  private boolean checked(double h) {
    for (int i = 0; i < swimmers.length; i++) {
      int causes = swimmers[i].blowUps().after(h);
      if ((causes & ending[i]) != 0) {
        blowUp = BlowUp.first(causes & ending[i]);
        return false;
      }
      if (causes != 0 && tolerated == null) {
        tolerated = BlowUp.first(causes);
      }
    }
    return true;
  }

  /** Runs {@code n} steps or until the simulation blows up; returns true if all ran. */
  public boolean run(long n) {
    for (long i = 0; i < n; i++) {
      if (!step()) {
        return false;
      }
    }
    return true;
  }

  /** Runs for {@code seconds} of simulated time at the world's dt. */
  public boolean runFor(double seconds) {
    return run(stepsFor(seconds, world.dt()));
  }

  /**
   * Changes how the world steps (the GUI's Hz and iterations). Time keeps counting from where it is, so a change
   * of dt does not make the controllers jump.
   */
  public void setWorldSettings(org.swim2d.physics.WorldSettings s) {
    stepsAtBase = steps;
    timeAtBase = time;
    world.setSettings(s);
  }

  /**
   * Ends the episode and lets the next one built on this thread reuse its JBox2D world ({@link
   * SwimWorld#release}); call it once every result has been read from the bodies. Stepping afterwards throws.
   */
  public void release() {
    world.release();
  }

  public EpisodeSettings settings() {
    return settings;
  }

  public SwimWorld world() {
    return world;
  }

  public int swimmerCount() {
    return swimmers.length;
  }

  public Swimmer swimmer(int i) {
    return swimmers[i];
  }

  /** The first (for the optimizer, the only) character. */
  public Swimmer swimmer() {
    return swimmers[0];
  }

  /** Steps taken. */
  public long steps() {
    return steps;
  }

  /** Simulated time reached, s. */
  public double time() {
    return time;
  }

  /** The control step, s. */
  public double dt() {
    return world.dt();
  }

  /** The physics step, s: dt / substeps. */
  public double physicsDt() {
    return world.physicsDt();
  }

  /** The physics step being taken (0 to substeps - 1) while {@link PhysicsObserver}s run; the last one after. */
  public int substep() {
    return substep;
  }

  /** Whether the simulation blew up (the detector's {@link #blowUp() cause}, or a physics observer said so). */
  public boolean blownUp() {
    return blowUp != null || stopped;
  }

  /** Why the simulation blew up ({@link BlowUpDetector}), or null while it has not (or an observer stopped it). */
  public BlowUp blowUp() {
    return blowUp;
  }

  /**
   * The first cause seen that does not end this episode ({@link #endOn}): what the detector would have called a
   * blow-up under every rule; null if none was seen.
   */
  public BlowUp tolerated() {
    return tolerated;
  }
}
