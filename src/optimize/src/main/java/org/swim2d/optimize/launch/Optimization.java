package org.swim2d.optimize.launch;

import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.time.ZonedDateTime;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.base.InputException;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.load.CharacterLibrary;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ExperimentSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.cost.Evaluator;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.optimize.progress.Progress;
import org.swim2d.optimize.progress.ProgressListener;
import org.swim2d.optimize.replay.Statistics;
import org.swim2d.optimize.run.CheckpointSlots;
import org.swim2d.optimize.run.ExperimentSearch;
import org.swim2d.optimize.run.FirstFeasible;
import org.swim2d.optimize.run.ResumedHistory;
import org.swim2d.optimize.run.RunDirectory;
import org.swim2d.optimize.run.RunInfo;
import org.swim2d.optimize.run.RunJournal;
import org.swim2d.optimize.run.RunJson;
import org.swim2d.optimize.run.RunOptions;
import org.swim2d.optimize.run.RunRecord;
import org.swim2d.optimize.run.RunSubject;
import org.swim2d.optimize.run.RunTimes;
import org.swim2d.optimize.run.SavedState;
import org.swim2d.optimize.run.StartChecks;
import org.swim2d.optimize.setting.PairSearch;
import org.swim2d.optimize.setting.Setting;
import org.swim2d.optimize.sweep.TaskState;
import org.swim2d.search.Cancellation;
import org.swim2d.search.CmaesSearch;
import org.swim2d.search.Evaluation;
import org.swim2d.search.EvaluationPool;
import org.swim2d.search.GenerationStats;
import org.swim2d.search.Problem;
import org.swim2d.search.RestartResult;
import org.swim2d.search.RestartState;
import org.swim2d.search.ResumePoint;
import org.swim2d.search.SearchListener;
import org.swim2d.search.SearchResult;
import org.swim2d.search.SearchSettings;

/**
 * One call of the optimizer, as an {@link OptimizationRequest} asks for it (the optimize command makes one from
 * its words and options): its character-experiment pairs ("jobs"), each checked completely before any
 * file is written, then run at once, each into its own run folder, all on one {@link EvaluationPool} of
 * {@code --threads} workers (pairs, restarts and the candidates of each generation share it).
 *
 * <p>A job's objective is one episode per candidate ({@link Evaluator}); a blown-up simulation returns +infinity,
 * which the search turns into its finite penalty and counts (run.json {@code penalisedEvaluations}). The run
 * folder is kept a checkpoint by a {@link RunJournal} (after every generation of the default engine, after every
 * restart of Commons), so a killed run resumes from where it was. Ctrl-C cancels every search through a
 * shutdown hook, which waits until the best-so-far is written: the same state a kill leaves, plus the summary.
 */
public final class Optimization {
  /** How long the shutdown hook waits for the best-so-far to be written. */
  private static final long WRITE_TIMEOUT_SECONDS = 120;

  /** Exit status of an interrupted run (128 + SIGINT). */
  public static final int INTERRUPTED = 130;

  /** One pair to optimize and everything decided about it before it runs. */
  public record Job(CharacterSpec character, ExperimentSpec experiment, String characterFile, EpisodeSettings episode,
      SearchSettings search, Path folder, ResumePoint resume, List<GenerationStats> history, RunTimes before,
      boolean resumed, String runJsonDigest, FirstFeasible firstFeasible) {
    public String label() {
      return character.id() + " " + experiment.name();
    }

    public RunRecord record() {
      return new RunRecord(character, experiment, characterFile, episode, search);
    }
  }

  /** What a job produced. */
  record Outcome(Job job, SearchResult result, EpisodeResult best, Evaluation told, RunTimes times,
      FirstFeasible firstFeasible) {}

  private final OptimizationRequest request;
  private final List<Job> jobs;
  private final int threads;

  private Optimization(OptimizationRequest request, List<Job> jobs, int threads) {
    this.request = request;
    this.jobs = jobs;
    this.threads = threads;
  }

