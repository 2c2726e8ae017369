#!/usr/bin/env bash
# A real SLURM test of profiles/slurm: it starts a one-node SLURM cluster on this machine (munged,
# slurmctld, slurmd; no slurmdbd, no accounting, no cgroups), runs the smoke study through the
# profile as shipped, runs the same study locally, and compares every file under results/tables
# byte for byte (results hold no timings). Exit status 0 only when the SLURM run succeeded and
# every table is identical.
#
#   bash tests/slurm/run.sh          # as root (CI); KEEP=1 keeps the temporary directory
#
# Needs root (slurmd runs as root; slurm-wlm and munge are installed with apt-get when absent)
# and 2 CPUs (the heavy jobs ask for the config's `threads`, 2). It uses only a temporary
# directory: its own slurm.conf (SLURM_CONF, linked as /etc/slurm/slurm.conf while it runs, as
# the jobs' srun reads that file; a machine that has one is refused), munge key and socket
# (/etc/munge is not used). Every wait is bounded, and the daemons it starts, with any job they
# still run, are stopped on exit.
set -euo pipefail

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SNAKEMAKE=${SNAKEMAKE:-$REPO/.venv/bin/snakemake}
RUN_TIMEOUT=${RUN_TIMEOUT:-600}      # seconds for each of the two study runs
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
mkdir -p "$M" "$S/state" "$S/spool" "$S/log" "$TMP/run-slurm" "$TMP/run-local"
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
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$NCPU RealMemory=$MEM_MB State=UNKNOWN
PartitionName=$PARTITION Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
say "slurm.conf: node $HOST, CPUs=$NCPU, RealMemory=$MEM_MB MB, partition $PARTITION (default), no accounting"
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

# --- the smoke study through the profile, and locally ----------------------------------------
STUDY=(--snakefile "$REPO/Snakefile" --configfile "$REPO/config/smoke.yaml")
# The profile as shipped; only the first status check comes after 10 s, not the plugin's 40 s
# (the smoke study's jobs take seconds, a real study's a minute).
POLL=(--slurm-init-seconds-before-status-checks 10)
say "SLURM run: snakemake --workflow-profile profiles/slurm ${POLL[*]} --configfile config/smoke.yaml in $TMP/run-slurm"
(cd "$TMP/run-slurm" && exec timeout -k 30 "$RUN_TIMEOUT" "$SNAKEMAKE" --directory "$TMP/run-slurm" \
    --workflow-profile "$REPO/profiles/slurm" "${POLL[@]}" "${STUDY[@]}") >"$TMP/slurm.log" 2>&1 &
SLURM_RUN=$!
RUN_PIDS+=($SLURM_RUN)
say "local run: snakemake --cores 2 --configfile config/smoke.yaml in $TMP/run-local (at the same time)"
(unset SLURM_CONF && cd "$TMP/run-local" && exec timeout -k 30 "$RUN_TIMEOUT" "$SNAKEMAKE" \
    --directory "$TMP/run-local" --cores 2 "${STUDY[@]}") >"$TMP/local.log" 2>&1 &
LOCAL_RUN=$!
RUN_PIDS+=($LOCAL_RUN)

# While the SLURM run goes on: a job that can never start (more CPUs or memory than the node
# has) pends for ever without a word from Snakemake, so stop the run and say why.
last=""
shown=0
STUCK=""
while alive "$SLURM_RUN"; do
    sleep 5
    stuck=$(timeout 5 squeue -h -t PD -o '%i %j %C %m %r' 2>/dev/null |
        awk '$5 ~ /PartitionConfig|ReqNodeNotAvail|PartitionNodeLimit|BadConstraints/' || true)
    if [[ -n $stuck ]]; then
        STUCK="a SLURM job can never start on this cluster (jobid name cpus memory reason): $stuck"
        say "$STUCK; stopping the SLURM run"
        kill -TERM "$SLURM_RUN"
        break
    fi
    now=$(timeout 5 squeue -h -t all -o %T 2>/dev/null | sort | uniq -c | tr -s ' \n' ' ' || true)
    if [[ $now != "$last" ]] && ((SECONDS - shown >= 20)); then
        say "SLURM jobs:${now:- none yet}"
        last=$now
        shown=$SECONDS
    fi
