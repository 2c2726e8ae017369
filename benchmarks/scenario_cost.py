"""What a scenario study cost against running each scenario as a study of its own.

From the Snakemake benchmark files of a finished scenario study (wall seconds per job), sums
per scenario the learning (predefined, adapted, task-based) and the evaluation it reads, and
counts each stage once where scenarios share it (modexp.study.Studies: the same holder). So
"shared" is what the run cost, "separate" what the same scenarios run one study each would.

  python benchmarks/scenario_cost.py --directory /work/lz --configfile config/scenarios/scene.yaml
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from modexp.config import load, study_sets
from modexp.study import Studies, comparison_name, scenario_configs

ROOT = Path(__file__).resolve().parents[1]
LEARNING = ("predefined", "adapted", "taskbased")


def jobs(studies: Studies, root: str):
    """(stage, benchmark file) of every learning and evaluation job a study reads."""
    config = studies.configs[root]
    for robot in config["robots"]:
        sets = study_sets(config, robot)
        holder = studies.holder(root, "predefined", robot)
        yield "learning", f"{holder}benchmarks/predefined/{robot}.tsv"
        for broken in sets:
            for stage, strategy in (("adapted", "a"), ("taskbased", "m")):
                if strategy in config["strategies"]:
                    yield "learning", f"{studies.holder(root, stage, robot)}benchmarks/{stage}/{robot}/{broken}.tsv"
            for strategy in config["strategies"]:
                holder = studies.holder(root, "evaluate", robot, strategy)
                yield "evaluation", f"{holder}benchmarks/evaluate/{robot}/{strategy}/{broken}.tsv"


def seconds(directory: Path, path: str) -> float:
    tsv = directory / path
    if not tsv.is_file():
        raise SystemExit(f"{tsv}: no benchmark file; run the scenarios first")
    return float(pd.read_csv(tsv, sep="\t")["s"].iloc[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--directory", type=Path, default=Path("."), help="the study's working directory")
    ap.add_argument("--configfile", nargs="+", required=True, help="the run's overlays, with its scenarios")
    args = ap.parse_args()
    config = load(ROOT, *[Path(f).resolve() for f in args.configfile])
    studies = Studies(scenario_configs(config, ROOT, {}, comparison_name(config, args.configfile)))
    scenarios = [root for root in studies.configs if root != "results/"]
    shared, separate = {}, {"learning": 0.0, "evaluation": 0.0}
    for root in scenarios:
        own = {"learning": 0.0, "evaluation": 0.0}
        for kind, path in dict.fromkeys(jobs(studies, root)):
            own[kind] += seconds(args.directory, path)
            shared[path] = (kind, seconds(args.directory, path))
        for kind in own:
            separate[kind] += own[kind]
        print(f"{root:40s} learning {own['learning'] / 60:6.1f} min, evaluation {own['evaluation'] / 60:6.1f} min")
    run = {kind: sum(s for k, s in shared.values() if k == kind) for kind in separate}
    print(f"as run (shared stages once): learning {run['learning'] / 60:.1f} min + evaluation "
          f"{run['evaluation'] / 60:.1f} min = {sum(run.values()) / 60:.1f} min of jobs")
    print(f"as {len(scenarios)} separate studies:        learning {separate['learning'] / 60:.1f} min + evaluation "
          f"{separate['evaluation'] / 60:.1f} min = {sum(separate.values()) / 60:.1f} min of jobs"
          f" ({sum(separate.values()) / max(sum(run.values()), 1e-9):.2f} x)")


if __name__ == "__main__":
    main()