  /** The jobs, as planned. */
  public List<Job> jobs() {
    return jobs;
  }

  /** The run {@code r} asks for, planned and checked ({@link #resume} or {@link #plan}); nothing is written yet. */
  public static Optimization of(OptimizationRequest r) {
    return r.resume() != null ? resume(r) : plan(r);
  }

  /** The jobs of {@code <character> [<experiment>...]}, validated; nothing is written yet. */
  public static Optimization plan(OptimizationRequest c) {
    EpisodeSettings episode = c.given().episode();
    int threads = c.threadCount();
    CharacterLibrary library = CharacterLibrary.locate();
    List<Targets.Target> targets = Targets.parse(library, c.targets(), episode.legacy());
    ZonedDateTime now = ZonedDateTime.now();
    Path runs = Paths.get("runs");
    List<Job> jobs = new ArrayList<>();
    List<Path> folders = new ArrayList<>();
    for (Targets.Target t : targets) {
      SearchSettings s = PairSearch.make(t.character(), t.experiment(), c.given(), c.maxSeconds(), threads);
      String label = t.character().id() + " " + t.experiment().name();
      EpisodeSettings own = c.given().episode(t.experiment()); // the experiment's own fluid, the options over it
      StartChecks.atLeastOneStep(t.experiment().seconds(), own, false, label);
      PairSearch.checkStart(t.character(), t.experiment(), c.given(), s);
      Path folder;
      if (c.out() == null) {
        folder = RunDirectory.defaultFolder(runs, t.character().id(),
            t.experiment().isDefault() ? null : t.experiment().name(), now);
      } else {
        folder = targets.size() == 1 ? c.out() : c.out().resolve(t.runName());
      }
      checkFreshFolder(folder);
      if (folders.contains(folder.toAbsolutePath().normalize())) {
        throw new InputException(folder + ": two pairs would write the same run folder");
      }
      folders.add(folder.toAbsolutePath().normalize());
      jobs.add(new Job(t.character(), t.experiment(), RunRecord.characterFile(t.character(), library),
          own, s, folder, ResumePoint.NONE, List.of(), null, false, null, null));
    }
    return new Optimization(c, jobs, threads);
  }

  /** The job of {@code --resume DIR}, rebuilt from DIR/run.json. */
  public static Optimization resume(OptimizationRequest c) {
    Path dir = c.resume();
    if (!Files.isDirectory(dir)) {
      throw new InputException(dir + ": not a folder (--resume takes a run folder)");
    }
    String digest = Files.exists(dir.resolve(RunDirectory.RUN_JSON)) ? RunJson.fileDigest(dir) : null;
    RunInfo info = RunJson.read(dir);
    Path json = dir.resolve(RunDirectory.RUN_JSON);
    if (!info.outcome().interrupted()) {
      throw new InputException(json + ": the run completed; there is nothing to resume (a finished run is never "
          + "overwritten)");
    }
    RunSubject subject = info.subject();
    EpisodeSettings episode = episodeFromOptions(json, subject.options());
    CharacterLibrary library = CharacterLibrary.locate();
    CharacterSpec character = library.load(subject.characterFile(), episode.legacy());
    if (!character.contentHash().equals(subject.characterHash())) {
      CharacterSpec builtIn = builtInOfTheRun(subject, episode);
      if (builtIn == null) {
        throw new InputException(notTheRunsCharacter(dir, subject, character, library, episode));
      }
      character = builtIn; // the run used the built-in file, which a characters/ here overrides: still the run's
    }
    ExperimentSpec experiment = character.experiment(subject.experiment());
    SearchSettings s = c.threads() == null ? info.settings()
        : info.settings().toBuilder().threads(c.threadCount()).build();
    check(s, character.layout().size());
    List<RestartResult> completed = info.outcome().completedRestarts();
    List<SavedState> saved = CheckpointSlots.read(dir, character.layout().size()).stream()
        .filter(st -> completed.stream().noneMatch(r -> r.restart() == st.state().restart())).toList();
    String identity = new RunRecord(character, experiment, subject.characterFile(), episode, s).identity();
    for (SavedState st : saved) {
      if (st.run() != null && !st.run().equals(identity)) {
        throw new InputException(dir.resolve(RunDirectory.STATE).resolve("restart-" + st.state().restart()
            + ".*.json") + ": a checkpoint of another run (its run digest " + brief(st.run()) + "..., this run's "
            + brief(identity) + "...: another character, experiment, setting or seed); remove it and --resume again "
            + "to run restart " + st.state().restart() + " from its seed (completed restarts are kept)");
      }
    }
    List<RestartState> states = saved.stream().map(SavedState::state).toList();
    List<GenerationStats> history = Files.exists(dir.resolve(RunDirectory.HISTORY))
        ? RunDirectory.readHistory(dir, s) : List.of();
    ResumePoint point = new ResumePoint(completed, states);
    Map<Integer, String> historySums = new java.util.HashMap<>();
    saved.forEach(st -> historySums.put(st.state().restart(), st.history()));
    ResumedHistory.check(dir, history, point, historySums);
    try {
      ExperimentSearch.search(new Evaluator(character, experiment, episode), s).check(point);
    } catch (IllegalArgumentException e) {
      throw new InputException(dir + ": " + e.getMessage() + " (a foreign or damaged checkpoint)");
    }
    Job job = new Job(character, experiment, subject.characterFile(), episode, s, dir, point, history,
        info.times(), true, digest, info.outcome().firstFeasible());
    return new Optimization(c, List.of(job), s.threads());
  }

