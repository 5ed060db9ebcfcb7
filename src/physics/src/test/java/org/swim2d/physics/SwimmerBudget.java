package org.swim2d.physics;

import java.util.Locale;
import org.jbox2d.dynamics.Body;

/**
 * The thrust and drag budget of the {@link Anguilliform} swimmer, per segment and per kind of force (a measuring
 * tool, not a test): before every physics step, a probe controller per kind (pressure drag, skin friction,
 * circulatory lift, Magnus lift, Kirchhoff's added-mass velocity terms) applies that kind alone to the segments from
 * their current state; the forward (-x) component is read from each body's force accumulator and cleared, then the
 * swimmer's own fluid steps the world. Prints the mean over the last measured periods.
 *
 * <p>{@code java -cp <physics test classes and jbox2d> org.swim2d.physics.SwimmerBudget [segments] [substeps] [density]}
 */
final class SwimmerBudget {
  private SwimmerBudget() {}

  public static void main(String[] args) {
    int n = args.length > 0 ? Integer.parseInt(args[0]) : 10;
    int substeps = args.length > 1 ? Integer.parseInt(args[1]) : 16;
    FluidParams base = JointedAddedMassTest.WATER;
    String[] kinds = {"pressure", "friction", "lift", "magnus", "kirchhoff"};
    FluidParams none = base.withPressureDrag(0).withViscosity(0).withAddedMass(0).withLiftSlope(0).withMagnus(0);
    FluidParams[] probe = {
        none.withPressureDrag(base.pressureDrag()), none.withViscosity(base.viscosity()),
        none.withLiftSlope(base.liftSlope()), none.withMagnus(base.magnus()), none.withAddedMass(base.addedMass())};
    float density = args.length > 2 ? Float.parseFloat(args[2]) : 1f;
    Anguilliform a = new Anguilliform(WorldSettings.defaults().withSubsteps(substeps), base, n, density);
    FluidController[] probes = new FluidController[probe.length];
    for (int k = 0; k < probe.length; k++) {
      probes[k] = new FluidController(probe[k]);
      for (Body b : a.segments) {
        probes[k].add(b);
      }
    }
    int periods = 8;
    int measured = 3;
    int perPeriod = (int) Math.round(Anguilliform.PERIOD * a.world.settings().hz());
    double[][] sum = new double[probe.length][n];
    long samples = 0;
    double start = 0;
    for (int step = 0; step < periods * perPeriod; step++) {
      boolean measuring = step >= (periods - measured) * perPeriod;
      if (step == (periods - measured) * perPeriod) {
        start = a.centre()[0];
      }
      a.steer();
      for (int sub = 0; sub < substeps; sub++) {
        if (measuring) {
          for (int k = 0; k < probe.length; k++) {
            for (Body b : a.segments) {
              b.m_force.setZero();
              b.m_torque = 0;
            }
            probes[k].apply();
            for (int i = 0; i < n; i++) {
              sum[k][i] -= a.segments[i].m_force.x; // forwards is -x
            }
          }
          for (Body b : a.segments) {
            b.m_force.setZero();
            b.m_torque = 0;
          }
          samples++;
        }
        a.world.applyFluidForces();
        a.world.stepWorld();
      }
    }
    double u = -(a.centre()[0] - start) / (measured * Anguilliform.PERIOD);
    System.out.printf(Locale.ROOT, "segments %d, 60 x %d: speed %.4f L/s (%+.1f %% against 0.77)%n", n, substeps, u,
        100 * (u - 0.77) / 0.77);
    System.out.printf(Locale.ROOT, "%-8s", "segment");
    for (String kind : kinds) {
      System.out.printf(Locale.ROOT, " %10s", kind);
    }
    System.out.printf(Locale.ROOT, " %10s%n", "sum");
    double[] total = new double[probe.length];
    for (int i = 0; i < n; i++) {
      System.out.printf(Locale.ROOT, "%-8d", i);
      double s = 0;
      for (int k = 0; k < probe.length; k++) {
        double f = sum[k][i] / samples;
        total[k] += f;
        s += f;
        System.out.printf(Locale.ROOT, " %10.5f", f);
      }
      System.out.printf(Locale.ROOT, " %10.5f%n", s);
    }
    System.out.printf(Locale.ROOT, "%-8s", "body");
    double s = 0;
    for (double f : total) {
      s += f;
      System.out.printf(Locale.ROOT, " %10.5f", f);
    }
    System.out.printf(Locale.ROOT, " %10.5f  (N, forwards; mean over the last %d periods)%n", s, measured);
  }
}
