package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** Paper eq. 1: F_b = rho C_b A_sub |g| upward at the submerged centroid. */
class BuoyancyTest {

  /**
   * Steps until every body has been still for a second (or fails after 120 s). "Still" is 1e-4 m/s and rad/s:
   * at y = 10 a float position moves in steps of 1e-6 m, so a resting body may keep a residual 1e-5 m/s.
   */
  private static int settle(SwimWorld w) {
    int quiet = 0;
    for (int k = 0; k < 120 * 60; k++) {
      w.step();
      boolean still = true;
      for (Body b = w.world().getBodyList(); b != null; b = b.getNext()) {
        still &= b.getLinearVelocity().length() < 1e-4 && Math.abs(b.getAngularVelocity()) < 1e-4;
      }
      quiet = still ? quiet + 1 : 0;
      if (quiet == 60) {
        return k;
      }
    }
    throw new AssertionError("did not settle in 120 s");
  }

  private static double wetArea(FluidController fluid) {
    double a = 0;
    for (int i = 0; i < fluid.pieceCount(); i++) {
      a += fluid.pieceArea(i);
    }
    return a;
  }

  @ParameterizedTest(name = "box density {0} in water 1.1")
  @ValueSource(floats = {0.5f, 0.8f})
  void boxFloatsWithSubmergedFractionDensityRatio(float density) {
    SwimWorld w = Scenes.world(FluidParams.water());
    Scenes.box(w, 2.0, 0.5, density, 0, 10, 0); // wide enough to float flat
    settle(w);
    w.fluid().apply(); // record the settled state
    double fraction = wetArea(w.fluid()) / (2.0 * 0.5);
    double expected = density / 1.1;
    assertEquals(expected, fraction, 0.01 * expected);
  }