  /**
   * The built-in character the run used, if it did and that file is still the run's (its hash); null otherwise.
   * A characters/ of the working directory may override it; the run names the file it used, so it resumes with it.
   */
  private static CharacterSpec builtInOfTheRun(RunSubject subject, EpisodeSettings episode) {
    String was = subject.characterSource();
    if (was == null || !was.startsWith(CharacterLibrary.BUILT_IN + ":")) {
      return null;
    }
    CharacterLibrary builtIn = new CharacterLibrary(CharacterLibrary.builtIn().map(List::of).orElse(List.of()));
    try {
      CharacterSpec c = builtIn.contains(subject.characterFile()) ? builtIn.load(subject.characterFile(),
          episode.legacy()) : null;
      return c != null && c.contentHash().equals(subject.characterHash()) ? c : null;
    } catch (InputException gone) {
      return null;
    }
  }

  /**
   * Why {@code --resume DIR} cannot use {@code now}, the file the run's character names from here: the run was
   * started where its ID named another file (say where, if that file is still the run's), or the file changed.
   */
  static String notTheRunsCharacter(Path dir, RunSubject subject, CharacterSpec now, CharacterLibrary library,
      EpisodeSettings episode) {
    String nowSource = RunRecord.source(now);
    String was = subject.characterSource();
    String hashes = " (hash " + brief(now.contentHash()) + "..., the run used " + brief(subject.characterHash())
        + "...)";
    if (was != null && !was.equals(nowSource)) {
      Path used = was.startsWith(CharacterLibrary.BUILT_IN + ":") ? null : Paths.get(was);
      boolean stillTheRuns = false;
      if (used != null && Files.isRegularFile(used)) {
        try {
          stillTheRuns = library.load(used.toString(), episode.legacy()).contentHash().equals(subject.characterHash());
        } catch (InputException unreadable) {
          stillTheRuns = false;
        }
      }
      if (stillTheRuns && used.getParent() != null && used.getParent().getFileName() != null
          && used.getParent().getFileName().toString().equals("characters") && used.getParent().getParent() != null) {
        return dir + ": run --resume from " + used.getParent().getParent() + " (cd there): the run used " + used
            + ", but from this working directory '" + subject.characterFile() + "' is " + nowSource + hashes;
      }
      return dir + ": the run used " + was + ", but from this working directory '" + subject.characterFile()
          + "' is " + nowSource + hashes + (stillTheRuns ? "; resume from a folder whose characters/ has that file"
              : "; that file is no longer the run's either, so its restarts are not comparable: start a new run");
    }
    String course = changedCourse(subject, now);
    if (course != null) {
      return course + " changed since the run in " + dir + " (the character file did not); its restarts are not "
          + "comparable: start a new run";
    }
    return now.source() + " changed since the run in " + dir + hashes + "; its restarts are not comparable: start a "
        + "new run" + (was == null ? " (or, if the run was started in another folder with a characters/ of its own, "
            + "--resume from there)" : "");
  }

