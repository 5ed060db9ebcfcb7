/**
 * CMA-ES for a {@code double[] -> double} (or an objective with constraints), knowing nothing of swimmers, files
 * or command lines. This package is the module's one export; what is public here is its API, everything else is
 * package-private.
 *
 * <h2>The API</h2>
 *
 * <ul>
 *   <li><b>What is minimized:</b> {@link org.swim2d.search.Objective} (a cost) or {@link org.swim2d.search.Problem}
 *       (an {@link org.swim2d.search.Evaluation}: the objective value and the constraint values g &lt;= 0), both
 *       thread-safe and depending only on x.</li>
 *   <li><b>How:</b> {@link org.swim2d.search.SearchSettings} (made by its builder, which holds every default; its
 *       {@code Strategy} names the engine), run by {@link org.swim2d.search.CmaesSearch} on an
 *       {@link org.swim2d.search.EvaluationPool}, watched by a {@link org.swim2d.search.SearchListener},
 *       stopped by a {@link org.swim2d.search.Cancellation}, ended early by {@link org.swim2d.search.Enough} or
 *       {@link org.swim2d.search.Stagnation}; constraints through {@link org.swim2d.search.AugmentedLagrangian}.</li>
 *   <li><b>What it gives:</b> {@link org.swim2d.search.SearchResult}, one
 *       {@link org.swim2d.search.RestartResult} per restart (its {@link org.swim2d.search.StopReason} and best
 *       {@link org.swim2d.search.Incumbent}), {@link org.swim2d.search.GenerationStats} per generation (kept by a
 *       {@link org.swim2d.search.HistoryRecorder}), and each restart's plan ({@link org.swim2d.search.RestartPlan}).
 *   </li>
 *   <li><b>Checkpoints:</b> {@link org.swim2d.search.RestartState} after every generation (the engine's
 *       {@link org.swim2d.search.CmaState}, BIPOP's {@link org.swim2d.search.BipopState}), and
 *       {@link org.swim2d.search.ResumePoint} to continue from them, bit for bit.</li>
 *   <li><b>Hansen's engine on its own:</b> {@link org.swim2d.search.HansenCma} with
 *       {@link org.swim2d.search.CmaParameters}, {@link org.swim2d.search.CmaOptions} and
 *       {@link org.swim2d.search.JavaRandom} (the reference traces, the benchmarks), and
 *       {@link org.swim2d.search.CmaTrace} on a {@link org.swim2d.search.TestFunction} ({@code swim-optimize
 *       cma-trace}).</li>
 * </ul>
 *
 * <h2>Inside</h2>
 *
 * The extension points are package-private, since an extension lands in this package (docs/architecture.md, "Where
 * to add ... an engine"): an engine implements {@code Engine} (ask, tell, the typed {@code StopCondition}s with
 * their {@code StopCriterion}), becomes a constant of {@code SearchSettings.Strategy}; a restart strategy is a
 * {@code RestartStrategy} ({@code IndependentRestarts} with IPOP, {@code Bipop}); a constraint handler is a
 * {@code ValueTransform}. {@code RestartRun} drives every engine the same way; {@code CommonsCma} is Commons Math's
 * engine behind {@code Engine}.
 */
package org.swim2d.search;
