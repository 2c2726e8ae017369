"""Do a robot's primitives chain? The morphology study's diagnostic (docs/REPRODUCTION.md,
"Unusual robots"): both learners score a primitive run once from the rest pose, but RRT-MP runs
it from wherever the last one ended. Per robot and strategy, on the open floor: each primitive
from the rest pose, then every primitive from each feasible end (the 4 x 4 two-step chains),
and each primitive three times in a row; the share that stays feasible, and why not.

  python scripts/morphology_chains.py <work> --configfile config/morphology.yaml --out docs/morphology/chains.csv
"""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path

import numpy as np
import pandas as pd

from modexp.config import load
from modexp.failure import Failure
from modexp.primitive import Learner, parameters
from modexp.io import read_json
from modexp.simulation import REASONS

REPEATS = 3


def chains(learner: Learner, x: np.ndarray) -> dict:
    """The feasible share of two-step chains and of REPEATS runs of one primitive; the reasons
    of the infeasible runs (chains and repeats counted together); and the share of infeasible
    chains that end with the whole robot upside down."""
    healthy, k = Failure(), len(x)
    first = learner.simulate(x, healthy)  # from rest: the chains' first step and the repeats' first run
    ok = np.flatnonzero(first.feasible)
    pairs = [(p, q) for p in ok for q in range(k)]
    second = learner.simulate(x[[q for _, q in pairs]], healthy, first.end_state[[p for p, _ in pairs]])
    reasons = Counter(REASONS[int(r)] for r in np.r_[first.reason[~first.feasible], second.reason[~second.feasible]])
    state, alive = first.end_state, first.feasible.copy()
    for _ in range(REPEATS - 1):
        outcome = learner.simulate(x, healthy, state)
        reasons.update(REASONS[int(r)] for r in outcome.reason[alive & ~outcome.feasible])
        alive &= outcome.feasible
        state = outcome.end_state
    failed = ~second.feasible
    flipped = (learner.sim.upright(second.end_state[failed], learner.start) < 0).sum() if failed.any() else 0
    return {"from_rest": len(ok) / k, "two_step": second.feasible.mean() if pairs else 0.0,
            "repeated": alive.mean(), "turned_over": reasons["turned over"], "diverged": reasons["diverged"],
            "robot_flipped": flipped / max(failed.sum(), 1)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("work", type=Path, help="the morphology study's working directory")
    ap.add_argument("--configfile", nargs="+", default=["config/morphology.yaml"])
    ap.add_argument("--out", type=Path, help="also write the table as CSV here")
    args = ap.parse_args()
    config = load(Path.cwd(), *args.configfile)
    summary = pd.read_csv(args.work / "results/morphology/summary.csv")
    rows = []
    for robot in summary.robot.drop_duplicates():
        roots = [args.work / "results/morphology", args.work / "results"]
        root = next(r for r in roots if (r / "models" / f"{robot}.xml").exists())
        learner = Learner.open(root / "models" / f"{robot}.xml", config)
        for strategy, path in (("r", "predefined.json"), ("m", "taskbased/none.json")):
            x = parameters(read_json(root / "primitives" / robot / path, "primitives"), learner.m)
            sratio = summary[(summary.robot == robot) & (summary.strategy == strategy)].sratio.iloc[0]
            rows.append({"robot": robot, "strategy": strategy, "sratio": sratio, **chains(learner, x)})
    table = pd.DataFrame(rows)
    if args.out:
        table.to_csv(args.out, index=False, float_format="%.6g")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    print(f"\nSpearman rho of s-ratio and the two-step share: "
          f"{table[['sratio', 'two_step']].corr(method='spearman').iloc[0, 1]:.2f}")


if __name__ == "__main__":
    main()
