# The one-node SLURM cluster of this project's SLURM tests, sourced by tests/slurm/run.sh and
# tests/slurm/controller_death.sh: munged, slurmctld and slurmd on this machine, no slurmdbd, no
# accounting, no cgroups. After `source`, SLURM_CONF names its slurm.conf, $TMP is the test's
# own temporary directory (KEEP=1, or a failure, keeps it), and say, die, wait_until, alive and
# queue_empty are defined. On exit the daemons, any job they still run and every PID in
# RUN_PIDS are stopped.
#
# Needs root (slurmd runs as root; slurm-wlm and munge are installed with apt-get when absent)
# and 2 CPUs (the heavy jobs ask for the config's `threads`, 2). It uses only a temporary
# directory: its own slurm.conf (SLURM_CONF, linked as /etc/slurm/slurm.conf while it runs, as
# the jobs' srun reads that file; a machine that has one is refused), munge key and socket
# (/etc/munge is not used). Every wait is bounded.
set -euo pipefail

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SNAKEMAKE=${SNAKEMAKE:-$REPO/.venv/bin/snakemake}
APT_TIMEOUT=${APT_TIMEOUT:-420}      # seconds for apt-get install (and for apt-get update)
START_TIMEOUT=60                     # seconds for each daemon to answer

say() { printf '[slurm-test %3ds] %s\n' "$SECONDS" "$*"; }
die() { say "FAIL: $*"; exit 1; }
# wait_until SECONDS COMMAND...: run COMMAND every second until it succeeds; 1 if time runs out.
wait_until() {
    local deadline=$((SECONDS + $1)); shift
    until "$@" >/dev/null 2>&1; do
        ((SECONDS < deadline)) || return 1
        sleep 1
    done
}

