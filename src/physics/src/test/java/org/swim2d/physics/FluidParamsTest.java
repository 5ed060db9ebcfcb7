package org.swim2d.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class FluidParamsTest {

  @Test
  void waterIsTheOriginalsFluid() {
    assertEquals(new FluidParams(1.1, 0.7, 1, 1, 0, 10, 0), FluidParams.water());
  }

  @Test
  void withersChangeOneComponent() {
    FluidParams w = FluidParams.water();
    assertEquals(new FluidParams(2, 0.7, 1, 1, 0, 10, 0), w.withDensity(2));
    assertEquals(new FluidParams(1.1, 3, 1, 1, 0, 10, 0), w.withDragCoefficient(3));
    assertEquals(new FluidParams(1.1, 0.7, 2, 1, 0, 10, 0), w.withDragExponent(2));
    assertEquals(new FluidParams(1.1, 0.7, 1, 0.5, 0, 10, 0), w.withBuoyancyScale(0.5));
    assertEquals(new FluidParams(1.1, 0.7, 1, 1, -2, 10, 0), w.withFlowVelocity(-2));
    assertEquals(new FluidParams(1.1, 0.7, 1, 1, 0, -3, 0), w.withSurfaceHeight(-3));
    assertEquals(new FluidParams(1.1, 0.7, 1, 1, 0, 10, 0.4), w.withLiftCoefficient(0.4));
  }

  @ParameterizedTest
  @CsvSource(delimiter = '|', value = {
      "-1  | 0.7 | 1   | 1  | 0   | 10  | 0  | density must be >= 0, but was -1.0",
      "NaN | 0.7 | 1   | 1  | 0   | 10  | 0  | density must be finite, but was NaN",
      "1.1 | -0.1| 1   | 1  | 0   | 10  | 0  | dragCoefficient must be >= 0, but was -0.1",
      "1.1 | 0.7 | 3   | 1  | 0   | 10  | 0  | dragExponent must be in [1, 2], but was 3.0",
      "1.1 | 0.7 | 0.5 | 1  | 0   | 10  | 0  | dragExponent must be in [1, 2], but was 0.5",
      "1.1 | 0.7 | NaN | 1  | 0   | 10  | 0  | dragExponent must be finite, but was NaN",
      "1.1 | 0.7 | 1   | -1 | 0   | 10  | 0  | buoyancyScale must be >= 0, but was -1.0",
      "1.1 | 0.7 | 1   | 1  | Infinity | 10 | 0 | flowVelocity must be finite, but was Infinity",
      "1.1 | 0.7 | 1   | 1  | 0   | -Infinity | 0 | surfaceHeight must be finite, but was -Infinity",
      "1.1 | 0.7 | 1   | 1  | 0   | 10  | -2 | liftCoefficient must be >= 0, but was -2.0",
  })
  void rejectsOutOfRange(double rho, double cd, double p, double cb, double flow, double surface, double cl,
                         String message) {
    var e = assertThrows(IllegalArgumentException.class,
        () -> new FluidParams(rho, cd, p, cb, flow, surface, cl));
    assertEquals(message, e.getMessage());
  }
}
