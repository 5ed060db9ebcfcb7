#!/usr/bin/env bash
# Do the CMA-ES strategy constants explain the reproduction's paddle speed gap (docs/results.md)? Runs paddle speed1,
# speed2 and speed3
# (200 generations each, as configured) for seeds 1..30 under both --strategy commons and --strategy original,
# and prints per experiment and strategy: the median best cost over seeds 1..5 (the reproduction's bar), the median and
# interquartile range over seeds 1..30, the original program's median over its 5 runs (docs/original.md section 13.2), and
# how many of the 30 seeds end below that median.
#
#   scripts/cma-strategies.sh                # builds if needed; about 5 minutes on 2 cores
#   JOBS=1 scripts/cma-strategies.sh         # another pool size (at most 2 JVMs by default); results do not change
#   SKIP_RUNS=1 scripts/cma-strategies.sh    # only the table, from the runs already in $OUT
#
# One JVM per strategy and seed runs the three experiments one after the other (--threads 1); the runs go to
# runs/cma-strategies/<strategy>/seed<S>/paddle_speed<K>/ and the table reads the cost line of each params.csv.
# Quartiles are linearly interpolated (Q(p) at rank 1 + p (n - 1) of the sorted values).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
OUT=${OUT:-runs/cma-strategies}
JOBS=${JOBS:-2}
SEEDS=${SEEDS:-$(seq 1 30)}
JAR=$ROOT/dist/swim-optimize.jar
EXPERIMENTS="speed1 speed2 speed3"
STRATEGIES="commons original"
start=$(date +%s)

if [[ ! -f "$JAR" ]] || [[ -n "$(find src pom.xml -name target -prune -o -newer "$JAR" -type f -print -quit)" ]]; then
  echo "building $JAR"
  mvn -B -q -DskipTests package
fi

run_one() { # strategy seed
  local dir="$OUT/$1/seed$2"
  rm -rf "$dir"
  mkdir -p "$dir"
  # shellcheck disable=SC2086
  java -jar "$JAR" paddle $EXPERIMENTS --seed "$2" --strategy "$1" --threads 1 --quiet --out "$dir" \
    > "$dir.log" 2>&1 || { echo "FAILED $1 seed $2 (see $dir.log)" >&2; return 1; }
  echo "$(date +%T) done $1 seed $2"
}
export -f run_one
export OUT JAR EXPERIMENTS

if [[ -z "${SKIP_RUNS:-}" ]]; then
  for s in $STRATEGIES; do
    for seed in $SEEDS; do
      echo "$s $seed"
    done
  done | xargs -P "$JOBS" -n 2 bash -c 'run_one "$0" "$1"'
fi

cost_of() { # strategy seed experiment
  sed -n 's/^# cost: //p' "$OUT/$1/seed$2/paddle_$3/params.csv"
}

# Median, Q1 and Q3 of the numbers on stdin.
stats() {
  sort -g | awk '{ v[NR] = $1 }
    function q(p,   r, lo) { r = 1 + p * (NR - 1); lo = int(r); return lo >= NR ? v[NR] : v[lo] + (r - lo) * (v[lo + 1] - v[lo]) }
    END { if (NR == 0) { print "nan nan nan"; exit } printf "%.1f %.1f %.1f\n", q(0.5), q(0.25), q(0.75) }'
}

declare -A ORIGINAL=([speed1]=265.9 [speed2]=663.3 [speed3]=1558.3)
echo
printf "%-14s %-9s %11s %12s %22s %4s %14s %9s\n" experiment strategy "median 1-5" "median 1-30" "IQR 1-30 (Q1 .. Q3)" n \
  "original med." "< orig."
for e in $EXPERIMENTS; do
  for s in $STRATEGIES; do
    five=$(for seed in 1 2 3 4 5; do cost_of "$s" "$seed" "$e"; done | stats)
    all=$(for seed in $SEEDS; do cost_of "$s" "$seed" "$e"; done)
    n=$(echo "$all" | grep -c .)
    read -r m q1 q3 <<< "$(echo "$all" | stats)"
    below=$(echo "$all" | awk -v o="${ORIGINAL[$e]}" '$1 < o' | grep -c . || true)
    printf "%-14s %-9s %11s %12s %22s %4s %14s %9s\n" "paddle $e" "$s" "${five%% *}" "$m" "$q1 .. $q3" "$n" \
      "${ORIGINAL[$e]}" "$below/$n"
  done
done
# The landscape near the start: the original found speed2 costs <= 672 within its first 66 evaluations in 2 of its
# 5 runs (671.6 at #44, 662.6 at #66; docs/original.md section 13.2). How often does a run here, by the same evaluation count?
echo
printf "%-14s %-9s %26s %26s\n" experiment strategy "best by eval 66 (min/med)" "runs <= 672 by eval 66"
for s in $STRATEGIES; do
  early=$(for seed in $SEEDS; do
    awk -F, 'NR > 1 && $3 <= 66 { b = $4 } END { print b }' "$OUT/$s/seed$seed/paddle_speed2/history.csv"
  done | sort -g)
  n=$(echo "$early" | grep -c .)
  hits=$(echo "$early" | awk '$1 <= 672' | grep -c . || true)
  printf "%-14s %-9s %26s %26s\n" "paddle speed2" "$s" "$(echo "$early" | head -1 | xargs printf %.1f) / $(echo "$early" | stats | cut -d" " -f1)" "$hits/$n (original: 2/5)"
done
echo
echo "per-seed costs: $OUT/<strategy>/seed<S>/paddle_<experiment>/params.csv; $(( $(date +%s) - start )) s"
