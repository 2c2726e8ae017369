"""Print the numbers docs/REPRODUCTION.md quotes from a study's tables, as Markdown.

    .venv/bin/python scripts/evidence_numbers.py docs/evidence            # committed tables
    .venv/bin/python scripts/evidence_numbers.py /path/to/results/tables  # with trials.csv: the extension's cost
    .venv/bin/python scripts/evidence_numbers.py docs/full --sample docs/evidence

Per robot, level and strategy: the share of failure sets at s-ratio 100 % with its 95 % Wilson
interval over the sets, at K_max and at k_extended; the budget k at which a share first reaches
more than 70 % (the paper's "more than 70 %" for the Lizard's m, its bar modexp.findings.BARS'); per-run success and the paired
differences between strategies (rates.csv, paired.csv); the sets that miss 100 % beside those that
reach it (their primitives' speed and the planner's iterations, speed.csv); with --sample, whether
a sampled study's intervals hold the shares on every set; and, where trials.csv is there, what
the runs past K_max cost in simulations.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd
from scipy.stats import spearmanr

from modexp.evaluation import STRATEGIES
from modexp.findings import BARS
from modexp.sratio import budget_share, wilson

MORE_THAN = BARS["more than 70 %"].value  # the paper's "more than 70 %": a share above it, not at it


def shares(summary: pd.DataFrame, budget: pd.DataFrame) -> str:
    by_k = budget_share(budget)
    k_ext = int(budget.k.max())
    rows = [f"| robot | level | strategy | sets | at s-ratio 100 % by K_max [95 % interval] | by k = {k_ext} |"
            f" mean s-ratio | median speed | first k with more than {MORE_THAN:g} % of sets at 100 % |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for row in summary.itertuples():
        line = by_k[(by_k.robot == row.robot) & (by_k.level == row.level) & (by_k.strategy == row.strategy)]
        at_ext = float(line[line.k == k_ext].percent.iloc[0])
        reached = line[line.percent > MORE_THAN].k
        rows.append(f"| {row.robot} | {row.level} | {row.strategy} | {row.sets} | {row.share_100:.0f} %"
                    f" [{row.share_100_low:.0f}-{row.share_100_high:.0f}] | {at_ext:.0f} % | {row.mean_sratio:.1f} |"
                    f" {row.median_speed:.2f} | {int(reached.min()) if len(reached) else 'not by ' + str(k_ext)} |")
    return "\n".join(rows)


def pooled(budget: pd.DataFrame, robot: str, levels, k_max: int) -> str:
    """Levels pooled: the share of sets at 100 % over k, with its interval at K_max."""
    sub = budget[(budget.robot == robot) & budget.level.isin(levels)].assign(level=0)  # one pooled level
    shares = budget_share(sub)
    lines = []
    for strategy in STRATEGIES:
        line = shares[shares.strategy == strategy].set_index("k")
        sets = int(line.sets.iloc[0])
        full = (line.percent * sets / 100).round().astype(int)
        low, high = wilson([full[k_max]], [sets])
        crossing = line[line.percent > MORE_THAN]
        before = line.percent[line.index < crossing.index[0]] if len(crossing) else line.percent
        lines.append(f"- {robot}, levels {min(levels)}-{max(levels)}, {strategy}: {full[k_max]} of {sets} sets at 100 %"
                     f" by K_max ({100 * full[k_max] / sets:.0f} %, [{low[0]:.0f}-{high[0]:.0f}]),"
                     f" {full.iloc[-1]} by k = {full.index[-1]};"
                     f" more than {MORE_THAN:g} % of sets first at k = {crossing.index[0] if len(crossing) else 'never'}"
                     + (f" ({before.iloc[-1]:.1f} % at k = {before.index[-1]})" if len(before) else ""))
    return "\n".join(lines)


def paired(rates: pd.DataFrame, differences: pd.DataFrame, measure: str = "success") -> str:
    """Per robot and level: each strategy's mean over sets of `measure` with its interval over
    the sets, and the paired differences over the same sets with their intervals and sign tests."""
    unit = "per-run success [%]" if measure == "success" else "mean speed [module sizes per primitive]"
    rows = [f"| robot | levels | {unit}, r / a / m [95 % interval over sets] | a - m | a - r | m - r |",
            "| --- | --- | --- | --- | --- | --- |"]
    rates, differences = rates[rates.measure == measure], differences[differences.measure == measure]
    digits = 1 if measure == "success" else 2
    for (robot, levels), sub in rates.groupby(["robot", "levels"], sort=False):
        cells = []
        for r in sub.itertuples():
            interval = f" [{r.low:.{digits}f}-{r.high:.{digits}f}]" if pd.notna(r.low) else ""
            cells.append(f"{r.mean:.{digits}f}{interval}")
        row = [robot, levels, " / ".join(cells)]
        for pair in ("a - m", "a - r", "m - r"):
            d = differences[(differences.robot == robot) & (differences.levels == levels) & (differences.pair == pair)]
            if d.empty:
                row.append("-")
                continue
            d = d.iloc[0]
            interval = f" [{d.low:+.{digits}f}, {d.high:+.{digits}f}]" if pd.notna(d.low) else ""
            test = f", p = {d.p:.2g}" if pd.notna(d.p) else ""
            row.append(f"{d.difference:+.{digits}f}{interval}, {d.wins}/{d.losses}/{d.ties}{test}")
        rows.append("| " + " | ".join(row) + " |")
    return "\n".join(rows)


def misses(sratio: pd.DataFrame, speed: pd.DataFrame) -> str:
    """The sets that miss s-ratio 100 % beside those that reach it (levels 1-3): are the misses
    the slow primitives, which need more of the planner's budget?"""
    keys = ["robot", "strategy", "broken"]
    sets = sratio[sratio.level > 0].merge(speed.groupby(keys).speed.mean().reset_index(), on=keys)
    rows = ["| robot | strategy | sets at 100 % / below | median speed, at 100 % / below | median mean iterations,"
            " at 100 % / below | Spearman's rho, speed against s-ratio |", "| --- | --- | --- | --- | --- | --- |"]
    for (robot, strategy), group in sets.groupby(["robot", "strategy"]):
        hit, miss = group[group.sratio == 100], group[group.sratio < 100]
        both = len(hit) and len(miss)  # no median of an empty side, no rank correlation of a constant
        speeds = f"{hit.speed.median():.2f} / {miss.speed.median():.2f}" if both else "-"
        iterations = f"{hit.mean_iterations.median():.1f} / {miss.mean_iterations.median():.1f}" if both else "-"
        rho = "{:+.2f} (p = {:.2g})".format(*spearmanr(group.speed, group.sratio)) if both else "-"
        rows.append(f"| {robot} | {strategy} | {len(hit)} / {len(miss)} | {speeds} | {iterations} | {rho} |")
    return "\n".join(rows)


