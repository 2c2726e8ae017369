"""Recompute a sample of a restored published study's stored jobs with this checkout's code and
compare their bytes with the published ones: the evidence that the published stage versions
(published/{name}/STAGES.json) are this code's. Maintainers' tooling (docs/maintainers.md).

  .venv/bin/python scripts/verify_published.py WORKDIR [--sample 2] [--stages predefined adapted ...]

WORKDIR is a folder the published study was restored into (`snakemake results/published/full.json`).
For each stage, `--sample` of its adopted outputs (a seeded draw) are moved aside, Snakemake
makes them again (`--cores 2`), and each is compared with the published bytes, which are then
put back. Prints one line a file and exits non-zero when any differs."""

import argparse
import json
import os
import random
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LONG = ("fig13",)  # 53 minutes at the paper's settings: asked for by name only


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("workdir", type=Path)
    parser.add_argument("--name", default="full")
    parser.add_argument("--sample", type=int, default=2)
    parser.add_argument("--stages", nargs="*")
    args = parser.parse_args(argv)
    record = json.loads((args.workdir / f"results/published/{args.name}.json").read_text())
    draw, chosen = random.Random(2015), []
    for stage in args.stages or sorted({e["stage"] for e in record["adopted"]} - set(LONG)):
        folders = [args.workdir / "results/store" / e["key"] for e in record["adopted"] if e["stage"] == stage]
        files = sorted(f for folder in folders for f in folder.rglob("*") if f.is_file()
                       and f.name != "key.json" and f.relative_to(folder).parts[0] not in ("logs", "benchmarks")
                       and f.suffix != ".png")
        jobs = sorted({f.with_suffix("") for f in files})  # a job's files share a stem (.csv and .json)
        for stem in draw.sample(jobs, min(args.sample, len(jobs))):
            chosen += [f for f in files if f.with_suffix("") == stem]
    aside = args.workdir / "results/.verify"
    before = {}
    for file in chosen:
        before[file] = file.read_bytes()
        moved = aside / file.relative_to(args.workdir)
        moved.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(file, moved)
    targets = sorted({str(f.relative_to(args.workdir)) for f in chosen})
    run = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "--cores", "2", *targets],
                         cwd=args.workdir, capture_output=True, text=True)
    differ = 0
    for file in chosen:
        same = file.is_file() and file.read_bytes() == before[file]
        differ += not same
        print(f"{'same' if same else 'DIFFERS'}  {file.relative_to(args.workdir)}")
        # the published file back, with its modification time: nothing downstream looks out of date
        os.replace(aside / file.relative_to(args.workdir), file)
    shutil.rmtree(aside, ignore_errors=True)
    if run.returncode:
        print(run.stdout[-3000:] + run.stderr[-3000:], file=sys.stderr)
        return 1
    print(f"{len(chosen) - differ} of {len(chosen)} files recomputed with the same bytes")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
