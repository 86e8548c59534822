#!/bin/bash
# A skipjet plan as a Slurm job array (one shard per task) plus a merge
# job that starts when every task has succeeded.
#
#   sbatch --array=1-16 sweep.sbatch PLAN.lua OUTDIR [THREADS]
#
# Each task runs `skipjet sweep PLAN.lua --out OUTDIR --resume`: the shard
# comes from SLURM_ARRAY_TASK_ID / _MIN / _STEP / _COUNT, the rows go to
# OUTDIR/shard-K-of-N/ (OUTDIR on a file system every node sees). The
# first task to start submits the merge, which writes OUTDIR/points.csv,
# stats.csv and events.csv. A task that was preempted or timed out is
# resubmitted as it was (`sbatch --array=K ...`): --resume continues it,
# and the merge waits for the new job as well (scontrol update it).
#SBATCH --job-name=skipjet-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=skipjet-sweep-%A_%a.log
set -euo pipefail
plan=${1:?usage: sbatch --array=1-N sweep.sbatch PLAN.lua OUTDIR [THREADS]}
out=${2:?usage: sbatch --array=1-N sweep.sbatch PLAN.lua OUTDIR [THREADS]}
threads=${3:-${SLURM_CPUS_PER_TASK:-1}}
skipjet=${SKIPJET:-skipjet}

mkdir -p "$out"
# the merge job, once per array (mkdir is atomic on a shared file system)
if [ -n "${SLURM_ARRAY_JOB_ID:-}" ] && mkdir "$out/.merge-submitted" 2>/dev/null; then
    sbatch --job-name=skipjet-merge --dependency="afterok:${SLURM_ARRAY_JOB_ID}" \
        --output="skipjet-merge-${SLURM_ARRAY_JOB_ID}.log" \
        --wrap="$skipjet merge '$out'"
fi
exec "$skipjet" sweep "$plan" --out "$out" --threads "$threads" --resume