# alive PID: the process runs (a zombie, exited but not yet reaped, does not count).
alive() {
    [[ -r /proc/$1/stat ]] || return 1
    local stat
    stat=$(<"/proc/$1/stat") || return 1
    stat=${stat##*) }
    [[ ${stat%% *} != Z ]]
}

queue_empty() { [[ -z $(timeout 5 squeue -h -o %i 2>/dev/null) ]]; }

TMP=""
SYSTEM_CONF=/etc/slurm/slurm.conf
LINK_CREATED=0
POLICY_CREATED=0
DAEMON_PIDS=()
RUN_PIDS=()
cleanup() {
    local rc=$?
    set +e
    trap - EXIT INT TERM
    for pid in "${RUN_PIDS[@]}"; do
        alive "$pid" && kill -TERM "$pid" 2>/dev/null
    done
    for pid in "${RUN_PIDS[@]}"; do wait "$pid" 2>/dev/null; done
    if ((${#DAEMON_PIDS[@]})); then
        # Cancel whatever this cluster still runs, then stop the daemons: slurmd, slurmctld, munged.
        if timeout 10 squeue -h -o %i >"$TMP/left.jobs" 2>/dev/null && [[ -s $TMP/left.jobs ]]; then
            say "cancelling $(wc -l <"$TMP/left.jobs") SLURM job(s) still queued"
            timeout 10 scancel $(cat "$TMP/left.jobs")
            wait_until 30 queue_empty
        fi
        local i pid
        for ((i = ${#DAEMON_PIDS[@]} - 1; i >= 0; i--)); do
            pid=${DAEMON_PIDS[i]}
            kill -TERM "$pid" 2>/dev/null
            wait_until 15 eval "! alive $pid"
            alive "$pid" && kill -KILL "$pid" 2>/dev/null
            wait "$pid" 2>/dev/null
        done
        # Last resort: a process that still carries this test's SLURM_CONF (a job step that
        # outlived slurmd) is one of ours, and nothing else can carry it.
        local p left=() conf=$SLURM_CONF
        export -n SLURM_CONF
        for p in /proc/[0-9]*; do
            p=${p#/proc/}
            [[ $p == "$$" || $p == "$BASHPID" ]] && continue
            { tr '\0' '\n' <"/proc/$p/environ"; } 2>/dev/null | grep -qxF "SLURM_CONF=$conf" && left+=("$p")
        done
        if ((${#left[@]})); then
            say "stopping ${#left[@]} leftover process(es) of this test: ${left[*]}"
            kill -KILL "${left[@]}" 2>/dev/null
        fi
        say "daemons stopped; nothing of this test left running"
    fi
    ((LINK_CREATED)) && rm -f "$SYSTEM_CONF"
    ((POLICY_CREATED)) && rm -f /usr/sbin/policy-rc.d
    if [[ -n $TMP ]]; then
        if ((rc == 0)) && [[ -z ${KEEP:-} ]]; then
            rm -rf "$TMP"
        else
            say "files kept in $TMP"
        fi
    fi
    if ((rc == 0)); then say "PASS"; else say "FAILED (exit $rc)"; fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# --- prerequisites ---------------------------------------------------------------------------
[[ $(id -u) == 0 ]] || die "run as root: it installs slurm-wlm and starts slurmd, which runs as root"
NCPU=$(nproc)
((NCPU >= 2)) || die "needs 2 CPUs: each heavy job asks for the config's threads (2); this machine has $NCPU"
# NODE_CPUS: the CPUs the node declares (slurmd's config_overrides lets it claim more than it
# has), e.g. 3 for a controller that runs as a 1-CPU SLURM job beside a 2-CPU job
NODE_CPUS=${NODE_CPUS:-$NCPU}
[[ $NODE_CPUS =~ ^[1-9][0-9]*$ ]] || die "NODE_CPUS must be a positive integer, not '$NODE_CPUS'"
if [[ ! -x $SNAKEMAKE ]]; then
    say "no $SNAKEMAKE: make install"
    timeout 900 make -C "$REPO" install || die "make install failed"
fi
unset SNAKEMAKE_PROFILE MODEXP_SLURM_PARTITION MODEXP_SLURM_ACCOUNT
TMP=$(mktemp -d "${TMPDIR:-/tmp}/modexp-slurm.XXXXXX")
chmod 700 "$TMP"
say "temporary directory $TMP"

TOOLS=(munged mungekey munge unmunge slurmctld slurmd slurmstepd sbatch srun squeue sinfo scancel scontrol)
missing() { local t; for t in "${TOOLS[@]}"; do command -v "$t" >/dev/null || return 0; done; return 1; }
if missing; then
    say "installing slurm-wlm and munge from Debian's packages (apt-get)"
    export DEBIAN_FRONTEND=noninteractive
    # The packages' services must not start: this test starts its own daemons.
    if [[ ! -e /usr/sbin/policy-rc.d ]]; then
        printf '#!/bin/sh\nexit 101\n' >/usr/sbin/policy-rc.d
        chmod 755 /usr/sbin/policy-rc.d
        POLICY_CREATED=1
    fi
    apt_install() {
        timeout "$APT_TIMEOUT" apt-get install -y -q --no-install-recommends \
            -o DPkg::Lock::Timeout=60 slurm-wlm munge >>"$TMP/apt.log" 2>&1 </dev/null
    }
    if ! apt_install; then
        say "apt-get install failed; apt-get update and one more try"
        timeout "$APT_TIMEOUT" apt-get update -q >>"$TMP/apt.log" 2>&1 </dev/null || true
        apt_install || { tail -n 20 "$TMP/apt.log"; die "apt-get install slurm-wlm munge failed"; }
    fi
    ((POLICY_CREATED)) && rm -f /usr/sbin/policy-rc.d && POLICY_CREATED=0
    missing && die "slurm-wlm and munge installed, yet one of ${TOOLS[*]} is missing"
fi
say "$(slurmctld -V), $(munged -V 2>&1 | head -n 1)"

# --- a one-node cluster ----------------------------------------------------------------------
HOST=$(hostname -s)
MEM_MB=$(awk '/^MemTotal:/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)   # a bit below the real memory
PARTITION=modexp
M=$TMP/munge
S=$TMP/slurm
mkdir -p "$M" "$S/state" "$S/spool" "$S/log"
chmod 700 "$M"
MUNGE_SOCKET=$M/munge.socket
export SLURM_CONF=$S/slurm.conf
cat >"$SLURM_CONF" <<EOF
# One local node for tests/slurm/run.sh: no accounting (no slurmdbd), no cgroups.
ClusterName=modexp-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$MUNGE_SOCKET
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
# Start a queued job as soon as the node is free (SLURM's default delays each batch job by 3 s).
SchedulerParameters=batch_sched_delay=0
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=300
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$NODE_CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=$PARTITION Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
say "slurm.conf: node $HOST, CPUs=$NODE_CPUS, RealMemory=$MEM_MB MB, partition $PARTITION (default), no accounting"
# SLURM_CONF does not reach the jobs' srun: snakemake-executor-plugin-slurm-jobstep drops every
# SLURM_* variable but a few before it calls srun, which then reads /etc/slurm/slurm.conf. So the
# test links its slurm.conf there for its run, where there is none, and removes the link on exit.
if [[ -L $SYSTEM_CONF && ! -e $SYSTEM_CONF && $(readlink "$SYSTEM_CONF") == */modexp-slurm.*/slurm.conf ]]; then
    rm -f "$SYSTEM_CONF"   # left by a run of this test that was killed
fi
if [[ -e $SYSTEM_CONF || -L $SYSTEM_CONF ]]; then
    die "$SYSTEM_CONF exists: this machine is set up for a SLURM cluster, and the test leaves it alone"
fi
mkdir -p "$(dirname "$SYSTEM_CONF")"
ln -s "$SLURM_CONF" "$SYSTEM_CONF"
LINK_CREATED=1

# A throwaway key for this test's own munged (the system's /etc/munge/munge.key is not used).
mungekey --create --keyfile="$M/munge.key" || die "mungekey failed"
chmod 400 "$M/munge.key"
munged --foreground --force --socket="$MUNGE_SOCKET" --key-file="$M/munge.key" \
    --pid-file="$M/munged.pid" --log-file="$M/munged.log" --seed-file="$M/munged.seed" \
    >"$M/munged.out" 2>&1 &
DAEMON_PIDS+=($!)
wait_until "$START_TIMEOUT" bash -c "munge -n -S '$MUNGE_SOCKET' | unmunge -S '$MUNGE_SOCKET'" ||
    { cat "$M/munged.out" "$M/munged.log" 2>/dev/null; die "munged does not answer"; }
say "munged answers (pid ${DAEMON_PIDS[0]})"

slurmctld -D -f "$SLURM_CONF" >"$S/log/slurmctld.out" 2>&1 &
DAEMON_PIDS+=($!)
slurmd -D -f "$SLURM_CONF" -N "$HOST" >"$S/log/slurmd.out" 2>&1 &
DAEMON_PIDS+=($!)
node_up() { [[ $(timeout 5 sinfo -h -n "$HOST" -o %T 2>/dev/null) =~ ^(idle|mixed|allocated) ]]; }
if ! wait_until "$START_TIMEOUT" node_up; then
    timeout 5 sinfo -N -l
    timeout 5 sinfo -R
    tail -n 20 "$S/log/slurmctld.log" "$S/log/slurmd.log" "$S/log/"*.out
    die "the node is not up after ${START_TIMEOUT}s"
fi
timeout 5 sinfo
timeout 60 srun -N 1 -n 1 -t 1 true || die "srun cannot run a step on the node"
say "slurmctld and slurmd answer, srun runs a step"
