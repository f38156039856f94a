#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for `aerie campaign --backend
# slurm` and its test: munged, slurmctld and slurmd on localhost, from
# Debian's munge, slurmctld and slurmd packages, with a configuration this
# script writes into its state directory. Nothing outside it is touched.
#
#   slurm-local.sh start [DIR]   start the daemons (DIR: build/slurm-local);
#                                prints the line to eval: export SLURM_CONF=...
#   slurm-local.sh stop [DIR]    stop them
#
# The ports are AERIE_SLURM_PORT (slurmctld, default 16817) and the one
# after it (slurmd). If a daemon cannot start, the script prints the end of
# its log and exits 1.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cmd="${1:-}"
dir="$(mkdir -p "${2:-$root/build/slurm-local}" && cd "${2:-$root/build/slurm-local}" && pwd)"
port="${AERIE_SLURM_PORT:-16817}"
conf="$dir/slurm.conf"
node="aerie-local"

alive() { [[ -f "$1" ]] && kill -0 "$(cat "$1")" 2>/dev/null; }

stop() {
  for d in slurmd slurmctld munged; do
    local pidfile="$dir/$d.pid"
    if alive "$pidfile"; then
      kill "$(cat "$pidfile")" 2>/dev/null || true
      for _ in $(seq 50); do alive "$pidfile" || break; sleep 0.1; done
      alive "$pidfile" && kill -9 "$(cat "$pidfile")" 2>/dev/null || true
    fi
    rm -f "$pidfile"
  done
}

fail() {
  echo "slurm-local: $1" >&2
  for log in "$dir"/munged.log "$dir"/slurmctld.log "$dir"/slurmd.log; do
    [[ -s "$log" ]] && { echo "--- the end of $log:" >&2; tail -n 15 "$log" >&2; }
  done
  stop
  exit 1
}

write_conf() {
  local cpus
  cpus="$(nproc)"
  cat >"$conf" <<CONF
# Written by scripts/slurm-local.sh: a single-node cluster on localhost.
ClusterName=aerie-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
# No cgroups: the daemons run in containers and on CI machines alike.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
# Finished jobs stay visible to squeue and scontrol for a minute.
MinJobAge=60
MaxArraySize=10001
NodeName=$node NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  for p in munged slurmctld slurmd sbatch; do
    command -v "$p" >/dev/null || PATH="$PATH:/usr/sbin"
    command -v "$p" >/dev/null ||
      { echo "slurm-local: $p not found; install munge, slurmctld, slurmd and slurm-client (bash scripts/ensure-packages.sh)" >&2; exit 1; }
  done
  if alive "$dir/slurmctld.pid" && alive "$dir/slurmd.pid"; then
    echo "export SLURM_CONF=$conf"
    return
  fi
  stop
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
  # munged wants its socket's folder open to every user; the key stays its own (0400).
  chmod 755 "$dir/munge"
  chmod 700 "$dir/state" "$dir/spool"
  rm -f "$dir"/*.log
  if [[ ! -s "$dir/munge/munge.key" ]]; then
    head -c 1024 /dev/urandom >"$dir/munge/munge.key"
    chmod 400 "$dir/munge/munge.key"
  fi
  write_conf
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" \
    --seed-file="$dir/munge/munged.seed" 2>>"$dir/munged.log" || fail "munged did not start"
  export SLURM_CONF="$conf"
  slurmctld -f "$conf" 2>>"$dir/slurmctld.log" || fail "slurmctld did not start"
  slurmd -f "$conf" -N "$node" 2>>"$dir/slurmd.log" || fail "slurmd did not start"
  for _ in $(seq 150); do
    if [[ "$(sinfo -h -N -o %t 2>/dev/null)" =~ ^(idle|mix|alloc) ]]; then
      echo "export SLURM_CONF=$conf"
      return
    fi
    alive "$dir/slurmctld.pid" || fail "slurmctld stopped"
    alive "$dir/slurmd.pid" || fail "slurmd stopped"
    sleep 0.2
  done
  fail "the node did not come up in 30 s (sinfo: $(sinfo -N 2>&1 | tail -n 1))"
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  *) echo "usage: $0 start|stop [DIR]" >&2; exit 2 ;;
esac
