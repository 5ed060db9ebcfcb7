# Sourced by bin/swim-optimize and bin/swim-gui after they have found the distribution ($home) with real_path:
# launch NAME ARGS... runs lib/NAME.jar with ARGS.
# Java 17 or newer: $JAVA_HOME/bin/java if JAVA_HOME is set, else java on the PATH; JAVA_OPTS go to java.
# SWIM2D_HOME (default: this distribution) is where characters/ and params/ are looked for after the working
# directory's (README.md).
launch() {
  name=$1
  shift
  SWIM2D_HOME=${SWIM2D_HOME:-$home}
  export SWIM2D_HOME
  if [ -n "${JAVA_HOME:-}" ]; then java=$JAVA_HOME/bin/java; else java=java; fi
  if ! command -v "$java" >/dev/null 2>&1; then
    echo "$name: no java found (install Java 17 or newer, or set JAVA_HOME)" >&2
    exit 127
  fi
  set -- -jar "$home/lib/$name.jar" "$@"
  # Class-data sharing (docs/performance.md, "The search loop"): on Java 19 and newer the JVM keeps an archive of
  # the classes a run loads and maps it at the next start, a short run about 12 % sooner. The archive lives in
  # ${XDG_CACHE_HOME:-$HOME/.cache}/swim2d, one per distribution and Java; SWIM2D_CDS=off, or an archive option
  # of one's own in JAVA_OPTS, leaves it out. Java 17 and 18 run without it.
  case "${SWIM2D_CDS:-on}:${JAVA_OPTS:-}" in
    off:* | *SharedArchive* | *-Xshare*) ;;
    *)
      bin=$(real_path "$(command -v "$java")")
      major=$(sed -n 's/^JAVA_VERSION="\([0-9]*\).*/\1/p' "$(dirname "$bin")/../release" 2>/dev/null)
      cache=${XDG_CACHE_HOME:-${HOME:+$HOME/.cache}}
      if [ -n "$cache" ] && [ "${major:-0}" -ge 19 ] 2>/dev/null && mkdir -p "$cache/swim2d" 2>/dev/null; then
        key=$(printf '%s\n' "$home" "$bin" | cksum | cut -d' ' -f1)
        set -- -XX:+AutoCreateSharedArchive "-XX:SharedArchiveFile=$cache/swim2d/$name-$key.jsa" -Xlog:cds=off \
          -Xlog:cds+dynamic=off "$@"
      fi
      ;;
  esac
  # JAVA_OPTS is split into words on purpose (JAVA_OPTS="-Xmx2g -Djava.awt.headless=true").
  # shellcheck disable=SC2086
  exec "$java" ${JAVA_OPTS:-} "$@"
}
