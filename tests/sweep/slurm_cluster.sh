#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for the sweep tests: munge and slurmctld/slurmd
# with a configuration of its own in a folder (nothing of the system's Slurm set-up is used).
#   slurm_cluster.sh start DIR   start it; prints `export SLURM_CONF=DIR/slurm.conf`
#   slurm_cluster.sh stop DIR    stop it
# Needs root (munged and slurmd run as root here) and Debian's slurm-wlm and munge.
set -euo pipefail

action=$1
dir=$(realpath -m "$2")
conf=$dir/slurm.conf

stop() {
  for daemon in slurmd slurmctld munged; do
    [[ -f $dir/$daemon.pid ]] && kill "$(cat "$dir/$daemon.pid")" 2>/dev/null || true
  done
  sleep 1
}

case $action in
  start)
    [[ $(id -u) -eq 0 ]] || { echo "slurm_cluster.sh: needs root" >&2; exit 1; }
    for program in munged slurmctld slurmd sbatch; do
      command -v "$program" >/dev/null || { echo "slurm_cluster.sh: no $program; .ci/install-deps installs it" >&2; exit 1; }
    done
    mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
    host=$(hostname -s)
    cpus=$(nproc)
    # Two free ports of its own, so that no other Slurm (the system's, another test's) answers.
    free_port() {
      local port
      for _ in $(seq 1 100); do
        port=$(( 20000 + RANDOM % 40000 ))
        if ! ss -Htln "sport = :$port" 2>/dev/null | grep -q . && [[ $port != "${taken:-}" ]]; then
          echo "$port"
          return
        fi
      done
      echo "slurm_cluster.sh: no free port" >&2
      exit 1
    }
    ctld_port=$(free_port)
    taken=$ctld_port
    slurmd_port=$(free_port)
    cat >"$conf" <<CONF
ClusterName=pilco-test
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
    munged --force --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
      --log-file="$dir/munged.log" --seed-file="$dir/munge/seed" --key-file=/etc/munge/munge.key
    SLURM_CONF=$conf slurmctld -f "$conf"
    SLURM_CONF=$conf slurmd -f "$conf"
    # Ready once the node is idle.
    for _ in $(seq 1 60); do
      if SLURM_CONF=$conf sinfo -h -o '%T' 2>/dev/null | grep -q idle; then
        echo "export SLURM_CONF=$conf"
        exit 0
      fi
      sleep 0.5
    done
    echo "slurm_cluster.sh: the node did not come up; logs in $dir" >&2
    tail -5 "$dir"/slurmctld.log "$dir"/slurmd.log >&2 || true
    stop
    exit 1
    ;;
  stop)
    stop
    ;;
  *)
    echo "usage: slurm_cluster.sh start|stop DIR" >&2
    exit 2
    ;;
esac
