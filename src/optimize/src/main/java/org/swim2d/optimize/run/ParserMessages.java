package org.swim2d.optimize.run;

import org.swim2d.control.base.Messages;

/** What a run folder's readers quote of a parser's message. */
final class ParserMessages {
  private ParserMessages() {}

  /** A parser's message up to its first line break (Jackson adds the source there), cut to a value's length. */
  static String firstLine(String message) {
    if (message == null) {
      return "malformed";
    }
    int nl = message.indexOf('\n');
    String first = nl < 0 ? message : message.substring(0, nl);
    return first.length() <= 2 * Messages.VALUE_CHARS ? first : Messages.value(first);
  }
}
