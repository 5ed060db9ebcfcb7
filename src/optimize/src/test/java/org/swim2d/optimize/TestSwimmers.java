package org.swim2d.optimize;

/** Small character files for tests. */
public final class TestSwimmers {
  private TestSwimmers() {}

  /**
   * A two-box swimmer (a dense tail, so it sinks a little; a PD sine stroke of period 0.5 s, two parameters) with
   * {@code experiments} as its experiments array's content.
   */
  public static String twoBoxes(String experiments) {
    return "{\"id\": \"s\", \"root\": \"a\","
        + " \"bodies\": [ {\"name\": \"a\", \"box\": [1, 0.2], \"density\": 0.9},"
        + " {\"name\": \"b\", \"box\": [1, 0.2], \"position\": [-1, 0], \"density\": 1.5} ],"
        + " \"joints\": [ {\"name\": \"j\", \"parent\": \"a\", \"child\": \"b\", \"anchor\": [-0.5, 0]} ],"
        + " \"controllers\": [ {\"joint\": \"j\", \"kp\": 2, \"kd\": 0.01,"
        + " \"trajectory\": {\"type\": \"sine\", \"terms\": 1, \"map\": {\"period\": {\"fixed\": 0.5}}}} ],"
        + " \"experiments\": [" + experiments + "] }";
  }

  /**
   * Three boxes in a row and two limited joints, no controllers (so the default gait on both joints), with
   * {@code experiments} as its experiments array's content.
   */
  public static String chain(String experiments) {
    return "{\"id\": \"chain\", \"root\": \"head\","
        + " \"bodies\": [{\"name\": \"head\", \"box\": [0.4, 0.1], \"position\": [0, 0], \"density\": 1.1},"
        + " {\"name\": \"mid\", \"box\": [0.4, 0.08], \"position\": [-0.4, 0], \"density\": 1.1},"
        + " {\"name\": \"tail\", \"box\": [0.4, 0.06], \"position\": [-0.8, 0], \"density\": 1.1}],"
        + " \"joints\": [{\"name\": \"j1\", \"parent\": \"head\", \"child\": \"mid\", \"anchor\": [-0.2, 0],"
        + " \"limits\": [-0.6, 0.6]}, {\"name\": \"j2\", \"parent\": \"mid\", \"child\": \"tail\","
        + " \"anchor\": [-0.6, 0], \"limits\": [-0.2, 1.0]}],"
        + " \"experiments\": [" + experiments + "] }";
  }

  /**
   * The chain's requirement experiment: 3 s under quadratic drag, at least 0.08 m/s and level within 0.5 rad after
   * the first second, least work, a budget of {@code budget} evaluations; one physics step per 60-Hz step (its
   * {@code world}, its step check at 60 x 2 with the drives held, as measured), so the tests of the search's
   * mechanics stay short (the default's 16 sub-steps cost 16 times).
   */
  public static String chainCruise(long budget) {
    return chain("{\"name\": \"default\", \"seconds\": 3, \"settle\": 1, \"fluid\": {\"dragExponent\": 2},"
        + " \"requirements\": {\"speed\": {\"atLeast\": 0.08}, \"pitch\": {\"atMost\": 0.5}},"
        + " \"objective\": {\"minimize\": \"work\"}, \"search\": {\"maxEvaluations\": " + budget + "},"
        + " \"world\": {\"substeps\": 1, \"integration\": \"explicit\", \"drive\": \"held\"}}");
  }
}
