#!/bin/bash
# tools/cluster/submit.sh on a real one-node Slurm cluster (tools/cluster/one_node_slurm.sh):
# an array of 3 shards and its merge give the one-process results.csv and summary.json byte
# for byte, the sbatch options reach both jobs; a task cancelled mid-way leaves the merge
# pending for ever, and running submit.sh again recovers the same bytes. Skipped (77) where
# slurm-wlm and munge are not installed or the daemons do not start, unless
# TESTBED_REQUIRE_SLURM=1 (as .ci/run sets), where that fails the test.
#   slurm_test.sh TESTBED SOURCE_DIR WORK_DIR
set -euo pipefail
testbed=$1 source=$2 work=$3
submit=$source/tools/cluster/submit.sh cluster=$source/tools/cluster/one_node_slurm.sh

unavailable() {
  if [ "${TESTBED_REQUIRE_SLURM:-0}" = 1 ]; then
    echo "FAIL (TESTBED_REQUIRE_SLURM=1): $1" >&2
    exit 1
  fi
  echo "skipped: $1" >&2
  exit 77
}
fail() { echo "FAIL: $1" >&2; exit 1; }

for tool in munged mungekey slurmctld slurmd sbatch squeue scancel sinfo scontrol; do
  command -v "$tool" >/dev/null || unavailable "$tool is not installed (apt-get install slurm-wlm munge)"
done
rm -rf "$work"
mkdir -p "$work"
cd "$work"
# A port of its own, so a cluster the developer runs on the default one is left alone.
"$cluster" start "$work/cluster" --port 26817 || unavailable "the one-node cluster did not start (above)"
trap '"$cluster" stop "$work/cluster"' EXIT
export SLURM_CONF=$work/cluster/slurm.conf TESTBED=$testbed

# docs/cluster.md shows the slurm.conf the script writes, for DIR=/tmp/slurm, the default
# port, a machine `vm` and a user `you`; the NodeName line is the machine's own.
shown=$(sed -n '/^<!-- one_node_slurm.sh conf -->$/,/^<!-- \/one_node_slurm.sh conf -->$/p' "$source/docs/cluster.md" |
  sed '1,2d;$d' | sed '$d' | grep -v '^NodeName=')
written=$(grep -v '^NodeName=' "$SLURM_CONF" | sed -e "s|$work/cluster|/tmp/slurm|g" -e "s/^\(Slurm[d]*User\)=$(id -un)\$/\1=you/" \
  -e "s/^SlurmctldHost=$(hostname -s)(/SlurmctldHost=vm(/" -e 's/^SlurmctldPort=26817$/SlurmctldPort=16817/' \
  -e 's/^SlurmdPort=26818$/SlurmdPort=16818/')
[ "$shown" = "$written" ] || fail "docs/cluster.md's slurm.conf is not what one_node_slurm.sh writes:
$(diff <(echo "$shown") <(echo "$written"))"

# wait_for: until the array and merge jobs last submitted have left the queue (at most 5
# minutes).
wait_for() {
  for _ in $(seq 1500); do
    squeue --me -h -o %F | grep -qx -e "$array" -e "$merge" || return 0
    sleep 0.2
  done
  squeue --me >&2
  fail "jobs $array and $merge did not end within 5 minutes"
}

# same_as_one_process OUT: the merge's results are the unsharded sweep's, byte for byte.
same_as_one_process() {
  local file
  for file in results.csv summary.json; do
    cmp "$1/merged/$file" one/$file || fail "$1/merged/$file differs from one process's"
  done
}

# rows FILE: the rows of a results.csv (0 before it exists).
rows() { if [ -e "$1" ]; then echo $(($(wc -l <"$1") - 1)); else echo 0; fi; }

# submit OUT [OPTIONS...]: submit.sh's array and merge job ids, in $array and $merge.
submit() {
  local out=$1
  shift
  "$submit" sweep.yaml "$out" 3 "$@" >"$out.out" 2>"$out.err" || fail "submit.sh $out: $(cat "$out.err")"
  read -r array merge < <(sed -n 's/^submitted array job \([0-9]*\) .* merge job \([0-9]*\);.*/\1 \2/p' "$out.out")
  [ -n "$merge" ] || fail "submit.sh printed no job ids: $(cat "$out.out")"
}

