"""The numbers docs/REPRODUCTION.md's Fig. 12 section quotes, from a fig12.csv.

Per run, the mean (range) over the physical robots of the best distance at the trials the paper
quotes (1, 25, 80; each robot's last row with at most that many evaluations); each simulation's
best in its simulation and on the robots (the gap); the paper's comparison, the initialised run at
25 trials against the scratch run at its last; and the first trial at which each initialised run's
mean reaches the scratch run's final mean (the paper's finding: 25 of 80).

  python scripts/fig12_numbers.py docs/fig12/fig12.csv
  python scripts/fig12_numbers.py docs/fig12/supplement/fig12_supplement.csv
"""

from __future__ import annotations

import argparse

import pandas as pd

MARKS = (1, 25, 80)


def at(table: pd.DataFrame, trials: int) -> pd.DataFrame:
    """Per run and seed, the row with the most evaluations up to `trials`."""
    rows = table[table.evaluations <= trials].sort_values("evaluations")
    return rows.groupby(["run", "seed"]).last()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("table", help="fig12.csv")
    table = pd.read_csv(ap.parse_args().table)
    last = int(table.evaluations.max())
    best = table.pivot_table(index=["run", "evaluations"], columns="seed", values="best_cm")
    final = best.loc["scratch"].mean(axis=1).iloc[-1]
    print(f"{table.seed.nunique()} physical robots, {last} trials each, "
          f"{table.evaluations.iloc[0] // table.iteration.iloc[0]} trials an iteration")
    for run in table.run.unique():
        cells = []
        for mark in (*MARKS, last) if last not in MARKS else MARKS:
            rows = at(table[table.run == run], mark)
            if len(rows):
                n = int(rows.evaluations.max())
                cells.append(f"{mark}({n}) {rows.best_cm.mean():.1f} ({rows.best_cm.min():.1f}-{rows.best_cm.max():.1f})")
        print(f"{run:12s} trials " + "  ".join(cells) + " cm")
        if run != "scratch":
            rows = table[table.run == run].groupby("seed").first()
            reached = best.loc[run].index[best.loc[run].mean(axis=1) >= final]
            print(f"{'':12s} its simulation's best: {rows.sim_best_in_simulation_cm.iloc[0]:.1f} cm in simulation, "
                  f"{', '.join(f'{v:.1f}' for v in rows.sim_best_on_robot_cm)} cm on the robots; "
                  f"reaches scratch's final mean ({final:.1f} cm) "
                  + (f"at trial {reached[0]}" if len(reached) else "never"))
    early = at(table[table.run == "initialised"], 25).best_cm
    late = at(table[table.run == "scratch"], last).best_cm
    print(f"the paper's comparison: initialised at {int(at(table, 25).evaluations.max())} trials {early.mean():.1f} cm "
          f"against scratch at {last} {late.mean():.1f} cm (mean); initialised ahead on "
          f"{int((early.values >= late.values).sum())} of {len(late)} robots")


if __name__ == "__main__":
    main()
