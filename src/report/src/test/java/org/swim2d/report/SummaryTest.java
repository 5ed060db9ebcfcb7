package org.swim2d.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;

class SummaryTest {
  @Test
  void oddCountTakesTheMiddleValue() {
    Summary s = Summary.of(5, 1, 4, 2, 3);
    assertEquals(3, s.median());
    assertEquals(1, s.min());
    assertEquals(5, s.max());
    assertEquals(5, s.count());
  }

  @Test
  void evenCountAveragesTheMiddleTwo() {
    assertEquals(2.5, Summary.of(4, 1, 2, 3).median());
  }

  @Test
  void emptyIsRefused() {
    assertThrows(IllegalArgumentException.class, () -> Summary.of(List.of()));
  }

  @Test
  void textGivesMedianAndRange() {
    assertEquals("2.000 (1.000 to 3.000)", Summary.of(1, 2, 3).text());
    assertEquals("265.9", Numbers.format(265.9));
    assertEquals("1.20e+5", Numbers.format(120000));
    assertEquals("4.44e-4", Numbers.format(4.44e-4));
  }
}
