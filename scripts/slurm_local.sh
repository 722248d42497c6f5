#!/usr/bin/env bash
# A single-node Slurm on the local host, for the Slurm backend's test and for trying it out:
#   bash scripts/slurm_local.sh start   # munged, slurmctld and slurmd on 127.0.0.1, as root
#   export SLURM_CONF=/tmp/forcebench-slurm/slurm.conf   # then sbatch, squeue, sinfo work
#   bash scripts/slurm_local.sh stop
# No systemd and no cgroups (ProctrackType=proctrack/linuxproc, TaskPlugin=task/none); every
# state, spool, key, socket and log file lives under FB_SLURM_DIR (default /tmp/forcebench-
# slurm). Debian 12 packages slurm-wlm and munge (scripts/setup.sh installs them). When the
# daemons do not come up, start fails and prints their logs.
set -euo pipefail

DIR="${FB_SLURM_DIR:-/tmp/forcebench-slurm}"
CONF="$DIR/slurm.conf"
SOCK="$DIR/munge/munge.socket"

logs() {
  for f in "$DIR"/munged.log "$DIR"/slurmctld.log "$DIR"/slurmd.log; do
    echo "----- $f"
    if [ -f "$f" ]; then tail -n 60 "$f"; else echo "(none)"; fi
  done
}

fail() {
  echo "slurm_local: $*" >&2
  logs >&2
  exit 1
}

stop() {
  for name in slurmd slurmctld munged; do
    pidfile="$DIR/$name.pid"
    [ -f "$pidfile" ] || continue
    pid="$(cat "$pidfile")"
    if kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$pidfile"
  done
}

start() {
  [ "$(id -u)" -eq 0 ] || fail "start needs root (the daemons run as root here)"
  for b in munged slurmctld slurmd sbatch sinfo; do
    command -v "$b" >/dev/null || fail "$b not found: run bash scripts/setup.sh (slurm-wlm, munge)"
  done
  stop
  rm -rf "$DIR"
  mkdir -p "$DIR/munge" "$DIR/state" "$DIR/spool"
  chmod 700 "$DIR/munge"
  # A key of our own, so nothing under /etc is needed or changed.
  dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1 count=1024 status=none
  chmod 400 "$DIR/munge/munge.key"
  munged --force --key-file="$DIR/munge/munge.key" --socket="$SOCK" \
    --pid-file="$DIR/munged.pid" --log-file="$DIR/munged.log" \
    --seed-file="$DIR/munge/munge.seed" || fail "munged did not start"

  # The node as slurmd sees it (CPUs, sockets, cores, memory), named localhost.
  local node
  node="$(slurmd -C | head -n 1 | sed -e 's/^NodeName=[^ ]*//')"
  cat >"$CONF" <<CONF
ClusterName=forcebench
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCK
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MaxArraySize=100001
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=localhost NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$CONF"
  slurmctld -f "$CONF" -i || fail "slurmctld did not start"
  slurmd -f "$CONF" -N localhost || fail "slurmd did not start"
  # Up when the node is idle (bounded wait).
  for _ in $(seq 60); do
    state="$(sinfo -h -N -o '%T' 2>/dev/null | head -n 1 || true)"
    if [ "$state" = "idle" ]; then
      echo "slurm_local: up (node localhost idle); export SLURM_CONF=$CONF"
      return 0
    fi
    sleep 0.5
  done
  fail "the node did not become idle within 30 s (state: ${state:-none})"
}

case "${1:-}" in
  start) start ;;
  stop) stop; echo "slurm_local: stopped" ;;
  logs) logs ;;
  *) echo "usage: $0 start|stop|logs" >&2; exit 2 ;;
esac
