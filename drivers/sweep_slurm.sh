#!/bin/bash
# A drum_kokkos sweep on a Slurm cluster: one job-array task per case, then
# a merge job that builds sweep.csv and regime_map.png from the case folders.
#
#   drivers/sweep_slurm.sh OUT_DIR SWEEP_OPTIONS...
#
#   e.g. drivers/sweep_slurm.sh /scratch/$USER/santos-map --scene santos --dim 2 \
#            --cells 96 --revs 3 --omega 0.3:16:8:log --fill 0.1,0.2,0.314,0.45
#
# Task K runs `drum_kokkos sweep SWEEP_OPTIONS --out OUT_DIR --case K` on
# RANKS_PER_CASE ranks (srun): case K of the LISTs, omega-major, into its own
# folder (`drum_kokkos sweep ... --list` prints them). A task whose case is
# already done exits at once, so submitting the same command again reruns
# only the cases that did not finish (timed out, preempted, node failure).
# The merge job runs after every task has ended, whatever their status
# (afterany), and exits 3 if any case failed or did not finish.
#
# Environment:
#   DRUM_KOKKOS      the executable (default: drum_kokkos on PATH, then build/drivers/)
#   RANKS_PER_CASE   MPI ranks of each case (default 1: a 2D case)
#   MAX_PARALLEL     at most this many tasks at once (the array's %N throttle)
#   SBATCH_OPTIONS   more sbatch options for the case tasks: partition,
#                    account, --time, --gpus-per-task ...
#   SBATCH           the sbatch command (default sbatch)
set -euo pipefail

if [ $# -lt 3 ]; then
  sed -n '2,24p' "$0" >&2
  exit 2
fi
OUT=$1
shift
HERE=$(cd "$(dirname "$0")" && pwd)
if [ -z "${DRUM_KOKKOS:-}" ]; then
  DRUM_KOKKOS=$(command -v drum_kokkos || echo "$HERE/../build/drivers/drum_kokkos")
fi
RANKS=${RANKS_PER_CASE:-1}
SBATCH=${SBATCH:-sbatch}

# Bad input (a LIST, a scene value of any case, the folder) stops here, with
# drum_kokkos's one-line message, before anything is submitted.
N=$("$DRUM_KOKKOS" sweep "$@" --out "$OUT" --list | wc -l)
mkdir -p "$OUT/slurm"

sweep_cmd=$(printf '%q ' "$DRUM_KOKKOS" sweep "$@" --out "$OUT")
throttle=${MAX_PARALLEL:+%$MAX_PARALLEL}

# shellcheck disable=SC2086  # SBATCH_OPTIONS is a list of options
array_job=$($SBATCH --parsable --job-name=drum-sweep --array="0-$((N - 1))$throttle" \
  --ntasks="$RANKS" --output="$OUT/slurm/case_%a.log" ${SBATCH_OPTIONS:-} \
  --wrap "srun $sweep_cmd --case \$SLURM_ARRAY_TASK_ID")
array_job=${array_job%%;*}

merge_job=$($SBATCH --parsable --job-name=drum-sweep-merge --dependency="afterany:$array_job" \
  --ntasks=1 --output="$OUT/slurm/merge.log" --wrap "$sweep_cmd --merge")
merge_job=${merge_job%%;*}

echo "sweep_slurm: $N cases in array job $array_job, merge job $merge_job; results in $OUT (sweep.csv, regime_map.png)"