done
slurm_rc=0
wait "$SLURM_RUN" || slurm_rc=$?
local_rc=0
wait "$LOCAL_RUN" || local_rc=$?
RUN_PIDS=()
submitted=$(grep -c 'has been submitted with SLURM jobid' "$TMP/slurm.log" || true)
say "SLURM run: exit $slurm_rc, $submitted SLURM jobs; $(grep -E 'steps \(100%\) done' "$TMP/slurm.log" | tail -n 1)"
say "local run: exit $local_rc; $(grep -E 'steps \(100%\) done' "$TMP/local.log" | tail -n 1)"
[[ -n $STUCK ]] && die "$STUCK"
if ((slurm_rc != 0)); then
    tail -n 40 "$TMP/slurm.log"
    find "$TMP/run-slurm/.snakemake/slurm_logs" -name '*.log' -exec tail -n 20 {} + 2>/dev/null | tail -n 60
    ((slurm_rc == 124)) && die "the SLURM run took more than ${RUN_TIMEOUT}s"
    die "the SLURM run failed"
fi
((local_rc == 0)) || { tail -n 40 "$TMP/local.log"; die "the local run failed"; }
((submitted > 0)) || die "the SLURM run submitted no SLURM job"
RUN_ID=$(sed -n 's/^SLURM run ID: //p' "$TMP/slurm.log" | head -n 1)
say "what SLURM ran for run $RUN_ID (squeue --states=all): count, state, CPUs, memory, partition"
timeout 5 squeue -h -t all -n "$RUN_ID" -o '%T %C %m %P' | sort | uniq -c
[[ -n ${DEBUG:-} ]] && timeout 5 squeue -h -t all -n "$RUN_ID" -o '%i %S %e %M %k' | sort -n

# --- the tables ------------------------------------------------------------------------------
A=$TMP/run-slurm/results/tables
B=$TMP/run-local/results/tables
say "comparing every file under results/tables: SLURM run ($A) vs local run ($B)"
files_a=$(cd "$A" && find . -type f | sort)
files_b=$(cd "$B" && find . -type f | sort)
[[ -n $files_a ]] || die "the SLURM run wrote no table"
if [[ $files_a != "$files_b" ]]; then
    diff <(echo "$files_a") <(echo "$files_b") || true
    die "the two runs wrote different sets of tables"
fi
different=0
while read -r f; do
    if cmp -s "$A/$f" "$B/$f"; then
        say "  identical  ${f#./}  ($(wc -c <"$A/$f") bytes, sha256 $(sha256sum <"$A/$f" | cut -c1-16))"
    else
        say "  DIFFERENT  ${f#./}"
        diff "$A/$f" "$B/$f" | head -n 10
        different=$((different + 1))
    fi
done <<<"$files_a"
((different == 0)) || die "$different table(s) differ between the SLURM and the local run"
say "all $(wc -l <<<"$files_a") tables are byte-identical"

# --- the partition variable reaches sbatch ---------------------------------------------------
# One heavy job again with MODEXP_SLURM_PARTITION naming no partition: sbatch must refuse it.
say "MODEXP_SLURM_PARTITION=no_such_partition: sbatch must be asked for that partition"
check_rc=0
(cd "$TMP/run-slurm" && MODEXP_SLURM_PARTITION=no_such_partition exec timeout -k 10 120 "$SNAKEMAKE" \
    --directory "$TMP/run-slurm" --workflow-profile "$REPO/profiles/slurm" --retries 0 \
    --slurm-init-seconds-before-status-checks 1 \
    --forcerun predefined --until predefined "${STUDY[@]}") >"$TMP/partition.log" 2>&1 || check_rc=$?
if ((check_rc == 0)) || ! grep -q "invalid partition specified: no_such_partition" "$TMP/partition.log"; then
    tail -n 30 "$TMP/partition.log"
    die "MODEXP_SLURM_PARTITION did not reach sbatch"
fi
say "sbatch was asked for partition no_such_partition and refused it, as it should"
