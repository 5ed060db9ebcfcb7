package org.swim2d.physics;

import java.util.Arrays;
import java.util.Objects;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.Fixture;

/**
 * The wet pieces of the fluid's last step, one per wet fixture: submerged polygon (world coordinates,
 * counter-clockwise), area, centroid and the buoyant force put there. Reused every step; grows only when a step
 * needs more room than any before.
 */
final class SubmergedPieces {
  private int count;
  private Body[] body = new Body[0];
  private Fixture[] fixture = new Fixture[0];
  private int[] firstVertex = new int[0];
  private int[] vertexCount = new int[0];
  private float[] area = new float[0];
  private float[] centroidX = new float[0];
  private float[] centroidY = new float[0];
  private float[] buoyancyY = new float[0];

  private int vertices;
  private float[] vertexX = new float[0];
  private float[] vertexY = new float[0];

  void clear() {
    count = 0;
    vertices = 0;
  }

  /** Makes room for {@code morePieces} pieces with {@code moreVertices} vertices in all, beyond the current ones. */
  void ensureRoom(int morePieces, int moreVertices) {
    reserve(count + morePieces, vertices + moreVertices);
  }

  /** Makes room for {@code pieces} pieces with {@code points} vertices in all. */
  void reserve(int pieces, int points) {
    if (pieces > body.length) {
      int grown = Math.max(pieces, 2 * body.length);
      body = Arrays.copyOf(body, grown);
      fixture = Arrays.copyOf(fixture, grown);
      firstVertex = Arrays.copyOf(firstVertex, grown);
      vertexCount = Arrays.copyOf(vertexCount, grown);
      area = Arrays.copyOf(area, grown);
      centroidX = Arrays.copyOf(centroidX, grown);
      centroidY = Arrays.copyOf(centroidY, grown);
      buoyancyY = Arrays.copyOf(buoyancyY, grown);
    }
    if (points > vertexX.length) {
      int grown = Math.max(points, 2 * vertexX.length);
      vertexX = Arrays.copyOf(vertexX, grown);
      vertexY = Arrays.copyOf(vertexY, grown);
    }
  }

  /** Records a piece whose polygon is the first {@code n} points of (x, y). */
  void add(Body b, Fixture f, double[] x, double[] y, int n, double a, double cx, double cy, float buoyancy) {
    body[count] = b;
    fixture[count] = f;
    firstVertex[count] = vertices;
    vertexCount[count] = n;
    area[count] = (float) a;
    centroidX[count] = (float) cx;
    centroidY[count] = (float) cy;
    buoyancyY[count] = buoyancy;
    for (int k = 0; k < n; k++) {
      vertexX[vertices + k] = (float) x[k];
      vertexY[vertices + k] = (float) y[k];
    }
    vertices += n;
    count++;
  }

  int count() {
    return count;
  }

  Body body(int i) {
    return body[Objects.checkIndex(i, count)];
  }

  Fixture fixture(int i) {
    return fixture[Objects.checkIndex(i, count)];
  }

  int vertexCount(int i) {
    return vertexCount[Objects.checkIndex(i, count)];
  }

  float vertexX(int i, int k) {
    return vertexX[vertexIndex(i, k)];
  }

  float vertexY(int i, int k) {
    return vertexY[vertexIndex(i, k)];
  }

  float area(int i) {
    return area[Objects.checkIndex(i, count)];
  }

  float centroidX(int i) {
    return centroidX[Objects.checkIndex(i, count)];
  }

  float centroidY(int i) {
    return centroidY[Objects.checkIndex(i, count)];
  }

  float buoyancyY(int i) {
    return buoyancyY[Objects.checkIndex(i, count)];
  }

  private int vertexIndex(int i, int k) {
    return firstVertex[Objects.checkIndex(i, count)] + Objects.checkIndex(k, vertexCount[i]);
  }
}
