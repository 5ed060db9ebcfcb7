#!/usr/bin/env bash
# One task of a sweep as an element of a Slurm job array (docs/sweeps.md). Submit from the project folder:
#
#   N=$(java -jar dist/swim-optimize.jar sweep sweeps/example.json --tasks)
#   sbatch --array=0-$((N - 1)) scripts/sweep.sbatch sweeps/example.json /shared/runs/example
#
# Each element runs `sweep SPEC --out DIR --task $SLURM_ARRAY_TASK_ID` (--task auto), which writes only its own
# run folder DIR/<cell>/seed<S>/, so elements never collide on a shared filesystem. A preempted or requeued
# element resumes its run; a completed one is skipped. Then: java -jar dist/swim-optimize.jar collect DIR.
#SBATCH --job-name=swim2d-sweep
#SBATCH --cpus-per-task=1
#SBATCH --requeue
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: sbatch --array=0-<N-1> scripts/sweep.sbatch SPEC.json DIR" >&2
  exit 2
fi
home=${SWIM2D_HOME:-${SLURM_SUBMIT_DIR:-$PWD}}
exec java -jar "$home/dist/swim-optimize.jar" sweep "$1" --out "$2" --task auto --threads "${SLURM_CPUS_PER_TASK:-1}"
