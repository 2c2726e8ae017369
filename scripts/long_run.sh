#!/usr/bin/env bash
# Start or resume a long study (the full study, issue 33) from a fixed worktree, in a work dir
# outside the checkout, so later commits neither invalidate nor change it. Each call appends a
# line to logs/resumes.txt, writes the dry run's job stats (what this resume has to compute) to
# logs/plan{n}.txt and runs Snakemake niced, its log in logs/run{n}.log, its scheduler polled once
# a minute (Makefile, POLL).
#   scripts/long_run.sh SRC WORKDIR [snakemake args...]
#   e.g. nohup scripts/long_run.sh /work/full-src /work/full >/dev/null 2>&1 &
#   NICE=19 (default 10): the niceness, e.g. for a study that runs beside another
set -euo pipefail
src=$(realpath "$1"); work=$2; shift 2
mkdir -p "$work/logs"; cd "$work"
snake="$src/.venv/bin/snakemake"
[ -x "$snake" ] || { echo "no $snake: run 'make install' in $src" >&2; exit 1; }
n=$(( $(find logs -name "run*.log" | wc -l) + 1 ))
py="$src/.venv/bin/python"
# a lock left by a run that died on this host is released; a live run's lock stops this one
"$py" "$src/scripts/unlock_if_idle.py" 2>>logs/resumes.txt
"$snake" -s "$src/Snakefile" "$@" -n --quiet rules > "logs/plan$n.txt" 2>&1 || true
echo "$(date -u +%FT%TZ) run$n commit $(git -C "$src" rev-parse --short HEAD) planned: $(grep -m1 -E '^total' "logs/plan$n.txt" | awk '{print $2}') jobs${*:+ args: $*}" >> logs/resumes.txt
exec nice -n "${NICE:-10}" "$py" "$src/scripts/unlock_if_idle.py" --run \
    "$snake" -s "$src/Snakefile" --cores 2 --rerun-incomplete --max-jobs-per-timespan 6000/1m "$@" \
    > "logs/run$n.log" 2>&1
