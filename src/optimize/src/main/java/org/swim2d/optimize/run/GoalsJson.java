package org.swim2d.optimize.run;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.swim2d.control.measure.Constraint;
import org.swim2d.control.measure.GoalResult;
import org.swim2d.control.measure.ObjectiveResult;
import org.swim2d.control.measure.RequirementResult;
import org.swim2d.control.measure.Side;
import org.swim2d.control.spec.ObjectiveSpec;

/**
 * An experiment of requirements' measured goals as evaluate --json, eval.json and run.json's {@code bestGoals}
 * give them (docs/formats.md): {@code requirements}, {@code objective} and {@code success}, written and read.
 */
public final class GoalsJson {
  private GoalsJson() {}

  /**
   * An experiment of requirements' {@code requirements} (constraint name -> quantity, side, bound, value, margin,
   * scale, g, holds), {@code objective} (quantity, sense, value, scale, f) and {@code success}, as evaluate --json
   * and run.json give them.
   */
  public static Map<String, Object> map(GoalResult goals, boolean blownUp) {
    Map<String, Object> m = new LinkedHashMap<>();
    Map<String, Object> rs = new LinkedHashMap<>();
    for (RequirementResult r : goals.requirements()) {
      Constraint c = r.constraint();
      Map<String, Object> x = new LinkedHashMap<>();
      x.put("quantity", c.quantity());
      x.put("side", c.side().key());
      x.put("bound", c.bound());
      x.put("value", JsonValues.nullIfNaN(r.value()));
      x.put("margin", JsonValues.nullIfNaN(r.margin()));
      x.put("scale", c.scale());
      x.put("g", JsonValues.nullIfNaN(r.g()));
      x.put("holds", r.holds());
      rs.put(c.name(), x);
    }
    m.put("requirements", rs);
    ObjectiveResult o = goals.objective();
    Map<String, Object> obj = new LinkedHashMap<>();
    obj.put("quantity", o.objective().quantity());
    obj.put("sense", o.objective().sense());
    obj.put("value", JsonValues.nullIfNaN(o.value()));
    obj.put("scale", o.scale());
    obj.put("f", JsonValues.nullIfNaN(o.f()));
    m.put("objective", obj);
    m.put("success", !blownUp && goals.success());
    return m;
  }

  /** The goals an evaluate --json object {@code n} gives; IllegalArgumentException naming a key missing. */
  static GoalResult read(JsonNode n) {
    List<RequirementResult> rs = new ArrayList<>();
    for (Iterator<Map.Entry<String, JsonNode>> it = JsonValues.field(n, "requirements").fields(); it.hasNext(); ) {
      Map.Entry<String, JsonNode> e = it.next();
      JsonNode r = e.getValue();
      Constraint c = new Constraint(e.getKey(), JsonValues.field(r, "quantity").asText(), Side.of(JsonValues.field(r, "side").asText()),
          JsonValues.num(r, "bound"), JsonValues.num(r, "scale"));
      rs.add(new RequirementResult(c, JsonValues.num(r, "value")));
    }
    JsonNode o = JsonValues.field(n, "objective");
    String sense = JsonValues.field(o, "sense").asText();
    if (!sense.equals("minimize") && !sense.equals("maximize")) {
      throw new IllegalArgumentException("objective.sense: must be minimize or maximize, was " + sense);
    }
    ObjectiveResult objective = new ObjectiveResult(new ObjectiveSpec(JsonValues.field(o, "quantity").asText(),
        sense.equals("maximize")), JsonValues.num(o, "value"), JsonValues.num(o, "scale"));
    return new GoalResult(rs, objective);
  }
}
