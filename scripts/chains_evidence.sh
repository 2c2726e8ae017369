#!/usr/bin/env bash
# The chains evidence of issue 35 (docs/REPRODUCTION.md "Primitives that chain"): its three
# scenario files one after another in one work folder, niced below the full study, each through
# scripts/long_run.sh (logs, plans and resumes in WORKDIR/logs). A file that fails is logged and
# the next one runs; calling it again resumes.
#   nohup scripts/chains_evidence.sh SRC WORKDIR [snakemake args...] >/dev/null 2>&1 &
#   e.g. SRC=/work/chains-src (a worktree of one commit with `make install`), WORKDIR=/work/chains
#   PAPER_WORKDIR (default WORKDIR): where chains_paper.yaml runs, e.g. the finished full study's
#   work dir, whose store already holds its rest arm (levels 0-1 of the paper's study, by key)
set -u
src=$(realpath "$1"); work=$2; shift 2; extra=("$@")
export NICE=${NICE:-19}
for files in "$work morphology.yaml scenarios/chains.yaml" "$work morphology.yaml scenarios/chains_seeds.yaml" \
             "${PAPER_WORKDIR:-$work} level1.yaml scenarios/chains_paper.yaml"; do
  set -- $files
  "$(dirname "$(realpath "$0")")/long_run.sh" "$src" "$1" scenarios --keep-going \
      --configfile "$src/config/$2" "$src/config/$3" "${extra[@]}" \
    || { rc=$?; echo "$(date -u +%FT%TZ) $3 failed: rc $rc" >> "$1/logs/resumes.txt"; }
done
