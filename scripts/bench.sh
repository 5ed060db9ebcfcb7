#!/usr/bin/env bash
# Performance benchmarks (docs/performance.md). Not a test: nothing here fails on a slow machine.
#
#   1. episode vs bare JBox2D vs fluid alone, per character, interleaved in one warm JVM (Interleaved), and the
#      same benchmarks under JMH with the GC profiler (allocation per step); one table (BenchReport); the steering
#      layers against the same episode and bare JBox2D (SteeringOverhead); then what
#      building an optimized body per evaluation costs, and its allocation per step (BodyBuildBench);
#   2. end to end, as whole commands: tadpole highIters, 300 human iterations, 4 restarts on 1 vs 2 threads, and
#      the optimizer's overhead (time outside episodes); the default engine: one restart's evaluations per second
#      on 2 threads over 1 (tadpole highIters, humanFlySwim) and the per-generation checkpoint's cost, side by side
#      in one JVM (EngineScaling); tadpole highIters end to end against the original's 4.53 s, and the fixed cost
#      of a short run, plain and with a class-data archive (JDK CDS), in alternating fresh JVMs;
#   3. the outside check: evaluate tadpole params/tadpole.csv --seconds 3601 minus --seconds 1801, each in a fresh
#      JVM, against bare JBox2D timed the same way.
#
# Usage, from anywhere:  scripts/bench.sh [--no-build] [--skip-e2e] [--engine-only]
# Environment: BENCH_OUT (output folder, default runs/bench-<time>), INTERLEAVED_SECONDS (per character, default
# 12), SWIM2D_ORIGINAL_PARAMS (the original's parameter files, used where params/ lacks one; default
# src/optimize/src/test/resources/original-params, the checkout's copies).
# Takes about 5 minutes on 2 cores. Everything it measures is also written to the output folder.
set -euo pipefail
cd "$(dirname "$0")/.."

build=1
e2e=1
engine_only=0
for a in "$@"; do
  case "$a" in
    --no-build) build=0 ;;
    --skip-e2e) e2e=0 ;;
    --engine-only) engine_only=1 ;;
    *) echo "usage: scripts/bench.sh [--no-build] [--skip-e2e] [--engine-only]" >&2; exit 2 ;;
  esac
done

out=$(realpath -m "${BENCH_OUT:-runs/bench-$(date +%Y%m%d-%H%M%S)}")
mkdir -p "$out"
jar=src/bench/target/benchmarks.jar
opt=dist/swim-optimize.jar
orig=${SWIM2D_ORIGINAL_PARAMS:-src/optimize/src/test/resources/original-params}
props=(-Dswim2d.originalParams="$orig")

if [ "$build" = 1 ] || [ ! -f "$jar" ]; then
  echo "building (mvn -B -q -DskipTests package) ..." >&2
  # Another build in the same tree can clash on target/ folders: wait and retry once.
  mvn -B -q -DskipTests package >"$out/build.log" 2>&1 || { sleep 30; mvn -B -q -DskipTests package >"$out/build.log" 2>&1; }
fi

median() { sort -g | awk '{v[NR]=$1} END {if (NR==0) print "nan"; else if (NR%2) print v[(NR+1)/2]; else print (v[NR/2]+v[NR/2+1])/2}'; }
now() { date +%s%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", (b-a)/1e9}'; }
# A whole command: wall (date), user + sys (GNU time); prints "wall cpu".
timed() {
  local log=$1
  shift
  local t0 t1
  t0=$(now)
  /usr/bin/time -f "%U %S" -o "$out/time.tmp" "$@" >"$log" 2>&1
  t1=$(now)
  echo "$(secs "$t0" "$t1") $(awk '{printf "%.2f", $1 + $2}' "$out/time.tmp")"
}

{
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), load $(cut -d' ' -f1-3 /proc/loadavg)"
  java -version 2>&1 | head -1
} | tee "$out/machine.txt" >&2


