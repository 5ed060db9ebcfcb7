package org.swim2d.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class OriginalFactsTest {
  @Test
  void everyExperimentOfTheDocumentHasItsFacts() {
    OriginalFacts f = OriginalFacts.load();
    for (String key : ResultsDocument.PAPER_EXPERIMENTS) {
      assertTrue(f.get(key).isPresent(), key);
    }
    assertEquals("663.3 (645.5 to 793.0)", f.get("paddle_speed2").orElseThrow().cost());
  }

  @Test
  void commentarySectionsByKey() {
    Commentary c = Commentary.parse(List.of("ignored", "## a", "one", "", "## b", "two"));
    assertEquals("one", c.get("a"));
    assertEquals("two", c.get("b"));
    assertEquals("", c.get("c"));
  }
}
