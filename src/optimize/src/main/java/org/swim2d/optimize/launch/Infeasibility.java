package org.swim2d.optimize.launch;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import org.jbox2d.collision.shapes.MassData;
import org.swim2d.control.EpisodeSettings;
import org.swim2d.control.JBox2DDefs;
import org.swim2d.control.measure.Constraint;
import org.swim2d.control.measure.Measures;
import org.swim2d.control.measure.RequirementResult;
import org.swim2d.control.measure.Side;
import org.swim2d.control.spec.BodySpec;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.optimize.cost.EpisodeResult;
import org.swim2d.optimize.io.Numbers;
import org.swim2d.physics.FluidParams;

/**
 * Why a search ended without meeting its requirements, as its last lines say it: the requirement that binds most
 * (the largest normalised violation g) and by how much, and a likely cause where the program can know one: a
 * depth to reach with a body lighter than the water (its net lift, eq. 1 against the weight, when wholly under
 * water), a speed to reach under the fluid's drag law.
 */
final class Infeasibility {
  private Infeasibility() {}

  /** The lines, each starting with two spaces; none if every requirement holds. */
  static List<String> explain(EpisodeResult best, CharacterSpec character, double[] x, EpisodeSettings episode) {
    Optional<RequirementResult> binds = best.goals().requirements().stream().filter(q -> !q.holds())
        .max(Comparator.comparingDouble(RequirementResult::g));
    if (binds.isEmpty()) {
      return List.of();
    }
    RequirementResult q = binds.get();
    Constraint c = q.constraint();
    String unit = Measures.get(c.quantity()).unit();
    List<String> lines = new ArrayList<>();
    lines.add("  binds most: " + c.name() + " " + Numbers.brief(q.value()) + " " + unit + ", needs "
        + (c.side() == Side.AT_LEAST ? ">= " : "<= ") + Numbers.brief(c.bound()) + " (short by "
        + Numbers.brief(-q.margin()) + " " + unit + ", normalised violation g " + Numbers.brief(q.g()) + ")");
    FluidParams fluid = episode.fluid();
    if (c.quantity().equals("depth") && c.side() == Side.AT_LEAST) {
      Lift lift = Lift.of(character.forLegacy(episode.legacy()).bodyPlan(x).bodies(), fluid,
          -episode.world().gravityY());
      if (lift.net() > 0) {
        lines.add("  likely cause: the body is lighter than the water: net lift " + Numbers.brief(lift.net())
            + " N under water (buoyancy " + Numbers.brief(lift.buoyancy()) + " N, weight "
            + Numbers.brief(lift.weight()) + " N; mean density " + Numbers.brief(lift.meanDensity()) + " against the "
            + "fluid's " + Numbers.brief(fluid.density()) + " times C_b " + Numbers.brief(fluid.buoyancyScale())
            + "), so it floats unless the stroke holds it down: a denser body or a shallower bound");
      }
    } else if (c.quantity().equals("speed") && c.side() == Side.AT_LEAST) {
      lines.add("  the drag law: C_d " + Numbers.brief(fluid.dragCoefficient()) + ", exponent p "
          + Numbers.brief(fluid.dragExponent()) + " (eq. 2; the power a speed v costs grows as v^(p + 1)), density "
          + Numbers.brief(fluid.density()));
    }
    return lines;
  }

  /**
   * The vertical forces on the whole body under water: the buoyancy ρ C_b A g (eq. 1) against the weight Σ ρ_i A_i
   * g, in N (areas in m², densities in kg/m²).
   */
  record Lift(double buoyancy, double weight, double mass, double area) {
    static Lift of(List<BodySpec> bodies, FluidParams fluid, double gravity) {
      double area = 0;
      double mass = 0;
      MassData unit = new MassData();
      for (BodySpec b : bodies) {
        JBox2DDefs.shape(b.shape()).computeMass(unit, 1f); // at density 1 the mass is the area
        area += unit.mass;
        mass += unit.mass * b.density();
      }
      return new Lift(fluid.density() * fluid.buoyancyScale() * area * gravity, mass * gravity, mass, area);
    }

    double net() {
      return buoyancy - weight;
    }

    /** The body's mass over its area, kg/m². */
    double meanDensity() {
      return mass / area;
    }
  }
}
