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
usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; }
here=$(dirname "$(realpath "$0")")
# shellcheck source-path=SCRIPTDIR source=common.sh
. "$here/common.sh"
for arg; do case $arg in -h | --help) usage; exit 0 ;; esac; done
if [ $# -lt 3 ]; then
  usage >&2
  exit 2
fi
sweep=$(realpath "$1") out=$(realpath -m "$2") shards=$3
shift 3
count submit.sh SHARDS "$shards"
[ ! -e "$out" ] || [ -d "$out" ] || { echo "submit.sh: OUT $out exists and is not a directory" >&2; exit 2; }

# The options. --cpus-per-task is the array's; the ones this script sets (and the logs'
# names, which the recovery reads) are refused, also abbreviated, as sbatch would take
# any unambiguous prefix of a long option.
refused=(array chdir dependency error export job-name output wrap)
cpus=1 partition='' both=()
while (($#)); do
  if [[ $1 == --?* ]]; then
    name=${1#--} name=${name%%=*}
    for full in "${refused[@]}" cpus-per-task partition; do
      if [[ $full == "$name"?* ]]; then
        echo "submit.sh: $1: write the option out in full (--$full?)" >&2
        exit 2
      fi
    done
  fi
  case $1 in
    -c | --cpus-per-task) [ $# -ge 2 ] || { echo "submit.sh: $1 needs a value" >&2; exit 2; }; cpus=$2; shift ;;
    --cpus-per-task=*) cpus=${1#*=} ;;
    -c*) cpus=${1#-c} ;;
    -a | -a* | -D | -D* | -d | -d* | -e | -e* | -J | -J* | -o | -o* | --array | --array=* | --chdir | --chdir=* | \
      --dependency | --dependency=* | --error | --error=* | --export | --export=* | --job-name | --job-name=* | \
      --output | --output=* | --wrap | --wrap=*)
      echo "submit.sh: $1 is set by submit.sh itself; leave it out" >&2
      exit 2 ;;
    -p | --partition) [ $# -ge 2 ] || { echo "submit.sh: $1 needs a value" >&2; exit 2; }; partition=$2; both+=("$1" "$2"); shift ;;
    --partition=*) partition=${1#*=}; both+=("$1") ;;
    -p*) partition=${1#-p}; both+=("$1") ;;
    *) both+=("$1") ;;
  esac
  shift
done
count submit.sh --cpus-per-task "$cpus"

# A task asking for more CPUs than any node has pends for ever without a word from Slurm.
# (Skipped when sinfo cannot answer.)
if largest=$(sinfo -h -N ${partition:+-p "$partition"} -o %c 2>/dev/null | sort -n | tail -n 1) &&
  [[ $largest =~ ^[0-9]+$ ]] && ((cpus > largest)); then
  echo "submit.sh: --cpus-per-task $cpus: no node${partition:+ of partition $partition} has more than $largest CPUs;" \
    "the tasks would never start" >&2
  exit 2
fi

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

# The jobs read their paths from the environment (--export=ALL), not from --export's list,
# which a comma in a path would split.
made_out=''
[ -e "$out" ] || { mkdir -p "$out"; made_out=1; }
array=$(SWEEP=$sweep OUT=$out TESTBED=$testbed sbatch --parsable --array=0-$((shards - 1)) --job-name="$array_name" \
  --cpus-per-task="$cpus" ${after:+--dependency=afterany:"$after"} --chdir="$out" --export=ALL "${both[@]}" \
  "$here/sweep.sbatch") || {
  [ -z "$made_out" ] || rmdir "$out"
  echo "submit.sh: nothing was submitted (sbatch said why above)" >&2
  exit 1
}
array=${array%%;*}
[[ $array =~ ^[0-9]+$ ]] || { echo "submit.sh: sbatch answered '$array', not a job id: was the array submitted?" >&2; exit 1; }
merge=$(OUT=$out SHARDS=$shards TESTBED=$testbed sbatch --parsable --dependency=afterok:"$array" \
  --job-name="$merge_name" --chdir="$out" --export=ALL "${both[@]}" "$here/merge.sbatch") || {
  echo "submit.sh: the array job $array is queued but its merge could not be submitted (sbatch said why above);" \
    "run submit.sh again with the same arguments once that is fixed" >&2
  exit 1
}
merge=${merge%%;*}
echo "submitted array job $array ($shards shards, $cpus CPU(s) each) and merge job $merge; results in $out/merged"