  /**
   * The course path file of the run's experiment, in words with its two hashes, if it is what changed (run.json
   * records the path file's sha256); null if it is the same, or the run recorded none.
   */
  @SuppressWarnings("unchecked")
  private static String changedCourse(RunSubject subject, CharacterSpec now) {
    Object x = subject.options().get("experiment");
    Object recorded = x instanceof Map<?, ?> m ? m.get("path") : null;
    if (!(recorded instanceof Map<?, ?> path) || !(path.get("sha256") instanceof String then)) {
      return null;
    }
    ExperimentSpec e;
    try {
      e = now.experiment(subject.experiment());
    } catch (InputException gone) {
      return null;
    }
    if (!e.isCourse() || e.path().contentHash() == null || e.path().contentHash().equals(then)) {
      return null;
    }
    return "the course's path file " + e.path().source() + " (hash " + brief(then) + "... then, "
        + brief(e.path().contentHash()) + "... now)";
  }

  /** The start of a content hash, enough to tell two apart in a message. */
  private static String brief(String hash) {
    return hash == null ? "none" : hash.substring(0, Math.min(12, hash.length()));
  }

  /** Settings the search would reject (e.g. an IPOP population that overflows), as bad input. */
  private static void check(SearchSettings s, int dimension) {
    try {
      new CmaesSearch(s, dimension);
    } catch (IllegalArgumentException e) {
      throw new InputException(e.getMessage());
    }
  }

  /** A new run's folder: missing or empty (a sweep task's own files aside), never one with a user's files. */
  private static void checkFreshFolder(Path folder) {
    RunDirectory.checkFresh(folder, TaskState.BEFORE_THE_RUN);
  }

  /** How run.json names the character: its ID if it is in the library, else the file's absolute path. */
  /** The episode settings recorded in run.json's subject options. */
  static EpisodeSettings episodeFromOptions(Path json, Map<String, Object> options) {
    try {
      return RunOptions.episode(options);
    } catch (ClassCastException | IllegalArgumentException e) {
      throw new InputException(json + ": subject.options do not describe a fluid, hz and legacy switches ("
          + e.getMessage() + ")");
    }
  }

  /** Runs every job, printing to {@code out} and the progress to {@code err}; returns the exit status. */
  public int run(PrintWriter out, PrintStream err) {
    return run(out, err, SearchListener.NONE);
  }

