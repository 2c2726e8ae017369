"""The numbers docs/REPRODUCTION.md quotes for Fig. 13, printed from its committed tables.

  python scripts/fig13_numbers.py docs/fig13

Per case and gap size: success open loop and with replanning (runs reaching the goal, with the
95 % interval) beside the plans' success in simulation, the median end distance and, open loop,
the median distance of the executed end from the planned one; then the robot minutes and the
planning's wall time per plan (planning.csv, machine-dependent).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path, help="a folder with fig13.csv and planning.csv (docs/fig13)")
    folder = ap.parse_args().folder
    table = pd.read_csv(folder / "fig13.csv")
    for (case, gap), rows in table.groupby(["case", "gap"], sort=False):
        by = rows.set_index("mode")
        parts = [f"{case:18s} gap {gap:g}: sim {by.planned_success.iloc[0]:.0f} %"
                 f" ({by.planned_low.iloc[0]:.0f}-{by.planned_high.iloc[0]:.0f})"]
        for mode in by.index:
            r = by.loc[mode]
            parts.append(f"{mode} {r.success:.0f} % ({r.low:.0f}-{r.high:.0f}), end {r.end_distance:.2f}"
                         + (f", off plan {r.end_offset:.2f}" if mode == "open_loop" else f", replans {r.replans:g}")
                         + f", {r.execution_minutes:.2f} robot min")
        print("; ".join(parts))
    planning = pd.read_csv(folder / "planning.csv")
    for kind, rows in planning.groupby("plans", sort=False):
        print(f"planning, {kind}: {rows['count'].sum()} plans, {rows.seconds.sum() / rows['count'].sum():.2f} s a plan"
              f" (per case {rows.seconds_per_plan.min():.2f}-{rows.seconds_per_plan.max():.2f} s)")


if __name__ == "__main__":
    main()
