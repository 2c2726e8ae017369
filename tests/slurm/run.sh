#!/usr/bin/env bash
# A real SLURM test of profiles/slurm: it starts a one-node SLURM cluster on this machine (munged,
# slurmctld, slurmd; no slurmdbd, no accounting, no cgroups), runs the smoke study through the
# profile as shipped, runs the same study locally, and compares every file under results/tables
# byte for byte (results hold no timings). Exit status 0 only when the SLURM run succeeded and
# every table is identical.
#
#   bash tests/slurm/run.sh          # as root (CI); KEEP=1 keeps the temporary directory
#
# The cluster (root, 2 CPUs, its own temporary directory and daemons, all stopped on exit) is
# tests/slurm/cluster.sh's.
source "$(dirname "${BASH_SOURCE[0]}")/cluster.sh"
RUN_TIMEOUT=${RUN_TIMEOUT:-600}      # seconds for each of the two study runs
mkdir -p "$TMP/run-slurm" "$TMP/run-local"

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
