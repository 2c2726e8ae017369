"""The numbers docs/REPRODUCTION.md quotes from the morphology study: the pooled test of m
against r (paired.csv), then what tells the robots m does better on from the others: their
predefined primitives that fail (D - d below one module size, or infeasible), r's hull and m's,
and their shape (modules, branch points, depth, pitch hinges, modules off the pivot's layer).

  python scripts/morphology_numbers.py docs/morphology
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from modexp.morphology import RANDOM, is_generated

FAILS = 1.0  # a predefined primitive whose D - d is below one module size hardly moves the robot there


def robots(summary: pd.DataFrame, paired: pd.DataFrame) -> pd.DataFrame:
    """One row per robot: r's and m's s-ratio and hull, m's gain and Fisher's p, r's failing
    predefined primitives and the robot's shape."""
    wide = summary.pivot(index="robot", columns="strategy")
    dd = wide[[c for c in wide.columns.get_level_values(0).unique() if c.startswith("dd_")]].xs("r", axis=1, level=1)
    test = paired[(paired.measure == "success") & (paired.robot != RANDOM)].set_index("robot")
    out = pd.DataFrame({"modules": wide["modules"]["r"], "r": wide["sratio"]["r"], "m": wide["sratio"]["m"],
                        "gain": test["difference"], "p": test["p"], "r_hull": wide["hull"]["r"],
                        "m_hull": wide["hull"]["m"], "failing": (dd.isna() | (dd < FAILS)).sum(axis=1),
                        "worst_dd": dd.min(axis=1), "branch_points": wide["branch_points"]["r"],
                        "depth": wide["depth"]["r"], "pitch": wide["pitch"]["r"],
                        "off_layer": wide["off_layer"]["r"]})
    return out.loc[summary.robot.drop_duplicates()]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("folder", type=Path, help="results/morphology of a morphology study")
    args = ap.parse_args()
    summary, paired = (pd.read_csv(args.folder / name) for name in ("summary.csv", "paired.csv"))
    print(paired[paired.robot == RANDOM].to_string(index=False, float_format=lambda v: f"{v:.3g}"), end="\n\n")
    table = robots(summary, paired)
    print(table.to_string(float_format=lambda v: f"{v:.3g}"), end="\n\n")
    generated = table[[is_generated(name) for name in table.index]]
    groups = {"m better": generated.gain > 0, "equal": generated.gain == 0, "m worse": generated.gain < 0}
    medians = pd.DataFrame({name: {"robots": rows.sum(), **generated[rows].median()} for name, rows in groups.items()}).T
    print("medians over the generated robots, by m's gain over r\n" + medians.to_string(float_format=lambda v: f"{v:.3g}"))


if __name__ == "__main__":
    main()