# The default engine (docs/performance.md, "The search loop"). The original program's tadpole highIters, measured
# side by side with swim2d on this machine type when the goal was set: 4.53 s wall, median of 5 (its five
# time-seeded runs of docs/original.md section 13.2: 4.62 s).
ORIGINAL_TADPOLE_HIGHITERS_S=4.53
engine() {
  echo "engine 1/3: one restart, 1 vs 2 threads and the checkpoint, side by side in one JVM (EngineScaling) ..." >&2
  # One restart each: tadpole highIters as configured (50 generations); humanFlySwim's first 30 generations (a whole
  # restart is 200, three minutes on one thread).
  java -cp "$jar" org.swim2d.bench.EngineScaling tadpole highIters "${ENGINE_ROUNDS:-5}" >>"$out/engine.txt" 2>"$out/engine.log"
  java -cp "$jar" org.swim2d.bench.EngineScaling humanFlySwim - "${ENGINE_ROUNDS:-5}" 30 >>"$out/engine.txt" 2>>"$out/engine.log"
  awk -F'\t' '$1=="SCALING" {printf "one restart of %s %s (%d evaluations): %.0f evaluations/s on 1 thread, %.0f on 2: %.2fx (goal >= 1.8); a checkpoint after every generation: %.3f %% of the run on the search thread (goal < 1 %%; wall time with and without a run folder: %+.2f %%, median of rounds)\n", $2, $3, $4, $5, $6, $7, 100 * $9, 100 * $8}' "$out/engine.txt"
  echo "engine 2/3: tadpole highIters --seed 1 whole and --iterations 1, plain and with a class-data archive, 5 alternating rounds ..." >&2
  # The class-data archive (JDK CDS) of a short run's classes, made once; -XX:SharedArchiveFile maps it at start.
  # A JVM option, so users pass it through JAVA_OPTS (docs/performance.md, "The search loop").
  cds="$out/swim-optimize.jsa"
  rm -rf "$out/cds-train"
  java -XX:ArchiveClassesAtExit="$cds" -jar "$opt" tadpole highIters --iterations 1 --seed 1 --quiet \
    --out "$out/cds-train" >"$out/cds-train.log" 2>&1
  for round in 1 2 3 4 5; do
    for w in plain cds; do
      flags=(); [ "$w" = cds ] && flags=(-XX:SharedArchiveFile="$cds")
      rm -rf "$out/th-$w"
      read -r wall cpu < <(timed "$out/th-$w.log" java "${flags[@]}" -jar "$opt" tadpole highIters --seed 1 --quiet --out "$out/th-$w")
      echo "$wall $cpu" >>"$out/th-$w.txt"
      rm -rf "$out/one-$w"
      read -r wall cpu < <(timed "$out/one-$w.log" java "${flags[@]}" -jar "$opt" tadpole highIters --iterations 1 --seed 1 --quiet --out "$out/one-$w")
      echo "$wall $cpu" >>"$out/one-$w.txt"
    done
    read -r wall cpu < <(timed "$out/version.log" java -jar "$opt" --version)
    echo "$wall $cpu" >>"$out/version.txt"
    read -r wall cpu < <(timed "$out/evaluate.log" java -jar "$opt" evaluate tadpole highIters params/tadpole_highIters.csv --json)
    echo "$wall $cpu" >>"$out/evaluate.txt"
  done
  col() { awk -v c="$2" '{print $c}' "$out/$1.txt" | median; }
  awk -v on="$(col th-plain 1)" -v cds="$(col th-cds 1)" -v cpu="$(col th-plain 2)" -v o="$ORIGINAL_TADPOLE_HIGHITERS_S" 'BEGIN {
    printf "tadpole highIters --seed 1 end to end: %.2f s wall (%.2f s CPU; with the class-data archive: %.2f s); the original'"'"'s %.2f s was measured on another machine: %.2fx as is\n", on, cpu, cds, o, on / o }'
  if [ -n "${BASELINE:-}" ]; then
    # Side by side with an earlier swim2d (BASELINE=80c3857: the commit the original was measured against, 3.65 s
    # to its 4.53 s), built from git in a scratch work tree, alternating fresh JVMs on this machine.
    echo "engine 2b/3: side by side with swim2d $BASELINE (built in $out/baseline) ..." >&2
    git worktree add --detach "$out/baseline" "$BASELINE" >/dev/null 2>&1
    (cd "$out/baseline" && mvn -B -q -DskipTests package >"$out/baseline-build.log" 2>&1)
    base="$out/baseline/dist/swim-optimize.jar"
    for round in 1 2 3 4 5 6 7; do
      for v in new base; do
        j=$opt; [ "$v" = base ] && j=$base
        rm -rf "$out/side-$v"
        read -r wall cpu < <(timed "$out/side-$v.log" java -jar "$j" tadpole highIters --seed 1 --quiet --out "$out/side-$v")
        echo "$wall $cpu" >>"$out/side-$v.txt"
      done
    done
    git worktree remove --force "$out/baseline" >/dev/null 2>&1 || true
    awk -v n="$(col side-new 1)" -v b="$(col side-base 1)" -v o="$ORIGINAL_TADPOLE_HIGHITERS_S" -v rev="$BASELINE" 'BEGIN {
      printf "side by side, medians of 7 alternating runs: this build %.2f s, swim2d %s %.2f s: %.2fx; that build took 3.65 s against the original'"'"'s %.2f s (measured side by side), so this build is %.2fx the original (goal <= 0.6x)\n", n, rev, b, n / b, o, n / b * 3.65 / o }'
  fi
  echo "engine 3/3: the fixed cost of a short run (medians of the same 5 rounds) ..." >&2
  awk -v v="$(col version 1)" -v e="$(col evaluate 1)" -v p="$(col one-plain 1)" -v pc="$(col one-plain 2)" -v c="$(col one-cds 1)" -v cc="$(col one-cds 2)" 'BEGIN {
    printf "fixed cost: java -jar swim-optimize.jar --version %.2f s; evaluate (one episode) %.2f s; tadpole highIters --iterations 1 (14 evaluations and the run folder) %.2f s wall, %.2f s CPU; with the class-data archive %.2f s wall, %.2f s CPU\n", v, e, p, pc, c, cc }'
}

