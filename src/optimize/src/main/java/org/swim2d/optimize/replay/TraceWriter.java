package org.swim2d.optimize.replay;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import org.jbox2d.dynamics.Body;
import org.swim2d.control.Drive;
import org.swim2d.control.Episode;
import org.swim2d.control.StepObserver;
import org.swim2d.control.Swimmer;

/**
 * The per-step CSV of {@code evaluate --trace} (docs/formats.md): one row after every world step with the
 * time, the root body's pose and velocity, and for each joint its angle, the PD target and the torque applied.
 * Body state is JBox2D's float, written with {@link Float#toString}; times, targets and torques are doubles.
 */
public final class TraceWriter implements StepObserver {
  private final Writer out;
  private final StringBuilder row = new StringBuilder(256);
  private Drive[] driveOfJoint;
  private long rows;

  public TraceWriter(Writer out) {
    this.out = out;
  }

  /** The header line for a swimmer: fixed columns, then {@code <joint>.angle,<joint>.target,<joint>.torque}. */
  public static String header(Swimmer s) {
    StringBuilder h = new StringBuilder("time,x,y,angle,vx,vy,omega");
    for (int j = 0; j < s.jointCount(); j++) {
      String name = s.spec().joints().get(j).name();
      h.append(',').append(name).append(".angle,").append(name).append(".target,").append(name).append(".torque");
    }
    return h.toString();
  }

  @Override
  public void beforeStep(Episode e) {
    if (driveOfJoint == null) {
      Swimmer s = e.swimmer();
      driveOfJoint = new Drive[s.jointCount()];
      for (int i = 0; i < s.driveCount(); i++) {
        Drive d = s.drive(i);
        driveOfJoint[d.jointIndex()] = d;
      }
      write(header(s));
    }
  }

  @Override
  public void afterStep(Episode e) {
    Swimmer s = e.swimmer();
    Body root = s.root();
    row.setLength(0);
    row.append(e.time()).append(',')
        .append(root.getPosition().x).append(',')
        .append(root.getPosition().y).append(',')
        .append(root.getAngle()).append(',')
        .append(root.getLinearVelocity().x).append(',')
        .append(root.getLinearVelocity().y).append(',')
        .append(root.getAngularVelocity());
    for (int j = 0; j < driveOfJoint.length; j++) {
      row.append(',').append(s.joint(j).getJointAngle()).append(',');
      Drive d = driveOfJoint[j];
      if (d != null && !d.isMotor() && !Double.isNaN(d.lastTarget())) {
        row.append(d.lastTarget());
      }
      row.append(',').append(d == null ? 0.0 : d.lastTorque());
    }
    write(row);
    rows++;
  }

  /** Data rows written (one per step). */
  public long rows() {
    return rows;
  }

  private void write(CharSequence line) {
    try {
      out.append(line).append('\n');
    } catch (IOException ex) {
      throw new UncheckedIOException(ex);
    }
  }
}
