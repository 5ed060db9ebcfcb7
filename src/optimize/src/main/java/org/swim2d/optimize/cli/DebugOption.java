package org.swim2d.optimize.cli;

import picocli.CommandLine.Option;

/** {@code --debug}: print the stack trace of an internal error (also on with the environment variable). */
final class DebugOption {
  /** Environment variable that turns stack traces on, for scripts that cannot add an option. */
  static final String ENV = "SWIM2D_DEBUG";

  @Option(names = "--debug", description = "Print stack traces of internal errors (or set SWIM2D_DEBUG=1).")
  boolean debug;
}
