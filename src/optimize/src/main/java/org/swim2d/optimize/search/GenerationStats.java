package org.swim2d.optimize.search;

/**
 * One row of a run's history: the state of one restart after one generation. Generation 0 is the initial
 * guess alone (one evaluation); generation g >= 1 covers evaluations {@code 2 + (g-1)·λ .. 1 + g·λ}. The
 * ORIGINAL strategy evaluates no initial guess: it has no generation 0, g covers {@code (g-1)·λ + 1 .. g·λ},
 * and its last generation also the final mean.
 *
 * @param restart restart index k, from 0
 * @param generation generation within the restart, 0 for the initial guess
 * @param evaluations evaluations of this restart so far, the initial guess (ORIGINAL: the final mean) included
 * @param best best cost of this restart so far (after the non-finite penalty)
 * @param median median cost of this generation's λ offspring (the initial guess's cost for generation 0)
 * @param sigma step size this generation was sampled with (the initial sigma for generations 0 and 1)
 * @param elapsedSeconds wall time since the search started; informative only, never part of a result
 */
public record GenerationStats(
    int restart, int generation, long evaluations, double best, double median, double sigma,
    double elapsedSeconds) {}
