/*
 * The algorithm and constants are fdlibm 5.3's (s_sin.c, k_sin.c, k_cos.c, e_rem_pio2.c):
 *
 * Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
 *
 * Developed at SunSoft, a Sun Microsystems, Inc. business.
 * Permission to use, copy, modify, and distribute this
 * software is freely granted, provided that this notice
 * is preserved.
 */
package org.swim2d.control;

/**
 * {@code StrictMath.sin} in Java: the same fdlibm algorithm, so the same bits, without the JNI call JDK 17 makes
 * for it (about 1.5x faster here; the controllers call it twice per sine joint and step). Arguments beyond
 * 2^19 pi/2 in magnitude, which need fdlibm's multi-word reduction, go to {@code StrictMath.sin} itself.
 * {@code FdlibmSinTest} compares the two on millions of arguments.
 */
final class FdlibmSin {
  private FdlibmSin() {}

  private static final double S1 = -1.66666666666666324348e-01;
  private static final double S2 = 8.33333333332248946124e-03;
  private static final double S3 = -1.98412698298579493134e-04;
  private static final double S4 = 2.75573137070700676789e-06;
  private static final double S5 = -2.50507602534068634195e-08;
  private static final double S6 = 1.58969099521155010221e-10;

  private static final double C1 = 4.16666666666666019037e-02;
  private static final double C2 = -1.38888888888741095749e-03;
  private static final double C3 = 2.48015872894767294178e-05;
  private static final double C4 = -2.75573143513906633035e-07;
  private static final double C5 = 2.08757232129817482790e-09;
  private static final double C6 = -1.13596475577881948265e-11;

  private static final double INV_PIO2 = 6.36619772367581382433e-01;
  private static final double PIO2_1 = 1.57079632673412561417e+00;
  private static final double PIO2_1T = 6.07710050650619224932e-11;
  private static final double PIO2_2 = 6.07710050630396597660e-11;
  private static final double PIO2_2T = 2.02226624879595063154e-21;
  private static final double PIO2_3 = 2.02226624871116645580e-21;
  private static final double PIO2_3T = 8.47842766036889956997e-32;

  /** High words of n pi/2, n = 1..32 (e_rem_pio2.c). */
  private static final int[] NPIO2_HW = {
      0x3FF921FB, 0x400921FB, 0x4012D97C, 0x401921FB, 0x401F6A7A, 0x4022D97C,
      0x4025FDBB, 0x402921FB, 0x402C463A, 0x402F6A7A, 0x4031475C, 0x4032D97C,
      0x40346B9C, 0x4035FDBB, 0x40378FDB, 0x403921FB, 0x403AB41B, 0x403C463A,
      0x403DD85A, 0x403F6A7A, 0x40407E4C, 0x4041475C, 0x4042106C, 0x4042D97C,
      0x4043A28C, 0x40446B9C, 0x404534AC, 0x4045FDBB, 0x4046C6CB, 0x40478FDB,
      0x404858EB, 0x404921FB,
  };

  private static int high(double x) {
    return (int) (Double.doubleToRawLongBits(x) >>> 32);
  }

  /** Bit for bit {@code StrictMath.sin(x)}. */
  static double sin(double x) {
    int ix = high(x) & 0x7fffffff;
    if (ix <= 0x3fe921fb) { // |x| ~< pi/4
      return kernelSin(x, 0.0, false);
    }
    if (ix >= 0x7ff00000 || ix > 0x413921fb) { // NaN, infinity, or beyond the medium range
      return StrictMath.sin(x);
    }
    // __ieee754_rem_pio2 for |x| in (pi/4, 2^19 pi/2]: x = n pi/2 + (y0 + y1).
    int hx = high(x);
    int n;
    double y0;
    double y1;
    if (ix < 0x4002d97c) { // |x| < 3 pi/4: n = +-1
      if (hx > 0) {
        double z = x - PIO2_1;
        if (ix != 0x3ff921fb) {
          y0 = z - PIO2_1T;
          y1 = (z - y0) - PIO2_1T;
        } else {
          z -= PIO2_2;
          y0 = z - PIO2_2T;
          y1 = (z - y0) - PIO2_2T;
        }
        n = 1;
      } else {
        double z = x + PIO2_1;
        if (ix != 0x3ff921fb) {
          y0 = z + PIO2_1T;
          y1 = (z - y0) + PIO2_1T;
        } else {
          z += PIO2_2;
          y0 = z + PIO2_2T;
          y1 = (z - y0) + PIO2_2T;
        }
        n = -1;
      }
    } else {
      double t = Math.abs(x);
      n = (int) (t * INV_PIO2 + 0.5);
      double fn = n;
      double r = t - fn * PIO2_1;
      double w = fn * PIO2_1T;
      if (n < 32 && ix != NPIO2_HW[n - 1]) {
        y0 = r - w;
      } else {
        int j = ix >> 20;
        y0 = r - w;
        int i = j - ((high(y0) >> 20) & 0x7ff);
        if (i > 16) { // second iteration, good to 118 bits
          t = r;
          w = fn * PIO2_2;
          r = t - w;
          w = fn * PIO2_2T - ((t - r) - w);
          y0 = r - w;
          i = j - ((high(y0) >> 20) & 0x7ff);
          if (i > 49) { // third iteration, 151 bits
            t = r;
            w = fn * PIO2_3;
            r = t - w;
            w = fn * PIO2_3T - ((t - r) - w);
            y0 = r - w;
          }
        }
      }
      y1 = (r - y0) - w;
      if (hx < 0) {
        y0 = -y0;
        y1 = -y1;
        n = -n;
      }
    }
    switch (n & 3) {
      case 0:
        return kernelSin(y0, y1, true);
      case 1:
        return kernelCos(y0, y1);
      case 2:
        return -kernelSin(y0, y1, true);
      default:
        return -kernelCos(y0, y1);
    }
  }

  /** k_sin.c: sin on [-pi/4, pi/4], x + y the argument with tail y (used when {@code tail}). */
  private static double kernelSin(double x, double y, boolean tail) {
    int ix = high(x) & 0x7fffffff;
    if (ix < 0x3e400000 && (int) x == 0) { // |x| < 2^-27
      return x;
    }
    double z = x * x;
    double v = z * x;
    double r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    if (!tail) {
      return x + v * (S1 + z * r);
    }
    return x - ((z * (0.5 * y - v * r) - y) - v * S1);
  }

  /** k_cos.c: cos on [-pi/4, pi/4], x + y the argument with tail y. */
  private static double kernelCos(double x, double y) {
    int ix = high(x) & 0x7fffffff;
    if (ix < 0x3e400000 && (int) x == 0) { // |x| < 2^-27
      return 1.0;
    }
    double z = x * x;
    double r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    if (ix < 0x3FD33333) { // |x| < 0.3
      return 1.0 - (0.5 * z - (z * r - x * y));
    }
    double qx;
    if (ix > 0x3fe90000) { // |x| > 0.78125
      qx = 0.28125;
    } else {
      qx = Double.longBitsToDouble((long) (ix - 0x00200000) << 32); // x / 4
    }
    double hz = 0.5 * z - qx;
    double a = 1.0 - qx;
    return a - (hz - (z * r - x * y));
  }
}