if [ "$engine_only" = 1 ]; then
  if [ ! -f "$opt" ]; then echo "engine: pending ($opt not built)"; exit 1; fi
  engine
  exit 0
fi

echo "1/3 interleaved episode / bare / fluid (${INTERLEAVED_SECONDS:-12} s per character) ..." >&2
java "${props[@]}" -cp "$jar" org.swim2d.bench.Interleaved "${INTERLEAVED_SECONDS:-12}" >"$out/interleaved.txt" 2>"$out/interleaved.log"
echo "    JMH with -prof gc ..." >&2
java "${props[@]}" -jar "$jar" 'org.swim2d.bench.(EpisodeBench|StepPartsBench|SteadyStepBench)' -f 1 -wi 2 -w 1 -i 3 -r 1 \
  -jvmArgs "-Dswim2d.originalParams=$orig" -prof gc -rf json -rff "$out/jmh.json" >"$out/jmh.log" 2>&1

echo "    steering: the eel along paths/course.json, follower and switched strokes (SteeringOverhead) ..." >&2
java "${props[@]}" -cp "$jar" org.swim2d.bench.SteeringOverhead "${INTERLEAVED_SECONDS:-12}" >"$out/steering.txt" 2>"$out/steering.log"

echo
java -cp "$jar" org.swim2d.bench.BenchReport "$out/interleaved.txt" "$out/jmh.json" | tee "$out/table.md"
echo
echo "steering (ms per episode; RATIO shadow/plain follower/plain switched/plain plain/bare shadow/bare follower/bare switched/bare rounds):"
cat "$out/steering.txt"
echo
echo "    building the body per evaluation (BodyBuildBench, -prof gc) ..." >&2
java "${props[@]}" -jar "$jar" 'org.swim2d.bench.BodyBuildBench' -f 1 -wi 2 -w 1 -i 3 -r 1 \
  -prof gc -rf json -rff "$out/body.json" >"$out/body.log" 2>&1
java -cp "$jar" org.swim2d.bench.BodyBuildReport "$out/body.json" | tee "$out/body.md"
echo

ep_ms() { awk -F'\t' -v c="$1" '$1=="RESULT" && $2==c && $3=="episode" {print $4}' "$out/interleaved.txt"; }

if [ "$e2e" = 0 ]; then
  echo "end to end: skipped (--skip-e2e)"
  exit 0
fi
if [ ! -f "$opt" ]; then
  echo "end to end: pending ($opt not built)"
  exit 0
fi

evals() { grep -m1 '"evaluations"' "$1/run.json" | tr -dc '0-9'; }

echo "2/3 end to end (whole commands: JVM start, JIT warm-up and the run folder's files included) ..." >&2
echo "| command | evaluations | wall s | CPU s | episodes (evals x median episode) s | outside episodes |"
echo "|---|---|---|---|---|---|"
run_e2e() {
  local name=$1 case=$2
  shift 2
  local dir="$out/e2e-$name"
  read -r wall cpu < <(timed "$dir.log" java -jar "$opt" "$@" --quiet --out "$dir")
  local n
  n=$(evals "$dir")
  local ms
  ms=$(ep_ms "$case")
  awk -v c="swim-optimize $*" -v n="$n" -v w="$wall" -v u="$cpu" -v ms="$ms" 'BEGIN {
    e = n * ms / 1000; printf "| `%s` | %d | %.2f | %.2f | %.2f | %.1f %% |\n", c, n, w, u, e, 100 * (1 - e / w) }'
  echo "$wall" >"$dir.wall"
}
run_e2e tadpole-highIters tadpole tadpole highIters
run_e2e human-300 humanFlyRefTraj humanFlyRefTraj --iterations 300
run_e2e restarts4-t1 tadpole tadpole highIters --restarts 4 --threads 1
run_e2e restarts4-t2 tadpole tadpole highIters --restarts 4 --threads 2
echo
awk -v a="$(cat "$out/e2e-restarts4-t1.wall")" -v b="$(cat "$out/e2e-restarts4-t2.wall")" \
  'BEGIN {printf "restart scaling 1 -> 2 threads (tadpole highIters --restarts 4): %.2f s / %.2f s = %.2fx\n", a, b, a / b}'
