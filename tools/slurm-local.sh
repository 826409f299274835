#!/usr/bin/env bash
# A one-node Slurm cluster on this machine (root; Debian's slurm-wlm and munge), to try and
# test the campaign's Slurm route (doc/campaigns.md):
#
#   tools/slurm-local.sh start DIR    munged, slurmctld and slurmd with their state, logs
#                                     and a minimal slurm.conf in DIR; prints the
#                                     `export SLURM_CONF=DIR/slurm.conf` to use it
#   tools/slurm-local.sh stop DIR     stops the three daemons started in DIR
#
# Ports 16817/16818 and a munge socket in DIR keep it apart from a system Slurm or munge.
set -euo pipefail
cmd=${1:-}
dir=${2:-}
if [ -z "$cmd" ] || [ -z "$dir" ]; then
  echo "usage: $0 start|stop DIR" >&2
  exit 2
fi
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
export SLURM_CONF="$dir/slurm.conf"

stop_pid() {  # stop_pid FILE: TERM the daemon whose pid FILE holds, wait until it is gone
  [ -f "$1" ] || return 0
  local pid
  pid=$(cat "$1")
  kill "$pid" 2> /dev/null || true
  for _ in $(seq 50); do
    kill -0 "$pid" 2> /dev/null || break
    sleep 0.2
  done
  kill -9 "$pid" 2> /dev/null || true
  rm -f "$1"
}

case "$cmd" in
  start)
    for tool in munged slurmctld slurmd sinfo; do
      command -v "$tool" > /dev/null || { echo "$0: $tool not found (apt-get install" \
        "--no-install-recommends slurm-wlm munge)" >&2; exit 1; }
    done
    [ "$(id -u)" = 0 ] || { echo "$0: the one-node cluster starts as root" >&2; exit 1; }
    host=$(hostname -s)
    cpus=$(nproc)
    mem=$(awk '/MemTotal/ {printf "%d", $2 / 1024 * 0.9}' /proc/meminfo)
    mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
    cat > "$dir/slurm.conf" << EOF
ClusterName=wetgran
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=pmix
SchedulerType=sched/builtin
ReturnToService=2
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=3600
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
    munged --force --socket="$dir/munge/munge.socket" --pid-file="$dir/munge/munged.pid" \
      --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/seed"
    slurmctld
    slurmd
    for _ in $(seq 60); do
      sinfo -h -o %T 2> /dev/null | grep -q idle && break
      sleep 0.5
    done
    sinfo -h -o %T | grep -q idle || { echo "$0: the node did not come up; logs in" \
      "$dir/log" >&2; exit 1; }
    echo "export SLURM_CONF=$dir/slurm.conf"
    ;;
  stop)
    stop_pid "$dir/slurmd.pid"
    stop_pid "$dir/slurmctld.pid"
    stop_pid "$dir/munge/munged.pid"
    ;;
  *)
    echo "usage: $0 start|stop DIR" >&2
    exit 2
    ;;
esac
