package org.swim2d.control.load;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.swim2d.control.measure.Measures;
import org.swim2d.control.measure.Quantity;
import org.swim2d.control.measure.Side;
import org.swim2d.control.spec.ObjectiveSpec;
import org.swim2d.control.spec.RequirementSpec;

/**
 * Reads an experiment's {@code requirements} (each a quantity of {@link Measures#ALL} with its bounds and own
 * parameters) and its {@code objective} (docs/authoring.md, "Requirements and objective").
 */
final class RequirementReader {
  private static final Set<String> OBJECTIVE = Set.of("minimize", "maximize");
  private static final String WITHIN = "within";

  private RequirementReader() {}

  /**
   * {@code {"speed": {"atLeast": 0.4}, "pitch": {"atMost": 0.35}, "depth": {"within": [0.1, 1]},
   * "reach": {"x": 5, "by": 10}}}: quantity -> its bounds (and parameters), in the file's order.
   */
  static List<RequirementSpec> requirements(JsonNodes r, double seconds) {
    if (!r.node().isObject()) {
      throw r.error("must be an object of quantity -> bounds, e.g. {\"speed\": {\"atLeast\": 0.4}}");
    }
    if (r.node().isEmpty()) { // "0 of 0 hold" would be a success that says nothing
      throw r.error("is empty: give at least one requirement (e.g. {\"speed\": {\"atLeast\": 0.4}}), or leave "
          + "\"requirements\" out for an objective alone");
    }
    List<RequirementSpec> out = new ArrayList<>();
    for (Iterator<String> it = r.node().fieldNames(); it.hasNext(); ) {
      String name = it.next();
      JsonNodes n = r.get(name);
      Quantity q = Measures.find(name).orElseThrow(() -> n.error("unknown quantity (known: "
          + String.join(", ", Measures.requirementNames()) + ")"));
      if (q.course()) {
        throw n.error(name + " is not a requirement to write: a course's waypoints are its requirements (give "
            + "\"path\" and, for the time limits, \"within\")");
      }
      out.add(requirement(n, q, seconds));
    }
    return out;
  }

  private static RequirementSpec requirement(JsonNodes n, Quantity q, double seconds) {
    Set<String> bounds = new LinkedHashSet<>();
    if (q.sides().contains(Side.AT_LEAST)) {
      bounds.add(Side.AT_LEAST.key());
      if (q.atLeastKey() != null) {
        bounds.add(q.atLeastKey());
      }
    }
    if (q.sides().contains(Side.AT_MOST)) {
      bounds.add(Side.AT_MOST.key());
    }
    if (q.banded()) {
      bounds.add(WITHIN);
    }
    if (!n.node().isObject()) {
      throw n.error("must be an object of bounds (" + String.join(", ", bounds) + ")");
    }
    for (String any : List.of(Side.AT_LEAST.key(), Side.AT_MOST.key(), WITHIN)) {
      if (n.has(any) && !bounds.contains(any)) {
        throw n.get(any).error(q.name() + " takes " + String.join(" or ", bounds) + " only");
      }
    }
    Set<String> allowed = new HashSet<>(bounds);
    allowed.addAll(q.parameters());
    n.requireObject(allowed);
    double lo = Double.NaN;
    double hi = Double.NaN;
    String loKey = null;
    for (String key : new String[] {Side.AT_LEAST.key(), q.atLeastKey()}) {
      if (key != null && n.has(key)) {
        if (loKey != null) {
          throw n.error(loKey + " and " + key + " are the same bound; give one");
        }
        loKey = key;
        lo = bound(n.get(key), q);
      }
    }
    if (n.has(Side.AT_MOST.key())) {
      hi = bound(n.get(Side.AT_MOST.key()), q);
    }
    if (n.has(WITHIN)) {
      if (loKey != null || n.has(Side.AT_MOST.key())) {
        throw n.error("within is atLeast and atMost together; give one or the other");
      }
      JsonNodes w = n.get(WITHIN);
      List<JsonNodes> ends = w.elements();
      if (ends.size() != 2) {
        throw w.error("must be [lo, hi], was " + w.node());
      }
      lo = bound(ends.get(0), q);
      hi = bound(ends.get(1), q);
      if (lo > hi) {
        throw w.error("must be [lo, hi] with lo <= hi, was [" + lo + ", " + hi + "]");
      }
    } else if (lo > hi) {
      throw n.error("atLeast " + lo + " is above atMost " + hi);
    }
    if (Double.isNaN(lo) && Double.isNaN(hi)) {
      throw n.error("needs a bound: " + String.join(", ", bounds));
    }
    Map<String, Double> parameters = new LinkedHashMap<>();
    for (String p : q.parameters()) {
      if (n.has(p)) {
        double v = n.positive(p);
        if (v > seconds) {
          throw n.get(p).error("must be at most the episode's " + seconds + " s, was " + v);
        }
        parameters.put(p, v);
      }
    }
    return new RequirementSpec(q.name(), lo, hi, parameters);
  }

  /** A finite bound, >= 0 for a quantity that is never negative (a budget). */
  private static double bound(JsonNodes b, Quantity q) {
    double v = b.asDouble();
    if (q.nonNegative() && v < 0) {
      throw b.error("must be >= 0 (" + q.name() + " is never negative), was " + v);
    }
    return v;
  }

  /** {@code {"minimize": "work"}} or {@code {"maximize": "speed"}}. */
  static ObjectiveSpec objective(JsonNodes o) {
    o.requireObject(OBJECTIVE);
    if (o.node().size() != 1) {
      throw o.error("must be {\"minimize\": \"<quantity>\"} or {\"maximize\": \"<quantity>\"}");
    }
    boolean maximize = o.has("maximize");
    String key = maximize ? "maximize" : "minimize";
    String name = o.text(key);
    if (!Measures.objectiveNames().contains(name)) {
      throw o.get(key).error("unknown quantity '" + name + "' (known: "
          + String.join(", ", Measures.objectiveNames()) + ")");
    }
    return new ObjectiveSpec(name, maximize);
  }
}
