#!/bin/bash
# Runs a sweep as SHARDS shards with GNU parallel (on this machine, or on others with
# parallel's -S/--sshloginfile given in PARALLEL_OPTS: every machine then needs testbed
# and a shared OUT), then merges them into OUT/merged.
#   tools/cluster/parallel.sh SWEEP OUT SHARDS [THREADS_PER_SHARD]
# A shard that fails stops the others at once (--halt now,fail=1; their finished runs are
# kept) and the script exits with that shard's status. Run it again to resume.
# The executable: $TESTBED, else <this repository>/build/testbed, else testbed on PATH.
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
if [ $# -lt 3 ]; then
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
# Absolute paths: with -S the commands run in the remote home directory.
sweep=$(realpath "$1") out=$(realpath -m "$2") shards=$3 threads=${4:-1}
case $shards in '' | *[!0-9]* | 0) echo "parallel.sh: SHARDS must be a whole number >= 1, not '$shards'" >&2; exit 2 ;; esac
case $threads in '' | *[!0-9]* | 0) echo "parallel.sh: THREADS_PER_SHARD must be a whole number >= 1, not '$threads'" >&2; exit 2 ;; esac
# shellcheck source-path=SCRIPTDIR source=find_testbed.sh
. "$(dirname "$(realpath "$0")")/find_testbed.sh"
find_testbed parallel.sh
"$testbed" sweep check "$sweep" >/dev/null
mkdir -p "$out"
status=0
# shellcheck disable=SC2086  # PARALLEL_OPTS is a list of options
seq 0 $((shards - 1)) | parallel --halt now,fail=1 ${PARALLEL_OPTS:-} \
  "$testbed" sweep run "$sweep" --out "$out/shard-{}-of-$shards" --shard "{}/$shards" -j "$threads" --resume --no-plots -q ||
  status=$?
if ((status != 0)); then
  echo "parallel.sh: a shard failed (exit $status; its message is above); the others were stopped." \
    "Run the same command again to resume." >&2
  exit "$status"
fi
shard_dirs=()
for ((k = 0; k < shards; k++)); do shard_dirs+=("$out/shard-$k-of-$shards"); done
if [ -e "$out/merged/sweep.json" ]; then
  echo "parallel.sh: $out/merged already holds the merged results"
else
  "$testbed" sweep merge "${shard_dirs[@]}" --out "$out/merged"
fi
