#!/bin/bash
# A one-node Slurm cluster on this machine, to try the Slurm recipes without a cluster:
# munged, slurmctld and slurmd bound to 127.0.0.1, all their files (configuration, keys,
# state, logs) in DIR. Needs Debian's slurm-wlm and munge (apt-get install slurm-wlm munge).
#   tools/cluster/one_node_slurm.sh start DIR [--port P]   start them (slurmctld on port P,
#                                                            default 16817; slurmd on P+1)
#   tools/cluster/one_node_slurm.sh stop DIR               stop them, by the PIDs in DIR/run
#   tools/cluster/one_node_slurm.sh conf DIR [--port P]    print the slurm.conf start writes
# Then point Slurm's commands at it: export SLURM_CONF=DIR/slurm.conf
set -euo pipefail
usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
case ${1:-} in -h | --help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
[ $# -ge 2 ] || usage
action=$1 dir=$(realpath -m "$2") port=16817
shift 2
while (($#)); do
  case $1 in
    --port) [ $# -ge 2 ] || usage; port=$2; shift ;;
    *) echo "one_node_slurm.sh: unknown argument '$1'" >&2; usage ;;
  esac
  shift
done
case $port in '' | *[!0-9]*) echo "one_node_slurm.sh: --port must be a port number, not '$port'" >&2; exit 2 ;; esac
((port >= 1024 && port < 65535)) || { echo "one_node_slurm.sh: --port must be in 1024..65534, not $port" >&2; exit 2; }
marker="# Written by tools/cluster/one_node_slurm.sh for a one-node test cluster."
# DIR's path goes into slurm.conf, where a space or a comma would end it.
[[ $dir =~ ^[A-Za-z0-9._/+-]+$ ]] ||
  { echo "one_node_slurm.sh: DIR '$dir' may hold only letters, digits and . _ + - / (it goes into slurm.conf)" >&2; exit 2; }

# The node as slurmd sees it (CPUs, sockets, cores, memory), bound to 127.0.0.1.
conf() {
  local host node
  host=$(hostname -s)
  node=$(slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]* //')
  cat <<EOF
$marker
ClusterName=testbed
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
# Listen on 127.0.0.1 only, not on every interface.
CommunicationParameters=NoInAddrAny,NoCtldInAddrAny
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/run/munge.socket
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
# No cgroups: plain processes, no CPU binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
}

# running PID: the process runs (a zombie, which an init that does not reap leaves, does not).
running() {
  local stat
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
  stat=${stat##*) }
  [ "${stat%% *}" != Z ]
}

# ours NAME PID: PID is this cluster's NAME (munged, slurmctld or slurmd): it runs, under
# that name, started with a path in DIR. Anything else a PID file names is left alone.
ours() {
  [[ $2 =~ ^[0-9]+$ ]] && running "$2" && [ "$(cat "/proc/$2/comm" 2>/dev/null)" = "$1" ] &&
    tr '\0' '\n' <"/proc/$2/cmdline" 2>/dev/null | grep -qF "$dir/"
}

# alive NAME: this cluster's NAME runs (its PID file names it).
alive() { [ -s "$dir/run/$1.pid" ] && ours "$1" "$(cat "$dir/run/$1.pid")"; }

# made_here: DIR holds a configuration this script wrote.
made_here() { [ -e "$dir/slurm.conf" ] && head -n 1 "$dir/slurm.conf" | grep -qxF "$marker"; }

stop() {
  local name pid
  made_here || { echo "one_node_slurm.sh: $dir holds no cluster this script started; nothing stopped" >&2; exit 2; }
  # Jobs still in the queue first: their processes would outlive slurmd.
  if alive slurmctld && SLURM_CONF=$dir/slurm.conf scancel --me 2>/dev/null; then
    for _ in $(seq 50); do
      [ -z "$(SLURM_CONF=$dir/slurm.conf squeue --me -h 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  local stopped=0
  for name in slurmd slurmctld munged; do
    alive "$name" || continue
    stopped=$((stopped + 1))
    pid=$(cat "$dir/run/$name.pid")
    kill "$pid"
    for _ in $(seq 100); do ours "$name" "$pid" || break; sleep 0.1; done
    if ours "$name" "$pid"; then kill -9 "$pid"; fi
    echo "one_node_slurm.sh: stopped $name (pid $pid)" >&2
  done
  ((stopped > 0)) || echo "one_node_slurm.sh: no daemon of $dir was running" >&2
}

# listening PORT: something accepts connections on 127.0.0.1:PORT.
listening() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# fail MESSAGE: say why start failed, with the daemons' last log lines, and stop what started.
fail() {
  echo "one_node_slurm.sh: $1" >&2
  for log in "$dir"/log/*.log; do [ -e "$log" ] && { echo "--- $log" >&2; tail -n 15 "$log" >&2; }; done
  stop
  exit 1
}

start() {
  local tool
  for tool in munged mungekey slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null || { echo "one_node_slurm.sh: $tool is not installed (apt-get install slurm-wlm munge)" >&2; exit 2; }
  done
  if [ -e "$dir/slurm.conf" ] && ! made_here; then
    echo "one_node_slurm.sh: $dir/slurm.conf was not written by this script; choose another DIR" >&2
    exit 2
  elif [ ! -e "$dir/slurm.conf" ] && [ -n "$(ls -A "$dir" 2>/dev/null)" ]; then
    echo "one_node_slurm.sh: $dir is not empty; choose a new or empty DIR" >&2
    exit 2
  fi
  alive slurmctld && { echo "one_node_slurm.sh: a cluster already runs in $dir" >&2; exit 2; }
  local p
  for p in "$port" $((port + 1)); do
    if listening "$p"; then
      echo "one_node_slurm.sh: port $p is in use on 127.0.0.1; choose others with --port" >&2
      exit 2
    fi
  done
  # munged wants its socket's directories open to all and its key's closed to others.
  mkdir -p "$dir"/{run,munge,state,spool,log}
  chmod 755 "$dir" "$dir/run"
  chmod 700 "$dir/munge"
  [ -e "$dir/munge/munge.key" ] || mungekey --create --keyfile="$dir/munge/munge.key"
  conf >"$dir/slurm.conf"
  export SLURM_CONF=$dir/slurm.conf
  munged --socket="$dir/run/munge.socket" --key-file="$dir/munge/munge.key" --pid-file="$dir/run/munged.pid" \
    --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" || fail "munged did not start"
  slurmctld -f "$dir/slurm.conf" || fail "slurmctld did not start"
  slurmd -f "$dir/slurm.conf" || fail "slurmd did not start"
  for _ in $(seq 150); do
    [[ $(sinfo -h -o %T 2>/dev/null) =~ ^(idle|mixed|allocated)$ ]] && {
      echo "one_node_slurm.sh: a one-node cluster runs in $dir (slurmctld on 127.0.0.1:$port);" \
        "export SLURM_CONF=$dir/slurm.conf" >&2
      return 0
    }
    sleep 0.2
  done
  fail "the node did not come up within 30 s (sinfo: $(sinfo -h -o '%T %E' 2>&1))"
}

case $action in
  start) start ;;
  stop) stop ;;
  conf) conf ;;
  *) usage ;;
esac
