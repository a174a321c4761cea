#!/usr/bin/env bash
# A one-node Slurm cluster on loopback for the farm tests, run as the calling user in a folder of
# its own (Debian's slurm-wlm; authentication auth/none, so no munged is needed).
#
#   slurm_test_cluster.sh start DIR   writes DIR/slurm.conf, starts slurmctld and slurmd, waits
#                                     until the node is idle; prints `export SLURM_CONF=...`
#   slurm_test_cluster.sh stop DIR    stops both daemons (by the pids in DIR) and waits for them
#
# Ports are picked free (clients hang on a busy port), so two clusters may run side by side.
set -euo pipefail

cmd=${1:?usage: slurm_test_cluster.sh start|stop DIR}
dir=$(realpath -m "${2:?usage: slurm_test_cluster.sh start|stop DIR}")

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

free_port_pair() {
  local p
  for _ in $(seq 1 200); do
    p=$((20000 + RANDOM % 20000))
    if port_free "$p" && port_free "$((p + 1))"; then
      echo "$p"
      return 0
    fi
  done
  echo "slurm_test_cluster: no two free ports found" >&2
  return 1
}

stop_daemon() {
  local pidfile=$1 pid
  [[ -f "$pidfile" ]] || return 0
  pid=$(cat "$pidfile")
  if kill -0 "$pid" 2>/dev/null; then
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 100); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null || true
  fi
  rm -f "$pidfile"
}

case "$cmd" in
  start)
    mkdir -p "$dir/state" "$dir/spool" "$dir/log"
    port=$(free_port_pair)
    user=$(id -un)
    cpus=$(nproc)
    mem_mb=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
    cat > "$dir/slurm.conf" <<CONF
ClusterName=rivulet-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/none
CredType=cred/none
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/%n
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=sched_interval=1
MessageTimeout=10
KillWait=2
MinJobAge=300
InactiveLimit=0
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=farmnode NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=farm Nodes=farmnode Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:4
CONF
    export SLURM_CONF="$dir/slurm.conf"
    slurmctld -f "$SLURM_CONF"
    slurmd -f "$SLURM_CONF" -N farmnode
    for _ in $(seq 1 150); do
      state=$(sinfo -h -n farmnode -o %T 2>/dev/null || true)
      if [[ "$state" == idle* ]]; then
        echo "export SLURM_CONF=$SLURM_CONF"
        exit 0
      fi
      sleep 0.2
    done
    echo "slurm_test_cluster: the node did not come up (state '${state:-none}'); logs in $dir/log" >&2
    tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
    exit 1
    ;;
  stop)
    stop_daemon "$dir/slurmd.pid"
    stop_daemon "$dir/slurmctld.pid"
    ;;
  *)
    echo "usage: slurm_test_cluster.sh start|stop DIR" >&2
    exit 2
    ;;
esac
