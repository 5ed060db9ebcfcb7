package org.swim2d.search;

import java.util.List;

/**
 * The one extension point between evaluations and the values an engine is told: per generation, a transform from
 * {@link Evaluation}s (objective and constraint values) to the numbers the engine ranks, with state that adapts
 * between generations and goes into every checkpoint. This is where constraint handling belongs, e.g. an
 * augmented Lagrangian after Atamna, Auger and Hansen (2016, 2017) as pycma's {@code ConstrainedFitnessAL}:
 * {@code values} returns f + Σ (λ_i g_i + ω_i g_i² / 2) (or its clipped form) with the current multipliers λ and
 * penalty factors ω, and {@code update} adapts them from the generation. The default, {@link #IDENTITY}, tells the
 * objective values themselves, so an unconstrained run is the same bit for bit with or without this layer.
 *
 * <p>The best-ever vector of a search does not depend on the transform: it is chosen by
 * {@link Evaluation#ORDER} (feasible first), from the evaluations themselves.
 *
 * @implNote One instance per restart, used from that restart's thread only.
 */
interface ValueTransform {
  /** Tells f(x) itself; no state. */
  ValueTransform IDENTITY = new ValueTransform() {
    @Override
    public double[] values(List<Evaluation> evaluations) {
      double[] v = new double[evaluations.size()];
      for (int k = 0; k < v.length; k++) {
        v[k] = evaluations.get(k).value();
      }
      return v;
    }

    @Override
    public List<Double> state() {
      return List.of();
    }
  };

  /** Makes the transform of each restart, fresh or from a checkpoint. */
  interface Factory {
    /** {@link ValueTransform#IDENTITY} for every restart. */
    Factory IDENTITY = new Factory() {
      @Override
      public ValueTransform start(RestartPlan plan, int dimension) {
        return ValueTransform.IDENTITY;
      }

      @Override
      public ValueTransform restore(RestartPlan plan, int dimension, List<Double> state) {
        if (!state.isEmpty()) {
          throw new IllegalArgumentException("the identity transform has no state, the checkpoint holds "
              + state.size() + " numbers");
        }
        return ValueTransform.IDENTITY;
      }
    };

    /** The transform a restart starts with. */
    ValueTransform start(RestartPlan plan, int dimension);

    /**
     * The transform whose {@link ValueTransform#state()} a checkpoint holds, continuing exactly as it would have.
     *
     * @throws IllegalArgumentException if the state is not one of this factory's transforms
     */
    ValueTransform restore(RestartPlan plan, int dimension, List<Double> state);
  }

  /** A complete generation as the transform sees it after the engine was told: for {@link #update}. */
  record Generation(long generation, List<double[]> candidates, List<Evaluation> evaluations, double[] mean,
      double sigma) {
    public Generation {
      candidates = List.copyOf(candidates);
      evaluations = List.copyOf(evaluations);
      mean = mean.clone();
    }
  }

  /**
   * The values to tell the engine for the candidates of one ask (a generation, or Commons Math's single
   * candidate), in order; finite numbers. Evaluations come with their non-finite numbers already penalised.
   */
  double[] values(List<Evaluation> evaluations);

  /** After each complete generation was told: adapt the state (e.g. multipliers) from it. */
  default void update(Generation generation) {}

  /** The whole state as numbers that read back to the same bits (a checkpoint writes them); empty if none. */
  List<Double> state();
}
