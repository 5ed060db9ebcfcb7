package org.swim2d.search;

import java.util.List;
import java.util.Optional;

/**
 * An evolution strategy as an ask/tell machine (pycma's protocol): the caller owns the loop and evaluates the
 * candidates wherever it likes; the engine never calls the objective.
 *
 * {@snippet :
 * try (Engine es = strategy.start(plan, settings, n)) {
 *   while (es.stop().isEmpty()) {
 *     double[][] xs = es.ask();
 *     es.tell(values(xs));          // in the order asked, lower is better
 *   }
 *   es.finalCandidate().ifPresent(m -> es.tellFinal(value(m)));
 * }
 * }
 *
 * <p>{@link HansenCma} asks a whole generation at once; Commons Math's optimizer, which drives a loop of its own,
 * sits behind {@link CommonsCma} and asks one candidate at a time. Counters, mean and σ are to be read between
 * generations (after a {@link #tell} that returned true).
 *
 * @implNote Not thread-safe: one engine per restart, driven by one thread at a time.
 */
interface Engine extends AutoCloseable {
  /** n. */
  int dimension();

  /** λ, candidates per generation. */
  int population();

  /**
   * The next candidates to evaluate: a whole generation, or (an engine with a loop of its own) the next one. A
   * fresh array the caller may keep.
   *
   * @throws IllegalStateException if {@link #stop()} holds, or the last candidates were not told
   */
  double[][] ask();

  /**
   * The values of the candidates last asked, in their order (lower is better; finite).
   *
   * @return whether they completed a generation: always for an engine that asks whole generations; for one that
   *     asks one at a time, after its λ-th candidate (and after an initial guess it evaluates first, generation 0)
   */
  boolean tell(double[] values);

  /** The stop tests that hold, in the engine's order; empty while it runs on. */
  List<StopCondition> stop();

  /**
   * After the stop: a last candidate the engine wants evaluated and told by {@link #tellFinal} (Hansen's
   * 0.99.40 evaluates its final mean once, and it may become the best); empty if none, or once told.
   */
  default Optional<double[]> finalCandidate() {
    return Optional.empty();
  }

  /** The value of {@link #finalCandidate()}. */
  default void tellFinal(double value) {
    throw new IllegalStateException("this engine asks for no final candidate");
  }

  /** Complete generations told. */
  long iteration();

  /** Values told (an initial guess and a final candidate included). */
  long evaluations();

  /** σ: after {@link #ask()}, the step size those candidates were sampled with. */
  double sigma();

  /** The distribution mean m: after {@link #ask()}, the one those candidates were sampled around (a copy). */
  double[] mean();

  /** The lowest value told so far (NaN before any). */
  double bestValue();

  /** The vector of {@link #bestValue()} (a copy); null before any value. */
  double[] bestX();

  /**
   * Everything the engine holds between generations, as a value a checkpoint can keep and
   * {@link SearchSettings.Strategy#restore} continues bit for bit; empty for an engine whose state lives in a
   * loop of its own (Commons Math).
   */
  Optional<CmaState> state();

  /** Releases what the engine holds (the thread of an engine with a loop of its own); harmless twice. */
  @Override
  default void close() {}
}
