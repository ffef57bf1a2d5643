#!/bin/bash
# Submits a sweep to Slurm as a job array of SHARDS tasks (sweep.sbatch, one shard each) and
# its merge (merge.sbatch) once every task has succeeded (--dependency=afterok).
#   tools/cluster/submit.sh SWEEP OUT SHARDS [--cpus-per-task N] [sbatch options...]
# e.g. tools/cluster/submit.sh scenes/sweeps/random-methods.yaml /scratch/me/rm 16 -c 8 -p short
# --cpus-per-task (-c; default 1) sets each task's CPUs, which are its threads; every other
# sbatch option (-p, --account, --time, --qos, ...) goes to the array and to the merge.
# Run it again with the same arguments after a task was cancelled or failed: it cancels the
# merge still pending for OUT, and submits the array (finished shards end at once, a stopped
# one resumes) and a new merge, after whatever of OUT's jobs is still in the queue.
# The executable: $TESTBED, else <this repository>/build/testbed, else testbed on PATH.
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
if [ $# -lt 3 ]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
sweep=$(realpath "$1") out=$(realpath -m "$2") shards=$3
shift 3
case $shards in '' | *[!0-9]* | 0) echo "submit.sh: SHARDS must be a whole number >= 1, not '$shards'" >&2; exit 2 ;; esac
here=$(dirname "$(realpath "$0")")

# The options: --cpus-per-task is the array's; the ones this script sets are refused.
cpus=1 partition='' both=()
while (($#)); do
  case $1 in
    -c | --cpus-per-task) [ $# -ge 2 ] || { echo "submit.sh: $1 needs a value" >&2; exit 2; }; cpus=$2; shift ;;
    --cpus-per-task=*) cpus=${1#*=} ;;
    -c*) cpus=${1#-c} ;;
    -a | -a* | --array | --array=* | -d | -d* | --dependency | --dependency=* | -J | -J* | --job-name | --job-name=* | \
      -D | -D* | --chdir | --chdir=* | --export | --export=* | --wrap | --wrap=*)
      echo "submit.sh: $1 is set by submit.sh itself; leave it out" >&2; exit 2 ;;
    -p | --partition) [ $# -ge 2 ] || { echo "submit.sh: $1 needs a value" >&2; exit 2; }; partition=$2; both+=("$1" "$2"); shift ;;
    --partition=*) partition=${1#*=}; both+=("$1") ;;
    -p*) partition=${1#-p}; both+=("$1") ;;
    *) both+=("$1") ;;
  esac
  shift
done
case $cpus in '' | *[!0-9]* | 0) echo "submit.sh: --cpus-per-task must be a whole number >= 1, not '$cpus'" >&2; exit 2 ;; esac

# A task asking for more CPUs than any node has pends forever without a word from Slurm.
# (Skipped when sinfo cannot answer.)
if largest=$(sinfo -h -N ${partition:+-p "$partition"} -o %c 2>/dev/null | sort -n | tail -n 1) && [ -n "$largest" ] &&
  ((cpus > largest)); then
  echo "submit.sh: --cpus-per-task $cpus: no node${partition:+ of partition $partition} has more than $largest CPUs;" \
    "the tasks would never start" >&2
  exit 2
fi

# shellcheck source-path=SCRIPTDIR source=find_testbed.sh
. "$here/find_testbed.sh"
find_testbed submit.sh
"$testbed" sweep check "$sweep" >/dev/null  # a bad sweep file fails here, not on the cluster

# The jobs of OUT are found by name: the directory's base name and a hash of its path.
tag=$(printf '%s' "$(basename "$out")" | tr -c 'A-Za-z0-9._-' '_' | cut -c1-40).$(printf '%s' "$out" | sha256sum | cut -c1-8)
array_name=testbed-sweep.$tag merge_name=testbed-merge.$tag

# What an earlier submission of OUT left in the queue: a merge still pending (after a task
# was cancelled it waits for ever, DependencyNeverSatisfied) is cancelled; everything else
# there must end before the new array starts, so that no shard has two writers.
queue=$(squeue --me -h -n "$array_name,$merge_name" -o '%F %i %j %T %r') ||
  { echo "submit.sh: squeue failed (above): is Slurm reachable from here?" >&2; exit 1; }
earlier=()
while read -r base id name state reason; do
  [ -n "$base" ] || continue
  if [ "$name" = "$merge_name" ] && [ "$state" = PENDING ]; then
    scancel "$id"
    echo "submit.sh: cancelled the pending merge job $id of an earlier submission ($reason)" >&2
  else
    earlier+=("$base")
  fi
done <<<"$queue"
after=$(printf '%s\n' "${earlier[@]}" | sort -un | paste -sd: | sed 's/^://')
if [ -n "$after" ]; then
  echo "submit.sh: the array starts after job(s) ${after//:/, } of an earlier submission end" >&2
fi

mkdir -p "$out"
array=$(sbatch --parsable --array=0-$((shards - 1)) --job-name="$array_name" --cpus-per-task="$cpus" \
  ${after:+--dependency=afterany:"$after"} --chdir="$out" \
  --export=ALL,SWEEP="$sweep",OUT="$out",TESTBED="$testbed" "${both[@]}" "$here/sweep.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --job-name="$merge_name" --chdir="$out" \
  --export=ALL,OUT="$out",SHARDS="$shards",TESTBED="$testbed" "${both[@]}" "$here/merge.sbatch") || {
  echo "submit.sh: the array job $array is queued but its merge could not be submitted (sbatch said why above);" \
    "run submit.sh again with the same arguments once that is fixed" >&2
  exit 1
}
merge=${merge%%;*}
echo "submitted array job $array ($shards shards, $cpus CPU(s) each) and merge job $merge; results in $out/merged"
