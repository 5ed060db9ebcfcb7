#!/usr/bin/env bash
# The morphology experiments (docs/morphology.md): each body-and-stroke character against the same creature with
# its fixed body, same experiment, same budget of evaluations, seeds 1..5:
#
#   tadpoleEnergy vs tadpoleBody   reach 5 m in 10 s with the least energy; the tail segments' lengths and widths
#                                  free at the tadpole's own total area
#   fishCruise    vs fishFin       cruise at 0.5 m/s with the least energy; the tail fin's shape free at its area
#
# then evaluates every run, prints the comparison and writes it into docs/morphology.md (between its markers), with
# the pictures in docs/images/ (swim-report morphology).
#
#   scripts/morphology.sh                  # everything: the runs took 651 s on 2 cores shared with other work
#   SKIP_RUNS=1 scripts/morphology.sh      # only the comparison and pictures, from the runs already in $OUT
#   SEEDS="1 2" JOBS=1 scripts/morphology.sh
#   PAIRS=fishCruise:fishFin ITERATIONS=400 SEEDS="1 2" OUT=runs/morphology-long DOCS=runs/morphology-long/docs \
#     scripts/morphology.sh
#                                          # a longer budget for both sides (--iterations), reported elsewhere
#
# Runs go to $OUT/<character>_default/seed<S>/ (the run folder, with eval.json = evaluate --json of its params.csv).
# At most $JOBS JVMs at once (default 2), each --threads 1 and under nice: the results do not depend on either.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
OUT=${OUT:-runs/morphology}
JOBS=${JOBS:-2}
SEEDS=${SEEDS:-"1 2 3 4 5"}
JARS=${JARS:-$ROOT/dist}
DOCS=${DOCS:-docs}
PAIRS=${PAIRS:-"tadpoleEnergy:tadpoleBody fishCruise:fishFin"}
start=$(date +%s)

if [[ -z "${SKIP_BUILD:-}" && -z "${SKIP_RUNS:-}" ]]; then
  mvn -B -q -DskipTests package
fi
OPT="nice java -jar $JARS/swim-optimize.jar"

run_one() { # character seed
  local c=$1 s=$2 dir
  dir=$OUT/${c}_default/seed$s
  rm -rf "$dir"
  mkdir -p "$(dirname "$dir")"
  $OPT "$c" --seed "$s" --threads 1 --quiet --out "$dir" ${ITERATIONS:+--iterations "$ITERATIONS"} > "$dir.log" 2>&1
  $OPT evaluate "$c" "$dir/params.csv" --json > "$dir/eval.json"
  echo "$(date +%T) done $c seed $s ($(grep -o 'best cost [^ ]*' "$dir.log"))"
}
export -f run_one
export OUT OPT ITERATIONS

if [[ -z "${SKIP_RUNS:-}" ]]; then
  for pair in $PAIRS; do
    for c in ${pair/:/ }; do
      for s in $SEEDS; do
        echo "$c $s"
      done
    done
  done | xargs -P "$JOBS" -n 2 bash -c 'run_one "$0" "$1"'
  echo "runs: $(( $(date +%s) - start )) s"
fi

pairs=()
for pair in $PAIRS; do
  pairs+=(--pair "$pair")
done
# The comparison (printed, and written into $DOCS/morphology.md) and the pictures: the bodies found beside the
# file's, a strip of the best fixed and free runs, a GIF of the best free one (swim-gui's render).
nice java -jar "$JARS/swim-report.jar" morphology --runs "$OUT" "${pairs[@]}" --docs "$DOCS"
echo "total: $(( $(date +%s) - start )) s"
