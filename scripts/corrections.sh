#!/usr/bin/env bash
# The with-and-without runs of each correction of docs/original.md section 0 (the reproduction), apart from
# the runs of reproduce-paper.sh: every experiment below runs with seeds 1..5 under `--legacy <switch>`; its
# corrected twin (and a legacy run reproduce-paper.sh already made) is copied from runs/paper when that has it,
# else run here too.
# Writes docs/data/corrections.csv (medians over the seeds) and regenerates docs/results.md.
#
#   scripts/corrections.sh                 # everything (about 25 minutes on 2 idle cores)
#   SEEDS="1 2 3" scripts/corrections.sh   # fewer seeds
# A second call runs only what is missing (a run counts once its eval.json exists); FRESH=1 starts over.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
OUT=${OUT:-runs/corrections}
PAPER=${PAPER:-runs/paper}
JOBS=${JOBS:-$(nproc)}
SEEDS=${SEEDS:-"1 2 3 4 5"}
OPT="java -jar $ROOT/dist/swim-optimize.jar"

if [[ -z "${SKIP_BUILD:-}" ]]; then
  mvn -B -q -DskipTests package
fi

# character experiment legacy-switch: the correction each switch undoes (docs/architecture.md).
PAIRS="
humanFly default human-motors
humanFly default motor-clip
tadpoleSineMotor default motor-clip
tadpole highIters pd-sign
humanFlyRefTraj default pd-sign
humanFlyRefTraj default reaction-torque
humanCrawlRefTraj default reaction-torque
humanFlyRefTraj default duplicate-joints
humanCrawlRefTraj default crawl-offset
humanFlyRefTraj default orientation-wrap
paddle orientation3 orientation-wrap
humanFlyRefTraj default energy-sum
tadpole highIters statistics
paddle speed3 motor-clip
tadpole highIters all
paddle speed1 all
paddle speed2 all
paddle speed3 all
humanFlyRefTraj default all
"

run_one() { # character experiment legacy seed
  local c=$1 e=$2 l=$3 s=$4 d="$1_$2"
  [[ "$l" != "-" ]] && d="$d.legacy-$l"
  local dir="$OUT/$d/seed$s"
  local legacy=() exp=()
  [[ "$l" != "-" ]] && legacy=(--legacy "$l")
  [[ "$e" != "default" ]] && exp=("$e")
  rm -rf "$dir"
  mkdir -p "$(dirname "$dir")"
  $OPT "$c" "${exp[@]}" --seed "$s" --threads 1 --quiet --out "$dir" "${legacy[@]}" > "$dir.log" 2>&1
  $OPT evaluate "$c" "${exp[@]}" "$dir/params.csv" --json "${legacy[@]}" > "$dir/eval.json"
  echo "$(date +%T) done $c $e $l seed $s"
}
export -f run_one
export OUT OPT

[[ -n "${FRESH:-}" ]] && rm -rf "$OUT"
mkdir -p "$OUT"
{
  echo "$PAIRS" | while read -r c e l; do
    [[ -z "$c" ]] && continue
    # runs/paper already has some legacy runs (reaction-torque) and the corrected twins: copied, not rerun
    for s in $SEEDS; do
      if [[ -f "$PAPER/${c}_$e.legacy-$l/seed$s/eval.json" ]]; then
        mkdir -p "$OUT/${c}_$e.legacy-$l"
        rm -rf "$OUT/${c}_$e.legacy-$l/seed$s"
        cp -r "$PAPER/${c}_$e.legacy-$l/seed$s" "$OUT/${c}_$e.legacy-$l/seed$s"
      elif [[ ! -f "$OUT/${c}_$e.legacy-$l/seed$s/eval.json" ]]; then
        echo "$c $e $l $s" # runs finished by an earlier call are kept (the runs are deterministic)
      fi
    done
    for s in $SEEDS; do
      if [[ -f "$PAPER/${c}_$e/seed$s/eval.json" ]]; then
        mkdir -p "$OUT/${c}_$e"
        rm -rf "$OUT/${c}_$e/seed$s"
        cp -r "$PAPER/${c}_$e/seed$s" "$OUT/${c}_$e/seed$s"
      elif [[ ! -f "$OUT/${c}_$e/seed$s/eval.json" ]]; then
        echo "$c $e - $s"
      fi
    done
  done
} | sort -u | xargs -P "$JOBS" -L 1 bash -c 'run_one "$@"' _

java -jar dist/swim-report.jar corrections --runs "$OUT" --out docs/data/corrections.csv
if [[ -d "$PAPER" ]]; then
  java -jar dist/swim-report.jar report --runs "$PAPER" --params params --docs docs --jobs "$JOBS"
fi
