#!/usr/bin/env bash
# Reproduces the paper (docs/results.md): every experiment of docs/original.md section 7 and the paper's comparisons,
# seeds 1..5 each, one JVM per run (--threads 1) in a pool of `nproc` jobs; keeps the best run of each experiment
# in params/, evaluates it and regenerates docs/results.md and docs/images/ with dist/swim-report.jar.
#
#   scripts/reproduce-paper.sh            # everything (about 13 minutes on 2 cores, see docs/results.md)
#   JOBS=4 scripts/reproduce-paper.sh     # another pool size; the results do not depend on it
#   SKIP_RUNS=1 scripts/reproduce-paper.sh   # only params/ and the report, from the runs already in $OUT
#
# Runs go to runs/paper/<character>_<experiment>[.legacy-<switches>]/seed<S>/ (the run folder) with eval.json
# (evaluate --json of its params.csv) and trace.csv (evaluate --trace) beside it.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
OUT=${OUT:-runs/paper}
JOBS=${JOBS:-$(nproc)}
SEEDS=${SEEDS:-"1 2 3 4 5"}
OPT="java -jar $ROOT/dist/swim-optimize.jar"
start=$(date +%s)

if [[ -z "${SKIP_BUILD:-}" ]]; then
  mvn -B -q -DskipTests package
fi

# character experiment legacy; longest first so the pool ends together.
# docs/original.md section 7, then the comparisons of paper sections 4 and 7.3.
GROUPS_LIST="
humanCrawl default -
humanFly default -
tadpole default -
tadpoleGaussMotor default -
tadpoleSineMotor default -
humanCrawlRefTraj default -
humanFlyRefTraj default -
humanFlyRefTraj default reaction-torque
humanFlyTimePhase default -
humanFlyTimePhase default reaction-torque
humanFlyPolyTraj default -
tadpole highIters -
paddle default -
paddle speed1 -
paddle speed2 -
paddle speed3 -
paddle energy1 -
paddle energy2 -
paddle energy3 -
paddle orientation1 -
paddle orientation2 -
paddle orientation3 -
tadpole medIters -
tadpole lowIters -
"

group_dir() { # character experiment legacy
  local d="$1_$2"
  [[ "$3" != "-" ]] && d="$d.legacy-$3"
  echo "$OUT/$d"
}

run_one() { # character experiment legacy seed
  local c=$1 e=$2 l=$3 s=$4 dir
  dir=$(group_dir "$c" "$e" "$l")/seed$s
  local legacy=()
  [[ "$l" != "-" ]] && legacy=(--legacy "$l")
  local exp=()
  [[ "$e" != "default" ]] && exp=("$e")
  rm -rf "$dir"
  mkdir -p "$(dirname "$dir")"
  $OPT "$c" "${exp[@]}" --seed "$s" --threads 1 --quiet --out "$dir" "${legacy[@]}" > "$dir.log" 2>&1
  $OPT evaluate "$c" "${exp[@]}" "$dir/params.csv" --json --trace "$dir/trace.csv" "${legacy[@]}" > "$dir/eval.json"
  echo "$(date +%T) done $c $e $l seed $s"
}
export -f run_one group_dir
export OUT OPT

if [[ -z "${SKIP_RUNS:-}" ]]; then
  rm -rf "$OUT"
  mkdir -p "$OUT"
  echo "$GROUPS_LIST" | while read -r c e l; do
    [[ -z "$c" ]] && continue
    for s in $SEEDS; do echo "$c $e $l $s"; done
  done | xargs -P "$JOBS" -L 1 bash -c 'run_one "$@"' _
fi
runs_done=$(date +%s)

# The best seed of each experiment (lowest cost, ties to the lower seed) becomes the curated parameter file.
echo "$GROUPS_LIST" | while read -r c e l; do
  [[ -z "$c" || "$l" != "-" ]] && continue
  best=$(java -jar dist/swim-report.jar best "$(group_dir "$c" "$e" "$l")")
  if [[ "$e" == "default" ]]; then target="params/$c.csv"; else target="params/${c}_$e.csv"; fi
  cp "$best/params.csv" "$target"
  echo "$target <- $best"
done

# Figures and docs/results.md (the corrections table comes from docs/data/corrections.csv, scripts/corrections.sh;
# the timing sentence is measured only when the runs are made, and kept in docs/data/timing.md).
timing=()
[[ -z "${SKIP_RUNS:-}" ]] && timing=(--started "$start" --runs-seconds $((runs_done - start)))
java -jar dist/swim-report.jar report --runs "$OUT" --params params --docs docs --jobs "$JOBS" "${timing[@]}"
end=$(date +%s)
echo "reproduce-paper: $((end - start)) s in total ($((runs_done - start)) s building and running, pool of $JOBS)"
