/**
 * The cost (eq. 9), parameter files, run folders, sweeps and the swim-optimize command line.
 *
 * <p>Exported are the packages the window, the benchmarks and the report use: the commands' mixins and error
 * policy ({@code cli}), evaluation ({@code cost}), courses ({@code course}), files ({@code io}), run folders
 * ({@code run}), the settings table ({@code setting}), sweeps ({@code sweep}) and the stroke plots
 * ({@code report}). How a call runs ({@code launch}), what evaluate replays ({@code replay}) and the progress
 * display ({@code progress}) are this module's own.
 */
module org.swim2d.optimize {
  requires transitive org.swim2d.control;
  requires transitive org.swim2d.search;
  requires transitive info.picocli;
  requires transitive java.desktop;
  requires java.management;
  // RunTimes reads the process CPU time through com.sun.management's bean where the JDK has it.
  requires jdk.management;
  requires com.fasterxml.jackson.databind;
  // opencsv names itself (Automatic-Module-Name com.opencsv) but has no descriptor, so it cannot say that its
  // parser needs Commons Lang (StringUtils): an automatic module requires nothing. This module brings Lang into the
  // module graph for it (without it, reading a parameter file on the module path is a NoClassDefFoundError).
  requires com.opencsv;
  requires org.apache.commons.lang3;
  requires me.tongfei.progressbar;
  // XChart 4.0.3 has no descriptor and no Automatic-Module-Name: the automatic module xchart, after xchart-4.0.3.jar.
  requires xchart;

  exports org.swim2d.optimize.cli;
  exports org.swim2d.optimize.cost;
  exports org.swim2d.optimize.course;
  exports org.swim2d.optimize.io;
  exports org.swim2d.optimize.report;
  exports org.swim2d.optimize.run;
  exports org.swim2d.optimize.setting;
  exports org.swim2d.optimize.sweep;

  // picocli sets the annotated fields of the commands and their mixins.
  opens org.swim2d.optimize.cli to info.picocli;
  opens org.swim2d.optimize.report to info.picocli;
  // Jackson binds run.json, the checkpoints and task.json to these records.
  opens org.swim2d.optimize.run to com.fasterxml.jackson.databind;
  opens org.swim2d.optimize.sweep to com.fasterxml.jackson.databind;
}
