#!/bin/bash
# One shard of a sweep per Slurm array task (task K of N runs the runs with index mod N = K
# into $OUT/shard-K-of-N). Submit the array and its merge with tools/cluster/submit.sh; a
# requeued or resubmitted task resumes its shard without redoing runs. Threads: the
# task's --cpus-per-task (submit.sh passes it, default 1; testbed reads SLURM_CPUS_PER_TASK).
#SBATCH --job-name=testbed-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
: "${SWEEP:?set SWEEP to the sweep file}" "${OUT:?set OUT to the results directory}"
k=${SLURM_ARRAY_TASK_ID:?submit as a job array (--array=0-N-1)}
n=${SLURM_ARRAY_TASK_COUNT:?submit as a job array (--array=0-N-1)}
exec "${TESTBED:-testbed}" sweep run "$SWEEP" --out "$OUT/shard-$k-of-$n" --shard "$k/$n" --resume --no-plots --progress