  @Test
  void discFloatsAtTheDepthItsDensityRatioPredicts() {
    double r = 0.5;
    float density = 0.6f;
    SwimWorld w = Scenes.world(FluidParams.water());
    Body disc = Scenes.disc(w, r, density, 0, 10.2);
    settle(w);
    // Surface height h above the centre with A_wet(h) / (pi r^2) = density / rho, by bisection.
    double target = density / 1.1 * Math.PI * r * r;
    double lo = -r;
    double hi = r;
    for (int i = 0; i < 100; i++) {
      double mid = (lo + hi) / 2;
      double theta = 2 * Math.acos(-mid / r);
      double area = r * r * (theta - Math.sin(theta)) / 2;
      if (area < target) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    double expectedCentreY = 10 - lo;
    assertEquals(expectedCentreY, disc.getPosition().y, 0.005 * r);
    w.fluid().apply();
    assertEquals(target, wetArea(w.fluid()), 0.01 * target);
  }

  @Test
  void whollySubmergedPolygonGetsRhoCbAGAtItsCentroid() {
    double rho = 1.3;
    double cb = 1.7;
    SwimWorld w = new SwimWorld(WorldSettings.defaults().withGravityY(-9.81),
        FluidParams.water().withDensity(rho).withBuoyancyScale(cb));
    float[] x = {0.9f, 0.2f, -0.7f, -0.5f, 0.4f};
    float[] y = {0.1f, 0.8f, 0.3f, -0.6f, -0.7f};
    Body body = Scenes.polygon(w, x, y, 1f, 2.5, 4.0, 0.7);
    w.fluid().apply();

    double area = 0;
    for (int i = 0; i < x.length; i++) {
      int j = (i + 1) % x.length;
      area += ((double) x[i] * y[j] - (double) x[j] * y[i]) / 2;
    }
    double expected = rho * cb * area * 9.81;
    assertEquals(0, body.m_force.x);
    assertEquals(expected, body.m_force.y, 1e-6 * expected);
    assertEquals(0, body.m_torque, 1e-6 * expected);
    FluidController f = w.fluid();
    assertEquals(1, f.pieceCount());
    assertEquals(x.length, f.pieceVertexCount(0));
    assertEquals(area, f.pieceArea(0), 1e-6 * area);
    assertEquals(expected, f.buoyancyForceY(0), 1e-6 * expected);
    Vec2 centre = body.getWorldCenter();
    assertEquals(centre.x, f.pieceCentroidX(0), 1e-5);
    assertEquals(centre.y, f.pieceCentroidY(0), 1e-5);
  }

  @Test
  void halfSubmergedDiscGetsHalfItsDisplacementBelowItsCentre() {
    SwimWorld w = Scenes.world(FluidParams.water());
    Body disc = Scenes.disc(w, 0.4, 1f, 1, 10);
    w.fluid().apply();
    double area = Math.PI * 0.4 * 0.4 / 2;
    assertEquals(1.1 * area * 10, disc.m_force.y, 1e-6);
    assertEquals(0, disc.m_torque, 1e-6);
    assertEquals(10 - 4 * 0.4 / (3 * Math.PI), w.fluid().pieceCentroidY(0), 1e-6);
    assertEquals(17, w.fluid().pieceVertexCount(0));
  }

  @Test
  void pieceIsTheWetPolygonCounterClockwise() {
    SwimWorld w = Scenes.world(FluidParams.water());
    Scenes.box(w, 2, 1, 1f, 0, 10.25, 0); // bottom at 9.75: a 2 x 0.25 wet strip
    w.fluid().apply();
    FluidController f = w.fluid();
    assertEquals(1, f.pieceCount());
    assertEquals(4, f.pieceVertexCount(0));
    double twiceArea = 0;
    for (int k = 0; k < 4; k++) {
      int j = (k + 1) % 4;
      twiceArea += f.pieceVertexX(0, k) * f.pieceVertexY(0, j) - f.pieceVertexX(0, j) * f.pieceVertexY(0, k);
      assertTrue(f.pieceVertexY(0, k) <= 10f);
    }
    assertEquals(0.5, twiceArea / 2, 1e-6);
    assertEquals(0.5, f.pieceArea(0), 1e-6);
    assertEquals(9.875, f.pieceCentroidY(0), 1e-6);
    assertEquals(1.1 * 0.5 * 10, f.buoyancyForceY(0), 1e-5);
  }

  @Test
  void eachFixtureFloatsOnItsOwn() {
    // Two boxes on one body, one wet and one dry: only the wet one is a piece, and its buoyancy acts off-centre.
    SwimWorld w = Scenes.world(FluidParams.water());
    Body body = Scenes.box(w, 1, 1, 1f, 0, 12, 0); // dry, centred at y = 12
    PolygonShape wet = new PolygonShape();
    wet.setAsBox(0.5f, 0.5f, new Vec2(3, -3), 0); // centred at (3, 9), wholly wet
    body.createFixture(wet, 1f);
    w.fluid().apply();
    assertEquals(1, w.fluid().pieceCount());
    assertEquals(11, body.m_force.y, 1e-5);
    // Torque about the centre of mass (1.5, 10.5): 11 N up at x = 3.
    assertEquals(1.5 * 11, body.m_torque, 1e-4);
  }

  @Test
  void staticAndUnregisteredBodiesFeelNothing() {
    SwimWorld w = Scenes.world(FluidParams.water());
    BodyDef def = new BodyDef();
    def.type = BodyType.STATIC;
    def.position.set(0, 5);
    PolygonShape shape = new PolygonShape();
    shape.setAsBox(1, 1);
    w.createBody(def, shape, 1f, true);
    BodyDef free = Scenes.dynamicAt(3, 5, 0);
    Body outside = w.createBody(free, shape, 1f, false);
    Body inside = Scenes.box(w, 1, 1, 1f, -3, 5, 0);
    w.fluid().apply();
    assertEquals(2, w.fluid().bodyCount());
    assertEquals(1, w.fluid().pieceCount());
    assertTrue(w.fluid().pieceBody(0) == inside);
    assertEquals(0, outside.m_force.y);

    w.fluid().remove(inside);
    inside.m_force.setZero();
    w.fluid().apply();
    assertEquals(0, w.fluid().pieceCount());
    assertEquals(0, inside.m_force.y);
  }

  @Test
  void addingTwiceCountsOnce() {
    SwimWorld w = Scenes.world(FluidParams.water());
    Body b = Scenes.box(w, 1, 1, 1f, 0, 5, 0);
    w.fluid().add(b);
    assertEquals(1, w.fluid().bodyCount());
    w.fluid().apply();
    assertEquals(11, b.m_force.y, 1e-5);
  }

  @Test
  void paramsChangeLive() {
    SwimWorld w = Scenes.world(FluidParams.water());
    Body b = Scenes.box(w, 1, 1, 1f, 0, 5, 0);
    w.fluid().setParams(FluidParams.water().withDensity(2));
    w.fluid().apply();
    assertEquals(20, b.m_force.y, 1e-5);
  }
}