# cancel_task0 OUT: cancels the array's task 0 once it has run 3 runs; its runs in $done_rows.
cancel_task0() {
  for _ in $(seq 600); do (($(rows "$1/shard-0-of-3/results.csv") >= 3)) && break; sleep 0.1; done
  scancel "${array}_0"
  sleep 1
  done_rows=$(rows "$1/shard-0-of-3/results.csv")
  ((done_rows >= 3 && done_rows < 60)) || fail "task 0 was not cancelled mid-way: $done_rows of 60 runs"
  [ "$(squeue -h -j "$merge" -o %T)" = PENDING ] || fail "the merge $merge is not pending after the cancel"
}

# recovered OUT [waits]: submit.sh again cancelled the old merge, which never ran (and with
# `waits`, started the new array after the old one); the new task 0 resumed its shard; the
# merged results are one process's.
recovered() {
  local old_array=$array old_merge=$merge
  submit "$1"
  grep -q "cancelled the pending merge job $old_merge " "$1.err" || fail "the pending merge $old_merge was not cancelled: $(cat "$1.err")"
  if [ "${2:-}" = waits ]; then
    grep -qF "the array starts after job(s) $old_array of an earlier submission end" "$1.err" ||
      fail "the new array does not wait for the old one: $(cat "$1.err")"
  fi
  wait_for
  same_as_one_process "$1"
  if compgen -G "$1/testbed-merge.*-$old_merge.out" >/dev/null; then fail "the cancelled merge $old_merge ran"; fi
  cat "$1"/testbed-sweep.*-"${array}"_0.out | tr '\r' '\n' | grep -qF "60 runs ($done_rows resumed)" ||
    fail "the resubmitted task 0 did not resume its $done_rows runs"
  echo "ok: $1: task 0 of array $old_array cancelled after $done_rows of 60 runs; submit.sh again = one process"
}

# The dynamic plant, so that a shard's 60 runs last a few seconds and one can be cancelled
# mid-way.
cat >sweep.yaml <<EOF
name: slurm-test
scene: $source/scenes/paper/constant-velocity-ppf.yaml
seed: 3
set:
  plant: dynamic
methods:
  ppf: {controller.cost: ppf}
  lqr: {controller: {type: lqr, Q: [50, 50, 1, 1, 30], R: [5, 5]}}
samples: 90
random:
  obstacles[0].motion.velocity: [{uniform: [-0.4, 0]}, {normal: {mean: -0.2, std: 0.1}}]
EOF
"$testbed" sweep run sweep.yaml --out one -j 2 --no-plots -q

# More CPUs than the node has: refused before anything is submitted.
too_many=$(($(sinfo -h -N -o %c) + 1))
if "$submit" sweep.yaml big 3 -c "$too_many" 2>big.err; then fail "-c $too_many was submitted"; fi
grep -q "no node has more than" big.err || fail "-c $too_many: $(cat big.err)"
[ -z "$(squeue --me -h)" ] || fail "-c $too_many left jobs in the queue"
[ ! -e big ] || fail "-c $too_many made its OUT"

# 1. The array and its merge; the options reach both jobs (a partition that is not the
# default one, a time limit).
scontrol create PartitionName=second Nodes=ALL Default=NO State=UP
# A comma in OUT: the jobs must not read it as the end of a path.
submit with,comma -p second --time=00:10:00
for job in "$array" "$merge"; do
  limits=$(squeue -h -j "$job" -o '%P %l' | sort -u)
  [ "$limits" = "second 10:00" ] || fail "job $job runs with '$limits', not the partition and time given"
done
wait_for
same_as_one_process with,comma
[ ! -e with ] || fail "the jobs wrote into 'with', the part of OUT before its comma"
echo "ok: 3 tasks and the merge = one process in 'with,comma'; -p and --time reached both jobs"

# 2. Task 0 cancelled mid-way, the other tasks finish: the merge pends for ever.
submit never
cancel_task0 never
for _ in $(seq 600); do
  [ "$(squeue -h -j "$merge" -o %r)" = DependencyNeverSatisfied ] && break
  sleep 0.1
done
[ "$(squeue -h -j "$merge" -o '%T %r')" = "PENDING DependencyNeverSatisfied" ] ||
  fail "the merge $merge: $(squeue -h -j "$merge" -o '%T %r')"
recovered never

# 3. submit.sh again at once, the other tasks still running: the new array waits for them,
# so no shard has two writers.
submit running
cancel_task0 running
recovered running waits
