#!/bin/bash
# Runs a sweep as SHARDS shards with GNU parallel (on this machine, or on others with
# parallel's -S/--sshloginfile given in PARALLEL_OPTS: every machine then needs testbed
# and a shared OUT), then merges them into OUT/merged.
#   tools/cluster/parallel.sh SWEEP OUT SHARDS [THREADS_PER_SHARD]
# As many shards run at once on a machine as its CPUs hold THREADS_PER_SHARD (default 1).
# A shard that fails stops the others at once (--halt now,fail=1; their finished runs are
# kept) and the script exits with that shard's status. Run it again to resume.
# The executable: $TESTBED, else <this repository>/build/testbed, else testbed on PATH.
set -euo pipefail
usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; }
# shellcheck source-path=SCRIPTDIR source=common.sh
. "$(dirname "$(realpath "$0")")/common.sh"
for arg; do case $arg in -h | --help) usage; exit 0 ;; esac; done
if [ $# -lt 3 ] || [ $# -gt 4 ]; then
  usage >&2
  exit 2
fi
# Absolute paths: with -S the commands run in the remote home directory.
sweep=$(realpath "$1") out=$(realpath -m "$2") shards=$3 threads=${4:-1}
count parallel.sh SHARDS "$shards"
count parallel.sh THREADS_PER_SHARD "$threads"
command -v parallel >/dev/null ||
  { echo "parallel.sh: GNU parallel is not installed (apt-get install parallel; tools/setup.sh installs it)" >&2; exit 2; }
find_testbed parallel.sh
"$testbed" sweep check "$sweep" >/dev/null
mkdir -p "$out"
# Jobs per machine as a share of its CPUs (parallel's -j N% counts each machine's own, and
# runs at least one); options in PARALLEL_OPTS come later and win.
share=$((100 / threads))
status=0
# shellcheck disable=SC2086  # PARALLEL_OPTS is a list of options
seq 0 $((shards - 1)) | parallel --halt now,fail=1 -j "$((share > 0 ? share : 1))%" ${PARALLEL_OPTS:-} \
  "$testbed" sweep run "$sweep" --out "$out/shard-{}-of-$shards" --shard "{}/$shards" -j "$threads" --resume --no-plots -q ||
  status=$?
if ((status != 0)); then
  echo "parallel.sh: a shard failed with exit $status (its command and its message, if it had time to print one," \
    "are above); the other shards were stopped. Run the same command again to resume." >&2
  exit "$status"
fi
shard_dirs=()
for ((k = 0; k < shards; k++)); do shard_dirs+=("$out/shard-$k-of-$shards"); done
if [ -e "$out/merged/sweep.json" ]; then
  echo "parallel.sh: $out/merged already holds the merged results"
else
  "$testbed" sweep merge "${shard_dirs[@]}" --out "$out/merged"
fi
