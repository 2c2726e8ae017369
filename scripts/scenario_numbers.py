"""The numbers docs/REPRODUCTION.md quotes from a scenario study: per scenario, robot, level
and strategy, the runs that reach the goal by K_max, the sets at s-ratio 100 %, the mean
iterations, the share of iterations that added nothing, and where the misses ended.

  python scripts/scenario_numbers.py /work/lz/results/comparisons/lz
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd


def numbers(trials: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for (robot, level, strategy), runs in trials.groupby(["robot", "level", "strategy"]):
        per_set = runs.groupby("broken").success.mean()
        missed = runs[~runs.success]
        rows.append({"robot": robot, "level": level, "strategy": strategy, "reached": int(runs.success.sum()),
                     "runs": len(runs), "sets_100": int((per_set == 1).sum()), "sets": len(per_set),
                     "iterations": runs.iterations.mean(),
                     "idle_share": runs.idle_iterations.sum() / max(runs.iterations.sum(), 1),
                     "missed_closest": missed.closest.median() if len(missed) else float("nan")})
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("folder", type=Path, help="a scenario file's comparison folder (results/comparisons/NAME)")
    args = ap.parse_args()
    tables = []
    for path in sorted(args.folder.glob("*/tables/trials.csv")):
        tables.append(numbers(pd.read_csv(path, dtype={"broken": str})).assign(scenario=path.parents[1].name))
    if not tables:
        raise SystemExit(f"{args.folder}: no */tables/trials.csv")
    table = pd.concat(tables, ignore_index=True)
    columns = ["scenario"] + [c for c in table.columns if c != "scenario"]
    print(table[columns].to_string(index=False, float_format=lambda v: f"{v:.3g}"))


if __name__ == "__main__":
    main()
