"""The paper study's cost, projected from measured job times.

Reads the Snakemake benchmark files of a run (`results/benchmarks`: wall seconds per job, one
job per failure set) of the per-set stages, and multiplies the mean time per set of each robot and stage by the
paper study's sets (config/config.yaml: 470 Lizard, 130 Quadropod), one job at a time on the
run's `threads` cores. Measure on a quiet machine, e.g. level-3 sets, the paper's majority:

  printf 'failures: {levels: [3], sample: 4}\\n' > /tmp/estimate.yaml
  snakemake learn trials --cores 2 --configfile /tmp/estimate.yaml -d /tmp/estimate
  python benchmarks/study_estimate.py --results /tmp/estimate/results --configfile /tmp/estimate.yaml
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from modexp.config import load, study_sets

ROOT = Path(__file__).resolve().parents[1]
STAGES = {"adapted": "adapted", "taskbased": "taskbased", "evaluate r": "evaluate/{robot}/r",
          "evaluate a": "evaluate/{robot}/a", "evaluate m": "evaluate/{robot}/m"}


def per_set_seconds(results: Path, config: dict, robot: str, stage: str) -> float:
    """Mean wall seconds per failure set of the stage's jobs in a run."""
    sets = study_sets(config, robot)
    folder = results / "benchmarks" / STAGES[stage].format(robot=robot)
    if "{robot}" not in STAGES[stage]:
        folder = folder / robot
    seconds = 0.0
    for broken in sets:
        tsv = folder / f"{broken}.tsv"
        if not tsv.is_file():
            raise SystemExit(f"{tsv}: no benchmark file; run the stage first (see --help)")
        seconds += float(pd.read_csv(tsv, sep="\t")["s"].iloc[-1])
    return seconds / len(sets)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--configfile", nargs="*", default=[], help="the run's overlays of config/config.yaml")
    args = ap.parse_args()
    run = load(ROOT, *[Path(f).resolve() for f in args.configfile])
    paper = load(ROOT)
    total = 0.0
    print(f"measured: {args.results}, {run['threads']} threads per job")
    for robot in paper["robots"]:
        n = len(study_sets(paper, robot))
        for stage in STAGES:
            each = per_set_seconds(args.results, run, robot, stage)
            total += each * n
            print(f"  {robot:10s} {stage:11s} {each:6.1f} s per set x {n} sets = {each * n / 3600:5.2f} h")
    cores = run["threads"]
    print(f"paper study (learning and evaluation, one {cores}-thread job at a time): {total / 3600:.1f} h on "
          f"{cores} cores = {total * cores / 3600:.1f} core-hours (projection from measured job times)")


if __name__ == "__main__":
    main()
