#!/bin/bash
# Submits a sweep to Slurm as a job array of SHARDS tasks (sweep.sbatch) and its merge
# (merge.sbatch) once every task has succeeded (--dependency=afterok).
#   tools/cluster/submit.sh SWEEP OUT SHARDS [sbatch options for the array...]
# e.g. tools/cluster/submit.sh scenes/sweeps/random-methods.yaml /scratch/me/rm 16 --cpus-per-task=8
# TESTBED names the testbed executable the jobs run (default: testbed on PATH).
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,6p' "$0" >&2
  exit 2
fi
sweep=$(realpath "$1") out=$(realpath -m "$2") shards=$3
shift 3
case $shards in '' | *[!0-9]* | 0) echo "submit.sh: SHARDS must be a whole number >= 1, not '$shards'" >&2; exit 2 ;; esac
here=$(dirname "$(realpath "$0")")
testbed=${TESTBED:-testbed}
[[ $testbed == */* ]] && testbed=$(realpath "$testbed")  # the jobs run in $out, not here
"$testbed" sweep check "$sweep" >/dev/null  # a bad sweep file fails here, not on the cluster
mkdir -p "$out"
array=$(sbatch --parsable --array=0-$((shards - 1)) --chdir="$out" \
  --export=ALL,SWEEP="$sweep",OUT="$out",TESTBED="$testbed" "$@" "$here/sweep.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --chdir="$out" \
  --export=ALL,OUT="$out",SHARDS="$shards",TESTBED="$testbed" "$here/merge.sbatch")
echo "submitted array job $array ($shards shards) and merge job $merge; results in $out/merged"
