package org.swim2d.optimize.cli;

import java.util.function.DoubleConsumer;
import org.swim2d.control.spec.Disturbance;

/**
 * The words of {@code --push T,JX,JY} and {@code --current VX,VY}, read the same way by follow and courses; each
 * command states which push times it takes.
 */
final class DisturbanceWords {
  private DisturbanceWords() {}

  /**
   * The disturbance the two words give ({@link Disturbance#NONE} without them); {@code checkPushAt} is handed the
   * push's time and throws an {@code InputException} for one the command cannot take.
   */
  static Disturbance of(String push, String current, DoubleConsumer checkPushAt) {
    Disturbance d = Disturbance.NONE;
    if (push != null) {
      double[] p = FollowCommand.numbers("--push", push, 3, "T,JX,JY: when (s) and the impulse (N s)");
      checkPushAt.accept(p[0]);
      d = d.and(Disturbance.push(p[0], p[1], p[2]));
    }
    if (current != null) {
      double[] c = FollowCommand.numbers("--current", current, 2, "VX,VY: the flow, m/s");
      d = d.and(Disturbance.current(c[0], c[1]));
    }
    return d;
  }
}
