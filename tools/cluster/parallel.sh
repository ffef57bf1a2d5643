#!/bin/bash
# Runs a sweep as SHARDS shards with GNU parallel (on this machine, or on others with
# parallel's -S/--sshloginfile given in PARALLEL_OPTS: every machine then needs testbed
# and a shared OUT), then merges them into OUT/merged.
#   tools/cluster/parallel.sh SWEEP OUT SHARDS [THREADS_PER_SHARD]
# A shard that stopped is resumed when the command is run again.
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,6p' "$0" >&2
  exit 2
fi
# Absolute paths: with -S the commands run in the remote home directory.
sweep=$(realpath "$1") out=$(realpath -m "$2") shards=$3 threads=${4:-1}
case $shards in '' | *[!0-9]* | 0) echo "parallel.sh: SHARDS must be a whole number >= 1, not '$shards'" >&2; exit 2 ;; esac
testbed=${TESTBED:-testbed}
[[ $testbed == */* ]] && testbed=$(realpath "$testbed")
"$testbed" sweep check "$sweep" >/dev/null
mkdir -p "$out"
# shellcheck disable=SC2086  # PARALLEL_OPTS is a list of options
seq 0 $((shards - 1)) | parallel --halt now,fail=1 ${PARALLEL_OPTS:-} \
  "$testbed" sweep run "$sweep" --out "$out/shard-{}-of-$shards" --shard "{}/$shards" -j "$threads" --resume --no-plots -q
shard_dirs=()
for ((k = 0; k < shards; k++)); do shard_dirs+=("$out/shard-$k-of-$shards"); done
if [ -e "$out/merged/sweep.json" ]; then
  echo "parallel.sh: $out/merged already holds the merged results"
else
  "$testbed" sweep merge "${shard_dirs[@]}" --out "$out/merged"
fi
