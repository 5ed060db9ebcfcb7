package org.swim2d.control;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.swim2d.control.base.Legacy;
import org.swim2d.control.spec.BasisSpec;
import org.swim2d.control.spec.CharacterSpec;
import org.swim2d.control.spec.ControllerSpec;

/**
 * Builds a character's controllers ({@link ControllerSpec}) into their {@link JointDrive}s from a parameter vector:
 * each its trajectory (eqs. 6-7) and PD gains (eq. 8), or its torque motor (eqs. 3-5), on its phase, with the
 * legacy switches that change how it acts. The gait's joints are {@link GaitBuilder}'s.
 */
final class ControllerBuilder {
  private ControllerBuilder() {}

  /** One drive per controller of {@code spec}, in its order, on {@code joints} (the built joints, by index). */
  static JointDrive[] build(CharacterSpec spec, double[] params, RevoluteJoint[] joints, Set<Legacy> legacy) {
    Map<String, Integer> offsets = blockOffsets(spec);
    List<ControllerSpec> cs = spec.controllers();
    JointDrive[] drives = new JointDrive[cs.size()];
    for (int i = 0; i < cs.size(); i++) {
      ControllerSpec c = cs.get(i);
      int ji = spec.jointIndex(c.joint());
      RevoluteJoint joint = joints[ji];
      boolean reaction = c.reaction() || !legacy.contains(Legacy.REACTION_TORQUE);
      boolean passive = c.passive() && legacy.contains(Legacy.HUMAN_MOTORS);
      if (c.kind() == ControllerSpec.Kind.MOTOR) {
        drives[i] = JointDrive.motor(ji, joint, phase(spec, c),
            motor(c, c.basis().values(params, offsets.get(c.block())), !legacy.contains(Legacy.MOTOR_CLIP)),
            reaction, passive);
      } else if (c.deep() == null) {
        drives[i] = JointDrive.tracking(ji, joint, reference(spec, c, params, offsets, legacy), reaction, passive);
      } else {
        drives[i] = JointDrive.tracking(ji, joint, reference(spec, c, params, offsets, legacy),
            reference(spec, c.deep().controller(), params, offsets, legacy), c.deep().from(), c.deep().to(),
            reaction, passive);
      }
    }
    return drives;
  }

  /** The phase input of controller {@code c}: time, or the angle of its phase joint. */
  private static PhaseSource phase(CharacterSpec spec, ControllerSpec c) {
    return c.phaseJoint() == null ? PhaseSource.time() : PhaseSource.jointAngle(spec.jointIndex(c.phaseJoint()));
  }

  /** The PD reference of trajectory controller {@code c}: its trajectory, phase, gains and feedback. */
  private static JointDrive.Reference reference(CharacterSpec spec, ControllerSpec c, double[] params,
      Map<String, Integer> offsets, Set<Legacy> legacy) {
    int offset = offsets.get(c.block());
    double[] pd = c.pdGains(params, offset);
    return new JointDrive.Reference(phase(spec, c), trajectory(c, c.basis().values(params, offset)),
        new PdController(pd[0], pd[1], legacy.contains(Legacy.PD_SIGN)), c.feedback().values(params,
            offset + c.feedbackOffset()));
  }

  /** Offset of each parameter block in the vector, in {@link ControllerSpec#inParameterOrder} (as the layout). */
  static Map<String, Integer> blockOffsets(CharacterSpec spec) {
    Map<String, Integer> offsets = new HashMap<>();
    int next = 0;
    for (ControllerSpec.Owned o : ControllerSpec.inParameterOrder(spec.controllers())) {
      ControllerSpec c = o.controller();
      if (!offsets.containsKey(c.block())) {
        offsets.put(c.block(), next);
        next += c.freeSlots().size();
      }
    }
    return offsets;
  }

  private static Trajectory trajectory(ControllerSpec c, double[] v) {
    BasisSpec b = c.basis();
    if (b.type() == BasisSpec.Type.POLYNOMIAL) {
      Double[] coeffs = new Double[v.length];
      for (int k = 0; k < v.length; k++) {
        coeffs[k] = v[k];
      }
      return new PolynomialTrajectory(List.of(coeffs));
    }
    return new SineTrajectory(sineTerms(v, b.terms(), c.phaseShift()));
  }

  private static TorqueMotor motor(ControllerSpec c, double[] v, boolean clipBelow) {
    BasisSpec b = c.basis();
    if (b.type() == BasisSpec.Type.SINE) {
      return new SineTorqueMotor(sineTerms(v, b.terms(), c.phaseShift()), c.maxTorque(), clipBelow);
    }
    GaussianTorqueMotor.Gaussian[] g = new GaussianTorqueMotor.Gaussian[b.terms()];
    for (int j = 0; j < g.length; j++) {
      g[j] = new GaussianTorqueMotor.Gaussian(v[1 + 3 * j], v[2 + 3 * j], v[3 + 3 * j]);
    }
    return new GaussianTorqueMotor(v[0], List.of(g), c.maxTorque(), clipBelow).shiftedBy(c.meanShift());
  }

  private static List<SineTerm> sineTerms(double[] v, int n, double phaseShift) {
    SineTerm[] t = new SineTerm[n];
    for (int j = 0; j < n; j++) {
      t[j] = new SineTerm(v[3 * j], v[3 * j + 1], v[3 * j + 2] + phaseShift);
    }
    return List.of(t);
  }
}