  /**
   * Runs every job; {@code watcher} sees every search after the run folder's journal (after each generation's
   * checkpoint is handed to the writer). Returns the exit status: 0, or {@link #INTERRUPTED}.
   */
  public int run(PrintWriter out, PrintStream err, SearchListener watcher) {
    // ImageIO's default disk cache registers a shutdown hook per stream, which throws once Ctrl-C has started
    // the shutdown; convergence.png is small, so render it in memory.
    javax.imageio.ImageIO.setUseCache(false);
    List<Cancellation> cancellations = new ArrayList<>();
    for (int i = 0; i < jobs.size(); i++) {
      cancellations.add(new Cancellation());
    }
    CountDownLatch finished = new CountDownLatch(1);
    Thread hook = new Thread(() -> {
      cancellations.forEach(Cancellation::cancel);
      try {
        finished.await(WRITE_TIMEOUT_SECONDS, TimeUnit.SECONDS);
      } catch (InterruptedException ignored) {
        // the JVM is going down anyway
      }
    }, "swim-optimize-interrupt");
    Runtime.getRuntime().addShutdownHook(hook);
    try {
      if (!request.quiet()) {
        for (Job j : jobs) {
          out.println(header(j));
        }
        out.flush();
      }
      List<Outcome> outcomes;
      try (EvaluationPool pool = new EvaluationPool(threads)) {
        outcomes = runAll(cancellations, pool, err, watcher);
      }
      boolean interrupted = false;
      for (Outcome o : outcomes) {
        summary(out, o);
        interrupted |= o.result().interrupted();
      }
      out.flush();
      return interrupted ? INTERRUPTED : 0;
    } finally {
      finished.countDown();
      try {
        Runtime.getRuntime().removeShutdownHook(hook);
      } catch (IllegalStateException shuttingDown) {
        // the hook is running; it returns now that everything is written
      }
    }
  }

  private List<Outcome> runAll(List<Cancellation> cancellations, EvaluationPool pool, PrintStream err,
      SearchListener watcher) {
    if (jobs.size() == 1) {
      return List.of(runJob(jobs.get(0), cancellations.get(0), pool, err, watcher));
    }
    // One thread per pair waits for its search; the work itself runs on the pool.
    AtomicInteger count = new AtomicInteger();
    ExecutorService waiters = Executors.newFixedThreadPool(jobs.size(), r -> {
      Thread t = new Thread(r, "swim-optimize-job-" + count.getAndIncrement());
      t.setDaemon(true);
      return t;
    });
    try {
      List<Future<Outcome>> futures = new ArrayList<>();
      for (int i = 0; i < jobs.size(); i++) {
        Job job = jobs.get(i);
        Cancellation cancel = cancellations.get(i);
        futures.add(waiters.submit(() -> runJob(job, cancel, pool, err, watcher)));
      }
      List<Outcome> outcomes = new ArrayList<>();
      RuntimeException failure = null;
      for (Future<Outcome> f : futures) {
        try {
          outcomes.add(f.get());
        } catch (ExecutionException e) {
          cancellations.forEach(Cancellation::cancel);
          if (failure == null) {
            failure = e.getCause() instanceof RuntimeException r ? r : new IllegalStateException(e.getCause());
          }
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
          cancellations.forEach(Cancellation::cancel);
        }
      }
      if (failure != null) {
        throw failure;
      }
      return outcomes;
    } finally {
      waiters.shutdownNow();
    }
  }

  /** Runs one job into its run folder. */
  private Outcome runJob(Job job, Cancellation cancel, EvaluationPool pool, PrintStream stderr,
      SearchListener watcher) {
    Evaluator evaluator = new Evaluator(job.character(), job.experiment(), job.episode());
    Problem problem = ExperimentSearch.problem(evaluator);
    CmaesSearch search = ExperimentSearch.search(evaluator, job.search());
    RunDirectory dir = RunDirectory.create(job.folder());
    try (RunDirectory.Lock lock = dir.lock()) {
      // Checked again now that no other process can write the folder: one may have finished a run in it (or a
      // resume of it) between this command's planning and its lock.
      if (job.resumed()) {
        if (!RunJson.fileDigest(job.folder()).equals(job.runJsonDigest())) {
          throw new InputException(job.folder() + ": another swim-optimize wrote this run while this one started "
              + "(run.json changed); see its run.json, and --resume again if it is still interrupted");
        }
      } else {
        checkFreshFolder(job.folder());
      }
      dir.removeLeftovers(List.of()); // of writes a kill cut off before their rename
      RunTimes.Clock clock = RunTimes.start();
      int toRun = job.search().restarts() - job.resume().completed().size();
      SearchResult result;
      RunJournal journal = new RunJournal(dir, job.record(), evaluator, job.resume(), job.history(), job.before(),
          job.firstFeasible());
      try (ProgressListener progress = progress(job, toRun, stderr)) {
        result = search.run(problem, SearchListener.all(journal, progress, watcher), cancel, job.resume(), pool);
      } catch (RuntimeException e) {
        boolean recorded = journal.abort(e); // run.json: interrupted, not running, once this process has given up
        throw stopped(e, job.folder(), recorded);
      }
      RunTimes times = clock.stop();
      EpisodeResult best;
      try {
        best = journal.finish(result, job.label() + ", seed " + job.search().seed());
      } catch (UncheckedIOException e) {
        throw stopped(e, job.folder(), journal.abort(e));
      }
      return new Outcome(job, result, best, journal.told(), times, journal.firstFeasible());
    }
  }

