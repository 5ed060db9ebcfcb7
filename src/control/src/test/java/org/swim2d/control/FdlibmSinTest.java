package org.swim2d.control;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The Java fdlibm sine and the fast angle wrap give StrictMath's bits exactly. */
class FdlibmSinTest {
  private static final double[] SPECIAL = {
      0.0, -0.0, Double.MIN_VALUE, -Double.MIN_VALUE, 1e-300, -1e-9, 0x1p-27, Math.PI / 4, Math.nextUp(Math.PI / 4),
      Math.PI / 2, -Math.PI / 2, 3 * Math.PI / 4, Math.PI, -Math.PI, Math.nextDown(Math.PI), Math.nextUp(Math.PI),
      2 * Math.PI, -2 * Math.PI, 3 * Math.PI, Math.nextUp(3 * Math.PI), Math.nextDown(3 * Math.PI), 4 * Math.PI,
      -4 * Math.PI, Math.nextUp(4 * Math.PI), 1e5, 823549.6654, 0x1p19 * Math.PI / 2, Math.nextUp(0x1p19 * Math.PI / 2),
      1e300, Double.MAX_VALUE, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NaN};

  private static double sample(SplittableRandom r, long i) {
    switch ((int) (i % 6)) {
      case 0:
        return (r.nextDouble() - 0.5) * 20;
      case 1:
        return (r.nextDouble() - 0.5) * 2000;
      case 2:
        return Double.longBitsToDouble(r.nextLong());
      case 3: { // next to multiples of pi/2, where the reduction needs its second and third rounds
        double k = r.nextInt(-200000, 200000) * (Math.PI / 2);
        return Double.longBitsToDouble(Double.doubleToRawLongBits(k) + r.nextInt(-3, 4));
      }
      case 4:
        return (r.nextDouble() - 0.5) * 3.3e6;
      default:
        return (r.nextDouble() - 0.5) * 1e-6;
    }
  }

  private static void assertSameBits(double expected, double actual, double x) {
    assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(actual), () -> "x = " + x);
  }

  @Test
  void sinIsStrictMathSin() {
    for (double x : SPECIAL) {
      assertSameBits(StrictMath.sin(x), FdlibmSin.sin(x), x);
      assertSameBits(StrictMath.sin(-x), FdlibmSin.sin(-x), -x);
    }
    SplittableRandom r = new SplittableRandom(42);
    for (long i = 0; i < 3_000_000; i++) {
      double x = sample(r, i);
      assertSameBits(StrictMath.sin(x), FdlibmSin.sin(x), x);
    }
  }

  @Test
  void wrapIsStrictMathIeeeRemainder() {
    for (double x : SPECIAL) {
      for (double v : new double[] {x, -x, x / 2, x * 3 / 2}) {
        assertSameBits(StrictMath.IEEEremainder(v, Angles.TWO_PI), Angles.wrap(v), v);
      }
    }
    SplittableRandom r = new SplittableRandom(7);
    for (long i = 0; i < 3_000_000; i++) {
      double x = i % 2 == 0 ? (r.nextDouble() - 0.5) * 30 : sample(r, i);
      if (i % 5 == 0) { // a few ulps from multiples of pi
        double k = r.nextInt(-6, 7) * Math.PI;
        x = Double.longBitsToDouble(Double.doubleToRawLongBits(k) + r.nextInt(-2, 3));
      }
      assertSameBits(StrictMath.IEEEremainder(x, Angles.TWO_PI), Angles.wrap(x), x);
    }
  }
}
