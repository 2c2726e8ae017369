#!/usr/bin/env bash
# The chains evidence of issue 35 (docs/REPRODUCTION.md "Primitives that chain"): its five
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
here=$(dirname "$(realpath "$0")")
# chains_explained.yaml and chains_full.yaml come from this checkout: they were written (or, the
# latter, narrowed to the failing shapes) after f65a77d, the commit the evidence runs from; their
# seed-2015 rest and chained arms are chains.yaml's, by key
for files in "$work morphology.yaml $src/config/scenarios/chains.yaml" \
             "$work morphology.yaml $src/config/scenarios/chains_seeds.yaml" \
             "${PAPER_WORKDIR:-$work} level1.yaml $src/config/scenarios/chains_paper.yaml" \
             "$work morphology.yaml $here/../config/scenarios/chains_explained.yaml" \
             "$work morphology.yaml $here/../config/scenarios/chains_full.yaml"; do
  set -- $files
  "$here/long_run.sh" "$src" "$1" scenarios --keep-going \
      --configfile "$src/config/$2" "$(realpath "$3")" "${extra[@]}" \
    || { rc=$?; echo "$(date -u +%FT%TZ) $3 failed: rc $rc" >> "$1/logs/resumes.txt"; }
done
