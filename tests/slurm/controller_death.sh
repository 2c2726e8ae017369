#!/usr/bin/env bash
# What happens to a running SLURM job when the Snakemake controller dies, measured on the one-node
# cluster of tests/slurm/cluster.sh (docs/scaling.md, "When the controller dies"). By hand only,
# not part of CI (a few minutes):
#
#   bash tests/slurm/controller_death.sh      # as root; SIGNAL=HUP|TERM|INT, ITERATIONS=300, WAIT_FOR_JOBS=1
#
# It starts the controller (profiles/slurm as shipped: rerun-incomplete) on one long job, the
# Lizard's predefined learning of the smoke study with a PSO of 20 particles and ITERATIONS
# iterations; waits until SLURM runs it; sends the controller SIGNAL (default KILL: a login node
# that reboots or runs out of memory; HUP, an ssh session that drops, should end it the same way);
# with WAIT_FOR_JOBS=1 waits until that job has left squeue's queue (docs/scaling.md's advice);
# tries a restart (Snakemake's lock), unlocks, restarts, and logs every 2 s what squeue shows and
# whether the output exists, until the second controller ends. Exit 0 when it ran to the end;
# what it saw is the output, summed up in its last lines.
source "$(dirname "${BASH_SOURCE[0]}")/cluster.sh"
SIGNAL=${SIGNAL:-KILL}
ITERATIONS=${ITERATIONS:-300}
[[ $ITERATIONS =~ ^[1-9][0-9]*$ ]] || die "ITERATIONS must be a positive integer, not '$ITERATIONS'"
[[ $SIGNAL =~ ^(KILL|HUP|TERM|INT)$ ]] || die "SIGNAL must be KILL, HUP, TERM or INT, not '$SIGNAL'"

W=$TMP/work
mkdir -p "$W"
printf 'pso: {particles: 20, iterations: %s}\n' "$ITERATIONS" >"$TMP/long.yaml"
TARGET=results/primitives/lizard/predefined.json
CMD=("$SNAKEMAKE" "$TARGET" --directory "$W" --workflow-profile "$REPO/profiles/slurm"
     --slurm-init-seconds-before-status-checks 10 --snakefile "$REPO/Snakefile"
     --configfile "$REPO/config/smoke.yaml" "$TMP/long.yaml")
# squeue's view (job id, state, reason) and the output (inode, sha256): the log shows each change
jobs_now() { timeout 5 squeue -h -t all -o '%i %T %r' 2>/dev/null | sort -n | tr '\n' ';'; }
output_now() {
    [[ -e $W/$TARGET ]] || { echo absent; return; }
    echo "present (inode $(stat -c %i "$W/$TARGET"), sha256 $(sha256sum <"$W/$TARGET" | cut -c1-16))"
}

say "controller 1: snakemake $TARGET --workflow-profile profiles/slurm ... (pso 20 x $ITERATIONS)"
(cd "$W" && exec "${CMD[@]}") >"$TMP/controller1.log" 2>&1 &
C1=$!
RUN_PIDS+=("$C1")
running() { [[ -n $(timeout 5 squeue -h -t R -o %i 2>/dev/null) ]] || ! alive "$C1"; }
wait_until 300 running && alive "$C1" || { tail -n 30 "$TMP/controller1.log"; die "no SLURM job ran within 300 s"; }
JOB1=$(timeout 5 squeue -h -t R -o %i | head -n 1)
sleep 5
say "SLURM job $JOB1 runs: $(jobs_now)"
say "sending SIG$SIGNAL to controller 1 (pid $C1)"
kill -s "$SIGNAL" "$C1"
c1_rc=0
timeout 900 tail --pid="$C1" -f /dev/null || true
wait "$C1" || c1_rc=$?
say "controller 1 ended, exit $c1_rc; last lines of its log:"
tail -n 4 "$TMP/controller1.log" | sed 's/^/    /'
say "after its end: squeue: $(jobs_now)"
say "  lock files: $(ls "$W/.snakemake/locks" 2>/dev/null | tr '\n' ' ')"
say "  marked incomplete: $(find "$W/.snakemake/incomplete" -type f 2>/dev/null | wc -l) file(s); output $(output_now)"

if [[ -n ${WAIT_FOR_JOBS:-} ]]; then      # the advice of docs/scaling.md: the dead run's jobs end first
    job_left() { [[ -z $(timeout 5 squeue -h -j "$JOB1" -t PD,R,CG -o %i 2>/dev/null) ]]; }
    wait_until 1200 job_left || die "job $JOB1 still runs after 1200 s"
    say "job $JOB1 ended before the restart: squeue: $(jobs_now)"
    say "  marked incomplete: $(find "$W/.snakemake/incomplete" -type f 2>/dev/null | wc -l) file(s); output $(output_now)"
fi
if [[ -n $(ls -A "$W/.snakemake/locks" 2>/dev/null) ]]; then
    (cd "$W" && "${CMD[@]}") >"$TMP/locked.log" 2>&1 || true
    say "a restart without --unlock: $(grep -m1 -o 'LockException' "$TMP/locked.log" || tail -n 1 "$TMP/locked.log")"
    (cd "$W" && "${CMD[@]}" --unlock) >"$TMP/unlock.log" 2>&1 || die "snakemake --unlock failed"
    say "snakemake --unlock: $(tail -n 1 "$TMP/unlock.log")"
fi

say "controller 2: the same command"
(cd "$W" && exec "${CMD[@]}") >"$TMP/controller2.log" 2>&1 &
C2=$!
RUN_PIDS+=("$C2")
last=""
while alive "$C2"; do
    now="squeue: $(jobs_now) output $(output_now)" 2>/dev/null
    [[ $now != "$last" ]] && say "$now"
    last=$now
    ((SECONDS < 1500)) || die "controller 2 still runs after 1500 s"
    sleep 2
done
c2_rc=0
wait "$C2" || c2_rc=$?
RUN_PIDS=()
say "controller 2 ended, exit $c2_rc; output $(output_now)"
say "what controller 2 decided (its log):"
grep -E "reason:|submitted with SLURM jobid|Removing|incomplete|Finished jobid|steps \(|Error|Exception" \
    "$TMP/controller2.log" | sed 's/^/    /' || true
say "every SLURM job of this cluster (squeue --states=all: id, state, time, name): "
timeout 5 squeue -h -t all -o '    %i %T %M %j' | sort -n
say "job $JOB1 (controller 1's), its SLURM log:"
find "$W/.snakemake/slurm_logs" -name "$JOB1.log" -exec tail -n 6 {} \; 2>/dev/null | sed 's/^/    /'
if [[ -n ${KEEP:-} ]]; then say "logs: $TMP/controller1.log, $TMP/controller2.log"; fi
