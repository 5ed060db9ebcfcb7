package org.swim2d.search;

/**
 * What ended a restart, as data: each criterion names the test (after pycma's {@code stop()} keys) and the
 * {@link StopReason} a run folder records for it. A {@link StopCondition} pairs one with its threshold.
 */
enum StopCriterion {
  /** "Fitness": the best value of a generation (Commons: the best so far) at most the target; the stop cost. */
  TARGET_VALUE("ftarget", StopReason.STOP_COST),
  /** "MaxIter": the generation cap. */
  MAX_ITERATIONS("maxiter", StopReason.ITERATIONS),
  /** "TolFun": the range of the recent generation-best values and of this generation's values. */
  TOL_FUN("tolfun", StopReason.CONVERGED),
  /** "TolFunHist": the range of the recent generation-best values alone. */
  TOL_FUN_HIST("tolfunhist", StopReason.CONVERGED),
  /** "TolX": every standard deviation and σ·|p_c| below the threshold. */
  TOL_X("tolx", StopReason.CONVERGED),
  /** "TolUpX": a standard deviation grew beyond the threshold times σ_0. */
  TOL_UP_X("tolupx", StopReason.CONVERGED),
  /** "NoEffectAxis": a step of 0.1 σ along a principal axis leaves the mean unchanged; the value is the axis. */
  NO_EFFECT_AXIS("noeffectaxis", StopReason.CONVERGED),
  /** "NoEffectCoordinate": a step of 0.2 σ in a coordinate leaves the mean unchanged; the value is the coordinate. */
  NO_EFFECT_COORDINATE("noeffectcoord", StopReason.CONVERGED),
  /** "ConditionNumber": cond(C) above the threshold (1e14), or an eigenvalue at most 0 (threshold 0). */
  CONDITION_NUMBER("conditioncov", StopReason.CONVERGED),
  /** One of Commons Math's own tests (TolX, TolUpX, TolFun, TolHistFun, condition number), which it does not name. */
  ENGINE_CONVERGED("converged", StopReason.CONVERGED),
  /** The search's: its restart's best value stagnates ({@link Stagnation}); the value is G. */
  STAGNATION("tolstagnation", StopReason.CONVERGED),
  /** The search's budget of evaluations is used; the value is the budget. Ends the search. */
  MAX_EVALUATIONS("maxfevals", StopReason.BUDGET),
  /** The search's wall-time budget is used (not reproducible); the value is in seconds. Ends the search. */
  TIMEOUT("timeout", StopReason.BUDGET),
  /** The search's {@link Enough} predicate holds. Ends the search. */
  ENOUGH("enough", StopReason.ENOUGH);

  private final String key;
  private final StopReason reason;

  StopCriterion(String key, StopReason reason) {
    this.key = key;
    this.reason = reason;
  }

  /** pycma's name of the test, e.g. {@code tolfun}. */
  public String key() {
    return key;
  }

  /** What a run folder records when this criterion ends a restart. */
  public StopReason reason() {
    return reason;
  }
}