def inside(summary: pd.DataFrame, sample: pd.DataFrame) -> str:
    """Where a sampled study (the evidence study's 8 sets a level) put each share of sets at
    s-ratio 100 %, against the share on every set: inside its Wilson interval or not."""
    keys = ["robot", "level", "strategy"]
    both = summary.merge(sample, on=keys, suffixes=("", "_sample"))
    both = both[both.sets_sample < both.sets]  # the sampled levels only
    hit = (both.share_100 >= both.share_100_low_sample) & (both.share_100 <= both.share_100_high_sample)
    width = (both.share_100_high - both.share_100_low).agg(["min", "max"])
    width_sample = (both.share_100_high_sample - both.share_100_low_sample).agg(["min", "max"])
    return (f"- {hit.sum()} of {len(both)} shares at the sampled levels lie inside the sample's 95 % interval"
            + "".join(f"; outside: {r.robot} {r.level} {r.strategy}" for r in both[~hit].itertuples())
            + f"; intervals {width['min']:.0f}-{width['max']:.0f} points wide against the sample's"
            f" {width_sample['min']:.0f}-{width_sample['max']:.0f}")


def cost(trials: pd.DataFrame) -> str:
    base, extra = trials.simulations.sum(), trials.extension_simulations.sum()
    missed = (~trials.success).sum()
    late = (trials.reached_at.notna() & ~trials.success).sum()
    return (f"- the extension: {extra:,} simulations past K_max on top of {base:,} up to it (+{100 * extra / base:.0f} %),"
            f" spent by the {missed} of {len(trials)} runs that missed the goal by K_max; {late} of them reached it later")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("tables", type=Path, help="folder with summary.csv and budget.csv (and trials.csv)")
    p.add_argument("--k-max", type=int, default=150)
    p.add_argument("--sample", type=Path, help="a sampled study's tables (docs/evidence): where it put each share")
    args = p.parse_args(argv)
    try:
        summary = pd.read_csv(args.tables / "summary.csv")
        budget = pd.read_csv(args.tables / "budget.csv")
    except OSError as err:
        sys.exit(f"evidence_numbers: {err}")
    print(shares(summary, budget))
    print()
    for robot in sorted(budget.robot.unique()):
        levels = sorted(level for level in budget[budget.robot == robot].level.unique() if level > 0)
        print(pooled(budget, robot, levels, args.k_max))
    if (args.tables / "paired.csv").exists():
        print()
        rates = pd.read_csv(args.tables / "rates.csv", dtype={"levels": str})
        differences = pd.read_csv(args.tables / "paired.csv", dtype={"levels": str})
        for measure in ("success", "speed"):
            print()
            print(paired(rates, differences, measure))
    if (args.tables / "speed.csv").exists():
        print()
        print(misses(pd.read_csv(args.tables / "sratio.csv", dtype={"broken": str}),
                     pd.read_csv(args.tables / "speed.csv", dtype={"broken": str})))
    if args.sample:
        print()
        print(inside(summary, pd.read_csv(args.sample / "summary.csv")))
    if (args.tables / "trials.csv").exists():
        trials = pd.read_csv(args.tables / "trials.csv")
        print(cost(trials))
        healthy = trials[(trials.level == 0) & (trials.strategy == "r")].groupby("robot").success.agg(["sum", "size"])
        print("- healthy r: " + ", ".join(f"{r} {s}/{n}" for r, (s, n) in healthy.iterrows()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
