package org.swim2d.optimize.run;

import java.util.Objects;
import org.swim2d.search.RestartState;

/**
 * A restart's checkpoint as a state file holds it: the state, and the sum of the restart's history rows up to that
 * generation ({@link Digests}), by which a resume tells that history.csv still holds the rows the state came
 * after.
 *
 * @param state the restart's state after a complete generation
 * @param history {@code sha256:...} of its rows 1..g as history.csv writes them; null in checkpoints written before the sums were kept
 *     (all of {@link CheckpointSlots#FORMAT_1}, and format 2 files of earlier versions)
 * @param run {@code sha256:...} of the identity of the run that wrote it ({@link RunRecord#identity()}), so a
 *     resume refuses a checkpoint of another run; null in checkpoints written before it was kept
 */
public record SavedState(RestartState state, String history, String run) {
  public SavedState {
    Objects.requireNonNull(state, "state");
  }

  /** A checkpoint not tied to a run (tests, and files written before the identity was kept). */
  public SavedState(RestartState state, String history) {
    this(state, history, null);
  }
}
