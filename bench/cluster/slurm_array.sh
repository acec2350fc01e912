#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# One shard of physplan-bench per task of a Slurm job array; merge the shards when all are done:
#
#   jobid=$(sbatch --parsable --array=1-8 bench/cluster/slurm_array.sh OUT --runs 10)
#   sbatch --dependency=afterok:$jobid --wrap "physplan-bench merge OUT/shard-* --out OUT/merged"
#
# OUT: a folder every node sees (shard K writes OUT/shard-K); the arguments after it are
# physplan-bench's flags, the same for every task (not --shard, --out or --workers, set here).
# Tasks 1..N must be the whole array (--array=1-N): task K runs shard K/N. A task that was cut
# short is run again with the same command; --resume goes on where it stopped.
# $PHYSPLAN_BENCH: the program (default: physplan-bench on PATH; or an own executable that
# calls physplan::bench::main).
#SBATCH --job-name=physplan-bench
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
set -euo pipefail
out=${1:?usage: sbatch --array=1-N slurm_array.sh OUT [physplan-bench flags...]}
shift
: "${SLURM_ARRAY_TASK_ID:?not in a Slurm job array (sbatch --array=1-N)}"
n=${SLURM_ARRAY_TASK_COUNT:?not in a Slurm job array (sbatch --array=1-N)}
k=$SLURM_ARRAY_TASK_ID
bench=${PHYSPLAN_BENCH:-physplan-bench}
resume=()
[ -s "$out/shard-$k/results.jsonl" ] && resume=(--resume)
exec "$bench" "$@" --shard "$k/$n" --workers "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$out/shard-$k" "${resume[@]}"
