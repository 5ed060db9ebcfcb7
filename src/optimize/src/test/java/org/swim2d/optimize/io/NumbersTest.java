package org.swim2d.optimize.io;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class NumbersTest {
  @ParameterizedTest
  @CsvSource({"1e-10, 1e-10", "9.5367431640625E-6, 9.53674e-06", "1.5e-5, 1.5e-05", "757.6514415304409, 757.651",
      "0, 0", "4.0, 4", "-0.00333582, -0.00333582", "1e12, 1e+12", "NaN, n/a"})
  void briefKeepsSixDigitsAndDropsTrailingZeros(double v, String expected) {
    assertEquals(expected, Numbers.brief(v));
  }

  @ParameterizedTest
  @CsvSource({"3.0, 3", "0.7, 0.7", "-1, -1", "NaN, NaN", "Infinity, Infinity"})
  void formatPrintsWholeNumbersWithoutAPoint(double v, String expected) {
    assertEquals(expected, Numbers.format(v));
  }
}
