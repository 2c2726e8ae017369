#!/usr/bin/env bash
# The chains evidence of issue 35 (docs/REPRODUCTION.md "Primitives that chain"): its three
# scenario files one after another in one work folder, niced below the full study, each through
# scripts/long_run.sh (logs, plans and resumes in WORKDIR/logs). A file that fails is logged and
# the next one runs; calling it again resumes.
#   nohup scripts/chains_evidence.sh SRC WORKDIR [snakemake args...] >/dev/null 2>&1 &
#   e.g. SRC=/work/chains-src (a worktree of one commit with `make install`), WORKDIR=/work/chains
set -u
src=$(realpath "$1"); work=$2; shift 2; extra=("$@")
export NICE=${NICE:-19}
for files in "morphology.yaml scenarios/chains.yaml" "morphology.yaml scenarios/chains_seeds.yaml" \
             "level1.yaml scenarios/chains_paper.yaml"; do
  set -- $files
  "$(dirname "$(realpath "$0")")/long_run.sh" "$src" "$work" scenarios --keep-going \
      --configfile "$src/config/$1" "$src/config/$2" "${extra[@]}" \
    || { rc=$?; echo "$(date -u +%FT%TZ) $2 failed: rc $rc" >> "$work/logs/resumes.txt"; }
done