# Longer restarts, where JVM start-up weighs less; then the same with the serial collector (docs/performance.md).
run_e2e human4-t1 humanFlyRefTraj humanFlyRefTraj --iterations 300 --restarts 4 --threads 1
run_e2e human4-t2 humanFlyRefTraj humanFlyRefTraj --iterations 300 --restarts 4 --threads 2
awk -v a="$(cat "$out/e2e-human4-t1.wall")" -v b="$(cat "$out/e2e-human4-t2.wall")" \
  'BEGIN {printf "restart scaling 1 -> 2 threads (humanFlyRefTraj --iterations 300 --restarts 4): %.2f s / %.2f s = %.2fx\n", a, b, a / b}'
for t in 1 2; do
  read -r w _ < <(timed "$out/serial-t$t.log" java -XX:+UseSerialGC -jar "$opt" humanFlyRefTraj --iterations 300 \
    --restarts 4 --threads "$t" --quiet --out "$out/serial-t$t")
  echo "$w" >"$out/serial-t$t.wall"
done
awk -v a="$(cat "$out/serial-t1.wall")" -v b="$(cat "$out/serial-t2.wall")" \
  'BEGIN {printf "the same with -XX:+UseSerialGC: %.2f s / %.2f s = %.2fx\n", a, b, a / b}'

engine
echo
echo "    optimizer overhead in one JVM (CmaesSearch timing its objective) ..." >&2
java -cp "$jar" org.swim2d.bench.OverheadProbe tadpole highIters >"$out/overhead.txt" 2>&1
java -cp "$jar" org.swim2d.bench.OverheadProbe humanFlyRefTraj - 300 >>"$out/overhead.txt" 2>&1
awk -F'\t' '$1=="OVERHEAD" {printf "optimizer overhead, %s %s (%s JVM): %d evaluations, %.2f s, %.2f s in episodes -> %.2f %% outside episodes (%.2f %% between evaluations)\n",
  $2, $3, $4, $5, $6, $7, 100 * $8, 100 * $9}' "$out/overhead.txt"
echo

echo "3/3 outside check: evaluate --seconds 3601 minus --seconds 1801, fresh JVMs, 5 rounds ..." >&2
# wall (date) and CPU (user + sys, GNU time) of each command; CPU is steadier on a shared machine.
one() {
  local name=$1
  shift
  local t0 t1
  t0=$(now)
  /usr/bin/time -f "%U %S" -o "$out/time.tmp" "$@" >"$out/$name.log" 2>&1
  t1=$(now)
  echo "$(secs "$t0" "$t1") $(awk '{printf "%.2f", $1 + $2}' "$out/time.tmp")" >>"$out/$name.txt"
}
for round in 1 2 3 4 5; do
  for s in 3601 1801; do
    one "outside-eval-$s" java -jar "$opt" evaluate tadpole params/tadpole.csv --seconds "$s"
    one "outside-bare-$s" java "${props[@]}" -cp "$jar" org.swim2d.bench.BareSteps tadpole "$s"
  done
done
col() { awk -v c="$2" '{print $c}' "$out/$1.txt" | median; }
for c in 1 2; do
  what=$([ "$c" = 1 ] && echo wall || echo CPU)
  awk -v w="$what" -v e1="$(col outside-eval-3601 $c)" -v e0="$(col outside-eval-1801 $c)" \
      -v b1="$(col outside-bare-3601 $c)" -v b0="$(col outside-bare-1801 $c)" 'BEGIN {
    steps = 108000
    printf "%s: evaluate tadpole %.2f s (3601 s) - %.2f s (1801 s) = %.2f s for %d steps (%.2f us/step); bare JBox2D %.2f - %.2f = %.2f s (%.2f us/step); ratio %.2f\n",
      w, e1, e0, e1 - e0, steps, (e1 - e0) / steps * 1e6, b1, b0, b1 - b0, (b1 - b0) / steps * 1e6, (e1 - e0) / (b1 - b0) }'
done
echo "(medians of 5 rounds; over the hour the tadpole dives to ~50 m, wholly wet, unlike the 10-s episodes)"
java "${props[@]}" -cp "$jar" org.swim2d.bench.LongRun tadpole 3601 3 2>&1 | grep -v '^LONG' | tee "$out/longrun.txt"
echo "(all output in $out)"
