#!/usr/bin/env bash
# A single-node Slurm for the cluster test (tests/slurm.rs): `.ci/slurm.sh up` installs
# Debian's slurm-wlm and munge when absent, writes a one-node slurm.conf and starts munged,
# slurmctld and slurmd as root (no systemd needed); `.ci/slurm.sh down` stops them.
# `up` exits non-zero when Slurm cannot be brought up; the test then says it is skipped.
set -uo pipefail

RUN=/run/engage-slurm
CONF=/etc/slurm/slurm.conf

up() {
    if sinfo -h -o %t 2>/dev/null | grep -qE 'idle|mix|alloc'; then
        echo "slurm already up"
        return 0
    fi
    if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq || return 1
        apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null || return 1
    fi
    mkdir -p "$RUN" /var/spool/slurmctld /var/spool/slurmd /var/log/slurm /etc/slurm \
        /run/munge /var/lib/munge /var/log/munge
    if [ ! -s /etc/munge/munge.key ]; then
        mkdir -p /etc/munge
        dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    fi
    chmod 0400 /etc/munge/munge.key
    chown -R root:root /etc/munge /run/munge /var/lib/munge /var/log/munge
    local host cpus mem
    host=$(hostname -s)
    cpus=$(nproc)
    # Leave a quarter of the memory to the system.
    mem=$(awk '/MemTotal/ {print int($2 / 1024 * 3 / 4)}' /proc/meminfo)
    cat >"$CONF" <<EOF
ClusterName=engage-ci
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
ReturnToService=2
DependencyParameters=kill_invalid_depend
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=$RUN/slurmctld.pid
SlurmdPidFile=$RUN/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
    munged --force --pid-file="$RUN/munged.pid" || return 1
    slurmctld -c || return 1
    slurmd -c || return 1
    # The node is up once sinfo shows it idle.
    for _ in $(seq 1 30); do
        if sinfo -h -o %t 2>/dev/null | grep -q idle; then
            echo "slurm up: $host, $cpus CPUs, $mem MB"
            return 0
        fi
        sleep 1
    done
    echo "slurm did not come up; see /var/log/slurm/" >&2
    return 1
}

down() {
    for p in slurmd slurmctld munged; do
        local f="$RUN/$p.pid"
        if [ -s "$f" ]; then
            kill "$(cat "$f")" 2>/dev/null || true
            rm -f "$f"
        fi
    done
}

case "${1:-}" in
up) up ;;
down) down ;;
*)
    echo "usage: $0 up|down" >&2
    exit 2
    ;;
esac
