#!/usr/bin/env bash
# Regenerates the tables of docs/steering.md, "Measured on courses never optimized on": each creature's steering
# stroke along 20 courses drawn at random from seed 1000 (the steer experiments optimize on courses of seed 1), still
# and disturbed (a push, a current), with `swim-optimize courses ... --markdown`. Run from anywhere; needs
# dist/swim-optimize.jar (mvn -B -DskipTests package). A few minutes (16 physics sub-steps per control step).
#   EXTRA="--substeps 32" scripts/steering-random.sh --print   # the same rows at half the step, printed, docs untouched
set -euo pipefail
cd "$(dirname "$0")/.."
JAR=${JAR:-dist/swim-optimize.jar}
SEED=${SEED:-1000}
COUNT=${COUNT:-20}
EXTRA=${EXTRA:-}
DOC=docs/steering.md
PRINT=0
[ "${1:-}" = --print ] && PRINT=1

# creature, experiment or -, parameter file, limits (--speed V --slack F, or - for the experiment's), push impulse
# (N s up: 0.5 m/s times the creature's mass as `courses` prints it, kg per m of the 2-D world's depth: tadpole
# 0.358, eel 0.162, fish 0.393, turtle 0.160, manta 0.117, human 0.778)
STROKES=(
  "tadpoleGaitCourse|-|params/tadpoleGaitCourse.csv|--speed 0.4|0.18"
  "eelCourse|-|params/eelCourse.csv|--speed 0.4|0.08"
  "eelCourse|steer|params/eelCourse_steer.csv|-|0.08"
  "fishGaitCourse|steer|params/fishGaitCourse_steer.csv|-|0.2"
  "turtle|steer|params/turtle_steer.csv|-|0.08"
  "manta|steer|params/manta_steer.csv|-|0.06"
  "humanFlyGaitCourse|steer|params/humanFlyGaitCourse_steer.csv|-|0.39"
  "fishGaitCourse|-|params/fishGaitCourse.csv|--speed 0.3|0.2"
  "humanFlyGaitCourse|-|params/humanFlyGaitCourse.csv|--speed 0.7 --slack 2|0.39"
)

courses() { # creature experiment file limits [options...]
  local c=$1 e=$2 f=$3 l=$4
  shift 4
  local words=("$c")
  [ "$e" != - ] && words+=("$e")
  words+=("$f")
  local limits=()
  [ "$l" != - ] && read -r -a limits <<<"$l"
  local extra=()
  [ -n "$EXTRA" ] && read -r -a extra <<<"$EXTRA"
  java -jar "$JAR" courses "${words[@]}" --seed "$SEED" --count "$COUNT" "${limits[@]}" "${extra[@]}" "$@" --markdown
}

table() { # extra options for every row
  echo "| creature | stroke | time limits (legs) | courses with every waypoint in time | waypoints in time (reached at all) | finish / last limit, median (largest) | work per course, J | mean power, W/kg: median (largest) |"
  echo "|---|---|---|---|---|---|---|---|"
  for s in "${STROKES[@]}"; do
    IFS='|' read -r c e f l j <<<"$s"
    [ -f "$f" ] || { echo "| $c | $f | missing | | | | | |"; continue; }
    case "$1" in
      still) courses "$c" "$e" "$f" "$l" ;;
      push) courses "$c" "$e" "$f" "$l" --push "4,0,$j" ;;
      current) courses "$c" "$e" "$f" "$l" --current 0.1,-0.05 ;;
    esac
  done
}

replace() { # marker, content: the lines between <!-- marker:begin --> and <!-- marker:end -->
  python3 - "$DOC" "$1" "$2" <<'PY'
import sys
path, marker, body = sys.argv[1], sys.argv[2], sys.argv[3]
text = open(path).read()
begin, end = "<!-- %s:begin -->\n" % marker, "<!-- %s:end -->" % marker
i, j = text.index(begin) + len(begin), text.index(end)
open(path, "w").write(text[:i] + body.rstrip("\n") + "\n" + text[j:])
PY
}

if [ "$PRINT" = 1 ]; then
  for m in still push current; do echo "$m${EXTRA:+ ($EXTRA)}:"; table "$m"; done
  exit 0
fi
replace random-courses "$(table still)"
replace random-push "$(table push)"
replace random-current "$(table current)"
echo "regenerated $DOC (seed $SEED, $COUNT courses per creature)"
