package org.swim2d.physics;

import java.util.Arrays;
import java.util.Objects;

/**
 * A reusable list of (point, force) pairs in world coordinates: what the fluid applied in its last step, kept for
 * drawing and tests. Grows only when asked for more room than it has, so a steady simulation allocates nothing.
 */
final class ForceSamples {
  private int count;
  private float[] pointX = new float[0];
  private float[] pointY = new float[0];
  private float[] forceX = new float[0];
  private float[] forceY = new float[0];

  void clear() {
    count = 0;
  }

  /** Makes room for {@code more} samples beyond the current count. */
  void ensureRoom(int more) {
    reserve(count + more);
  }

  /** Makes room for {@code capacity} samples in all. */
  void reserve(int capacity) {
    if (capacity > pointX.length) {
      int grown = Math.max(capacity, 2 * pointX.length);
      pointX = Arrays.copyOf(pointX, grown);
      pointY = Arrays.copyOf(pointY, grown);
      forceX = Arrays.copyOf(forceX, grown);
      forceY = Arrays.copyOf(forceY, grown);
    }
  }

  void add(float px, float py, float fx, float fy) {
    pointX[count] = px;
    pointY[count] = py;
    forceX[count] = fx;
    forceY[count] = fy;
    count++;
  }

  int count() {
    return count;
  }

  float pointX(int i) {
    return pointX[Objects.checkIndex(i, count)];
  }

  float pointY(int i) {
    return pointY[Objects.checkIndex(i, count)];
  }

  float forceX(int i) {
    return forceX[Objects.checkIndex(i, count)];
  }

  float forceY(int i) {
    return forceY[Objects.checkIndex(i, count)];
  }
}
