#!/usr/bin/env bash
# Reproduces the swimming human of docs/human.md from scratch and checks the bar of issue 6.
#
#   scripts/human-swim.sh [character] [--threads T] [--out DIR]
#
# character: humanCrawlSwim (default). Runs the optimizer with the settings the curated file was made with
# (the character's default experiment, 2 restarts, seed 1: deterministic for any thread count), then replays the
# result with `evaluate --json` for 10 s in the default fluid and with density and drag at x0.8 and x1.2, and
# prints PASS/FAIL per criterion. Exit status 0 only if every criterion passes. Needs dist/swim-optimize.jar
# (built with `mvn -B -q -DskipTests package` if missing). No other tools than bash, awk and java.
set -euo pipefail
cd "$(dirname "$0")/.."

character=humanCrawlSwim
threads=2
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --threads) threads="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) character="$1"; shift ;;
  esac
done
case "$character" in
  humanCrawlSwim) restarts=2; seed=1 ;;
  *) echo "unknown character '$character' (known: humanCrawlSwim)" >&2; exit 2 ;;
esac
[ -n "$out" ] || out="runs/${character}-repro-$(date +%Y%m%d-%H%M%S)"
jar=dist/swim-optimize.jar
[ -f "$jar" ] || mvn -B -q -DskipTests package

start=$(date +%s)
echo "== optimizing $character (restarts $restarts, seed $seed, threads $threads) -> $out"
java -jar "$jar" "$character" --restarts "$restarts" --seed "$seed" --threads "$threads" --quiet --out "$out"
params="$out/params.csv"
echo "== optimized in $(( $(date +%s) - start )) s; checking $params"

# value KEY JSON: a number from evaluate --json
value() { printf '%s' "$2" | sed -n "s/.*\"$1\":\([^,}]*\).*/\1/p"; }
fails=0
check() { # name value op bound
  if awk -v v="$2" -v b="$4" "BEGIN { exit !(v $3 b) }"; then r=PASS; else r=FAIL; fails=$((fails + 1)); fi
  printf '%-4s  %-44s %12.4f %s %s\n' "$r" "$1" "$2" "$3" "$4"
}
evaluate() { java -jar "$jar" evaluate "$character" "$params" --seconds 10 --json "$@"; }

j=$(evaluate)
check "mean_speed (10 s)" "$(value mean_speed "$j")" ">=" 0.5
check "min_window_speed_2s" "$(value min_window_speed_2s "$j")" ">" 0
check "max_abs_angle_deviation (rad)" "$(value max_abs_angle_deviation "$j")" "<" 0.5
check "max_depth (m)" "$(value max_depth "$j")" "<=" 0.5
for flags in "--density 0.88" "--density 1.32" "--drag 0.56" "--drag 0.84" \
    "--density 0.88 --drag 0.56" "--density 0.88 --drag 0.84" "--density 1.32 --drag 0.56" \
    "--density 1.32 --drag 0.84"; do
  # shellcheck disable=SC2086
  j=$(evaluate $flags)
  check "mean_speed with $flags" "$(value mean_speed "$j")" ">=" 0.3
done
echo "== $fails criteria failed; total $(( $(date +%s) - start )) s"
[ "$fails" -eq 0 ]