  /**
   * A run stopped because a file could not be written (a full disk, a folder gone): one line saying so and how to
   * go on, for the command line's error policy to print (status 1, not an internal error); any other failure as
   * it is.
   */
  public static RuntimeException stopped(RuntimeException e, Path folder, boolean recorded) {
    if (!(e instanceof UncheckedIOException io)) {
      return e;
    }
    UncheckedIOException line = new UncheckedIOException(io.getMessage() + "; the run stopped with its last "
        + "checkpoint kept" + (recorded ? "" : " (run.json still says running: read as a run that was killed)")
        + ": make room and swim-optimize --resume " + folder, io.getCause());
    for (Throwable s : e.getSuppressed()) {
      line.addSuppressed(s);
    }
    return line;
  }

  private ProgressListener progress(Job job, int restarts, PrintStream stderr) {
    Progress.Mode mode = Progress.mode(request.quiet());
    PrintStream err = stderr;
    if (jobs.size() > 1 && mode != Progress.Mode.QUIET) {
      mode = Progress.Mode.PLAIN; // several bars at once would overwrite each other
      err = LinePrefixStream.wrap(err, "[" + job.character().runName(job.experiment()) + "] ");
    }
    // BIPOP's restarts are capped, not counted in advance: the bar then counts up to about ten of them.
    int shown = job.search().bipop() ? Math.min(restarts, 10) : restarts;
    SearchSettings s = job.search();
    long budget = s.maxEvaluations() > 0 ? s.maxEvaluations() / s.populationOf(0, job.character().layout().size())
        : Long.MAX_VALUE; // the first restart's generations under the budget
    return Progress.create(mode, job.label(), Math.max(1, shown), s.iterations(),
        (int) Math.max(1, Math.min(s.iterations(), budget)), err);
  }

  private String header(Job j) {
    SearchSettings s = j.search();
    int n = j.character().layout().size();
    String restarts = s.bipop() ? "BIPOP restarts" + (s.restarts() < Setting.MAX_RESTARTS ? " (at most "
        + s.restarts() + ")" : "") : s.restarts() == 1 ? "1 restart" : s.restarts() + " restarts"
        + (s.ipop() ? " (IPOP)" : "");
    if (s.maxEvaluations() > 0) {
      restarts += ", budget " + s.maxEvaluations() + " evaluations";
    }
    if (s.maxSeconds() > 0) {
      restarts += ", budget " + Numbers.brief(s.maxSeconds()) + " s";
    }
    return String.format(Locale.ROOT, "%s%s: %d parameters, population %d, %d iterations, %s, seed %d%s, "
            + "%d thread%s, stop cost %s, legacy %s -> %s", j.resumed() ? "resuming " : "", j.label(), n,
        s.populationOf(0, n), s.iterations(), restarts, s.seed(),
        !request.given().given(Setting.SEED) && !j.resumed() ? " (default)" : "", s.threads(), s.threads() == 1 ? "" : "s",
        Numbers.brief(s.stopCost()), Legacy.format(j.episode().legacy()), j.folder())
        + (s.strategy() == SearchSettings.Strategy.HANSEN ? "" : ", strategy " + s.strategy().name().toLowerCase(Locale.ROOT))
        + (j.resumed() ? resumedFrom(j.resume()) : "");
  }

