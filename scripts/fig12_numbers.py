"""The numbers docs/REPRODUCTION.md's Fig. 12 section quotes, from a fig12.csv.

Per run, the mean (range) over the physical robots of the best distance at the iterations the
paper quotes (1, 25, 80); each simulation's best in its simulation and on the robots (the gap);
and the first iteration at which each initialised run's mean reaches the scratch run's final mean
(the paper's finding: 25 of 80).

  python scripts/fig12_numbers.py docs/fig12/fig12.csv
"""

from __future__ import annotations

import argparse

import pandas as pd

MARKS = (1, 25, 80)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("table", help="fig12.csv")
    table = pd.read_csv(ap.parse_args().table)
    best = table.pivot_table(index=["run", "iteration"], columns="seed", values="best_cm")
    final = best.loc["scratch"].mean(axis=1).iloc[-1]
    for run in table.run.unique():
        curve = best.loc[run]
        cells = [f"it{m} {curve.loc[m].mean():.1f} ({curve.loc[m].min():.1f}-{curve.loc[m].max():.1f})"
                 for m in MARKS if m in curve.index]
        print(f"{run:12s} " + "  ".join(cells) + " cm")
        if run != "scratch":
            rows = table[table.run == run].groupby("seed").first()
            reached = curve.index[curve.mean(axis=1) >= final]
            print(f"{'':12s} its simulation's best: {rows.sim_best_in_simulation_cm.iloc[0]:.1f} cm in simulation, "
                  f"{', '.join(f'{v:.1f}' for v in rows.sim_best_on_robot_cm)} cm on the robots; "
                  f"reaches scratch's final mean ({final:.1f} cm) "
                  + (f"at iteration {reached[0]}" if len(reached) else "never"))


if __name__ == "__main__":
    main()
