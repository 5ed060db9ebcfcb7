/** docs/results.md and its figures from run folders: swim-report. Nothing is exported: it is a command. */
module org.swim2d.report {
  requires org.swim2d.gui;
  requires com.fasterxml.jackson.databind;
  requires com.opencsv;
  requires xchart;

  // picocli sets the annotated fields of swim-report's commands.
  opens org.swim2d.report to info.picocli;
}
