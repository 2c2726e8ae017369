"""One row per primitives file in a work dir's store: how its learning went (robot, stage, failure
set, rest or chained, study seed, PSO iterations, the first with every swarm's best feasible, the
share of the first iteration's rollouts that was infeasible, the iteration by which the median
swarm had 95 % of its last best, simulations spent, feasible primitives from rest, the paper's and
the chained cost). For a record of a learning variant whose study was
stopped, e.g. chained learning's first rule (docs/scenarios/chains/strict_learning.csv, issue 35),
or of how many iterations the chained learner ran (docs/scenarios/chains/learning.csv).

  .venv/bin/python scripts/learning_table.py /work/chains --out docs/scenarios/chains/strict_learning.csv

`--summary TABLE` prints a table's medians per start, kind and budget (the paper's, or past it:
chains_full.yaml's), for the numbers docs/REPRODUCTION.md quotes:

  .venv/bin/python scripts/learning_table.py --summary docs/scenarios/chains/learning.csv --seed 2015
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from modexp.failure import level


def converged_at(history, share=0.95):
    """The median over swarms of the first iteration whose best is `share` of the swarm's last
    best: whether a learner that stopped early (chained learning's budget) stopped short. A swarm
    whose last best is not positive (no progress, or none feasible) has no such iteration."""
    firsts = [next(i + 1 for i, b in enumerate(bests) if b is not None and b >= share * bests[-1])
              for bests in history if bests and bests[-1] is not None and bests[-1] > 0]
    return float(np.median(firsts)) if firsts else None


def row(path: Path) -> dict:
    learned = json.loads(path.read_text())
    primitives = learned["primitives"]
    costs = [p["cost"] for p in primitives]
    chained = [p.get("chained_cost") for p in primitives]
    finite = lambda values: [v for v in values if v is not None and np.isfinite(v)]  # noqa: E731
    return {"key": path.relative_to(path.parents[3 if learned["kind"] == "predefined" else 4]).parts[0],
            "robot": path.parts[-2] if learned["kind"] == "predefined" else path.parts[-3],
            "kind": learned["kind"], "failure": learned["failure"], "start": learned.get("start", "rest"),
            "seed": learned.get("seed", {}).get("study"),  # the study seed (chains_seeds.yaml varies it)
            "iterations": len(learned["history"][0]), "simulations": learned["simulations"],
            # the first iteration at which every swarm's best was feasible (a null best: infeasible)
            "first_feasible": next((i + 1 for i, bests in enumerate(zip(*learned["history"]))
                                    if all(b is not None for b in bests)), None),
            "infeasible_first": learned["infeasible"][0] if learned.get("infeasible") else None,
            "converged_at": converged_at(learned["history"]),
            "feasible": sum(bool(p["feasible"]) for p in primitives), "primitives": len(primitives),
            "mean_cost": np.mean(finite(costs)) if finite(costs) else None,
            "mean_chained_cost": np.mean(finite(chained)) if finite(chained) else None,
            "hull_area": learned.get("hull_area")}


PAPER_BUDGET = 8004  # simulations a set and stage at the paper's 20 x 100 PSO (docs/scenarios.md)


def summary(table: pd.DataFrame) -> pd.DataFrame:
    """Medians per start, kind and budget: how long each learner searched, when its swarms
    converged, what it spent, and the hull from rest of the task-based sets."""
    budget = np.where(table.simulations > PAPER_BUDGET, "past the paper's", "the paper's")
    return table.assign(budget=budget).groupby(["start", "kind", "budget"]).agg(
        files=("key", "size"), iterations=("iterations", "median"), fewest=("iterations", "min"),
        most=("iterations", "max"), converged_at=("converged_at", "median"),
        simulations=("simulations", "median"), least=("simulations", "min"), highest=("simulations", "max"),
        hull_area=("hull_area", "median")).reset_index()


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("workdir", type=Path, nargs="?")
    p.add_argument("--out", type=Path)
    p.add_argument("--summary", type=Path, metavar="TABLE", help="print the medians of a table this script wrote")
    p.add_argument("--seed", type=int, help="with --summary: one study seed's rows")
    p.add_argument("--robots", nargs="+", help="with --summary: these robots' rows")
    p.add_argument("--levels", nargs="+", type=int, help="with --summary: failure sets of these levels (0: healthy)")
    args = p.parse_args(argv)
    if args.summary:
        table = pd.read_csv(args.summary, dtype={"failure": str})
        table = table[table.seed == args.seed] if args.seed is not None else table
        table = table[table.robot.isin(args.robots)] if args.robots else table
        table = table[table.failure.map(level).isin(args.levels)] if args.levels else table
        if table.empty:
            print(f"learning_table: {args.summary}: no rows for that seed, those robots and levels", file=sys.stderr)
            return 1
        print(summary(table).to_markdown(index=False, floatfmt=".6g"))
        return 0
    if args.workdir is None or args.out is None:
        p.error("give a work folder and --out, or --summary TABLE")
    files = sorted((args.workdir / "results" / "store").glob("*/primitives/*/predefined.json"))
    files += sorted((args.workdir / "results" / "store").glob("*/primitives/*/*/*.json"))  # adapted, taskbased
    if not files:
        print(f"learning_table: no primitives under {args.workdir / 'results/store'}", file=sys.stderr)
        return 1
    table = pd.DataFrame([row(f) for f in files]).sort_values(["start", "kind", "robot", "failure", "seed"])
    table.to_csv(args.out, index=False, float_format="%.4g")
    print(f"{args.out}: {len(table)} primitives files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