  private static String resumedFrom(ResumePoint r) {
    String kept = " (" + r.completed().size() + " restart" + (r.completed().size() == 1 ? "" : "s") + " kept";
    String from = r.interrupted().stream()
        .map(s -> "restart " + s.restart() + " from generation " + s.engine().iteration())
        .collect(java.util.stream.Collectors.joining(", "));
    return kept + (from.isEmpty() ? "" : "; " + from) + ")";
  }

  /** ", feasible" or ", INFEASIBLE (violation v)": whether the best meets every requirement. */
  private static String feasibility(Evaluation best) {
    return best.feasible() ? ", feasible (every requirement holds)"
        : ", INFEASIBLE (total violation " + Numbers.brief(best.violation()) + ")";
  }

  private static void summary(PrintWriter out, Outcome o) {
    Job j = o.job();
    SearchResult r = o.result();
    out.println();
    if (r.best().isEmpty()) {
      out.println(j.label() + ": interrupted before any evaluation; run.json written to " + j.folder());
      return;
    }
    RestartResult w = r.best().get();
    boolean goals = j.experiment().hasGoals();
    int restarts = j.search().bipop() ? r.restarts().size() : j.search().restarts();
    // Restarts count from 0 (run.json, history.csv): "restart 0 of 1" read as if the one restart were not run.
    String which = restarts == 1 ? "restart 0, the only one" : "restart " + w.restart() + " of " + restarts
        + " (0 to " + (restarts - 1) + ")";
    out.printf(Locale.ROOT, "%s: %sbest %s %s%s (%s, seed %d; %d evaluations%s; %.1f s)%n",
        j.label(), r.interrupted() ? "INTERRUPTED, best so far: " : "", goals ? "objective" : "cost",
        Numbers.brief(w.bestCost()), goals ? feasibility(w.best()) : "", which, j.search().seed(), r.evaluations(),
        r.penalised() > 0 ? ", " + Progress.causes(r.penalised(), r.undefined(), r.causes()) + " (penalty "
            + Numbers.brief(CmaesSearch.NON_FINITE_PENALTY)
            + ")" : "", o.times().wallSeconds());
    if (goals) {
      FirstFeasible f = o.firstFeasible();
      out.println(f == null ? "  the requirements never all held"
          : String.format(Locale.ROOT, "  the requirements first all held after %d evaluations, %.1f s (restart %d, "
              + "generation %d)", f.evaluations(), f.seconds(), f.restart(), f.generation()));
    }
    if (goals && !w.best().feasible()) {
      double[] x = w.bestX().stream().mapToDouble(Double::doubleValue).toArray();
      Infeasibility.explain(o.best(), j.character(), x, j.episode()).forEach(out::println);
    }
    // Like with like: for requirements the search was told the worse of the run's step and half of it (StepCheck).
    double replayed = goals ? o.told().value() : o.best().cost();
    if (replayed != w.bestCost() && !(goals && w.bestCost() == CmaesSearch.NON_FINITE_PENALTY)) {
      out.println("  WARNING: replaying the best vector gave " + (goals ? "objective " : "cost ") + replayed
          + ", the search saw " + w.bestCost() + " (evaluations should be deterministic)");
    }
    if (goals && o.told().value() > o.best().objective()) {
      out.println("  objective " + Numbers.brief(o.best().objective()) + " at this step, "
          + Numbers.brief(o.told().value()) + " at half of it (the step check tells the search the worse)");
    }
    Statistics.print(out, o.best(), o.best().steps() / j.episode().world().hz());
    out.println("  wrote " + j.folder().resolve(RunDirectory.PARAMS) + " (and history.csv, run.json, "
        + "convergence.png)");
    if (r.interrupted()) {
      out.println("  continue with: swim-optimize --resume " + j.folder());
    }
  }
}
