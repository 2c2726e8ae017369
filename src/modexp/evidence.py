"""The statistics a comparison of strategies rests on, beside the paper's share of sets at
s-ratio 100 % (sratio.py): per-run success with its interval, paired differences over failure
sets, the time to the goal as survival curves, and the hull of the primitives against planning.

The share of sets at 100 % mostly measures run noise (at 95 % success per run a set reaches
20/20 about 36 % of the time), so strategies are compared on the same failure sets: the
difference of their per-run success, set by set, with a bootstrap interval over the sets."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
from scipy.stats import CensoredData, binomtest, bootstrap, ecdf, fisher_exact, spearmanr

from .cost import end_point_hull
from .evaluation import STRATEGIES
from .failure import level as failure_level
from .sratio import wilson

PAIRS = (("a", "m"), ("a", "r"), ("m", "r"))
CONFIDENCE = 0.95
RESAMPLES = 9999
SEED = 0  # the bootstrap's own seed: the same trials give the same intervals
SURVIVAL_STEP = 5  # iterations between the points of survival.csv


MEASURES = ("success", "speed")  # % of a set's runs that reached the goal; its primitives' mean speed


def per_set(table: pd.DataFrame, speed: pd.DataFrame) -> pd.DataFrame:
    """Per robot, failure set and strategy: its runs and successes, `success` (% of the runs,
    the s-ratio) and `speed` (mean executed speed of its primitives, module sizes per primitive)."""
    keys = ["robot", "level", "broken", "strategy"]
    mean_speed = speed.groupby(keys)["speed"].mean().rename("speed")
    out = table[keys + ["runs", "successes"]].join(mean_speed, on=keys)
    return out.assign(success=100.0 * out["successes"] / out["runs"])


def _levels(sets: pd.DataFrame):
    """Each level of each robot, then its failure levels (1 and up) pooled: (robot, label, rows)."""
    for robot, sub in sets.groupby("robot", sort=True):
        for level, rows in sub.groupby("level", sort=True):
            yield robot, str(level), rows
        failed = sub[sub.level > 0]
        if failed["level"].nunique() > 1:
            yield robot, f"{failed.level.min()}-{failed.level.max()}", failed


def _interval(values) -> tuple[float, float]:
    """A percentile bootstrap interval of the mean over failure sets (none for one set)."""
    values = np.asarray(values, dtype=float)
    if len(values) < 2:
        return np.nan, np.nan
    result = bootstrap((values,), np.mean, n_resamples=RESAMPLES, confidence_level=CONFIDENCE,
                       method="percentile", random_state=np.random.default_rng(SEED))
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def rates(sets: pd.DataFrame) -> pd.DataFrame:
    """Per robot, level (and the failed levels pooled), strategy and measure: the mean over
    the failure sets with a bootstrap interval over them (runs of one set share its
    primitives; every set has rrt.runs runs, so the mean success is the per-run success); for
    success also the runs and successes with the Wilson interval over runs, which takes the
    runs as independent (the narrower, optimistic interval)."""
    rows = []
    for robot, levels, sub in _levels(sets):
        for strategy in STRATEGIES:
            group = sub[sub.strategy == strategy]
            for measure in MEASURES if len(group) else ():
                low, high = _interval(group[measure])
                row = {"robot": robot, "levels": levels, "strategy": strategy, "measure": measure, "sets": len(group),
                       "mean": float(group[measure].mean()), "low": low, "high": high}
                if measure == "success":
                    runs, successes = int(group["runs"].sum()), int(group["successes"].sum())
                    wilson_low, wilson_high = wilson([successes], [runs], CONFIDENCE)
                    row |= {"runs": runs, "successes": successes, "wilson_low": wilson_low[0],
                            "wilson_high": wilson_high[0]}
                rows.append(row)
    return pd.DataFrame(rows, columns=["robot", "levels", "strategy", "measure", "sets", "mean", "low", "high", "runs",
                                       "successes", "wilson_low", "wilson_high"])


def paired(sets: pd.DataFrame, pairs=PAIRS) -> pd.DataFrame:
    """Per robot, level and measure, strategy x against y on the same failure sets: the mean of
    the per-set differences (points of s-ratio, or module sizes per primitive), with a
    bootstrap interval over the sets, the sets x wins, loses and ties, and a two-sided sign
    test over the sets that differ. A level of one set (the healthy robot) compares the
    success of its runs instead, by Fisher's exact test, with no interval."""
    index = ["robot", "level", "broken"]
    wide = sets.pivot_table(index=index, columns="strategy", values=["successes", "runs", *MEASURES])
    rows = []
    for robot, levels, sub in _levels(sets):
        cells = wide.loc[pd.MultiIndex.from_frame(sub[index].drop_duplicates())]
        for measure in [m for m in MEASURES if m in cells.columns.get_level_values(0)]:
            for x, y in pairs:
                if x not in cells[measure] or y not in cells[measure]:
                    continue
                both = cells[[(measure, x), (measure, y)]].dropna()
                if both.empty:
                    continue
                diff = (both[(measure, x)] - both[(measure, y)]).to_numpy()
                low, high = _interval(diff)
                wins, losses = int((diff > 0).sum()), int((diff < 0).sum())
                if len(diff) > 1:
                    test, p = "sign test over sets", binomtest(wins, wins + losses).pvalue if wins + losses else 1.0
                elif measure == "success":
                    (sx, sy), (nx, ny) = cells.loc[both.index[0], "successes"][[x, y]], cells.loc[both.index[0], "runs"][[x, y]]
                    test, p = "Fisher's exact test over runs", fisher_exact([[sx, nx - sx], [sy, ny - sy]]).pvalue
                else:
                    test, p = "one set: none", np.nan
                rows.append({"robot": robot, "levels": levels, "measure": measure, "pair": f"{x} - {y}",
                             "sets": len(diff), "difference": float(diff.mean()), "low": low, "high": high,
                             "wins": wins, "losses": losses, "ties": len(diff) - wins - losses, "p": float(p),
                             "test": test})
    return pd.DataFrame(rows, columns=["robot", "levels", "measure", "pair", "sets", "difference", "low", "high",
                                       "wins", "losses", "ties", "p", "test"])


def across(sets: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Scenarios on the same failure sets (their per-set tables by name, the first the
    reference): each scenario's own strategy pairs, and each strategy of every other scenario
    against each of the reference's; a pair is named `scenario:strategy - scenario:strategy`."""
    named = {name: frame.assign(strategy=name + ":" + frame["strategy"]) for name, frame in sets.items()}
    strategies = {name: [s for s in STRATEGIES if f"{name}:{s}" in set(frame.strategy)] for name, frame in named.items()}
    reference, *others = named
    pairs = [(f"{name}:{x}", f"{name}:{y}") for name in named for x, y in PAIRS
             if {x, y} <= set(strategies[name])]
    pairs += [(f"{name}:{x}", f"{reference}:{y}") for name in others for x in strategies[name]
              for y in strategies[reference]]
    return paired(pd.concat(named.values(), ignore_index=True), pairs)


def spread(sets: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Scenarios on the same failure sets (per-set tables by name): per robot, level, measure and
    comparison (a strategy's mean over the sets, or a pair's paired difference), its value in
    each scenario (a column each), their mean and their spread (largest less smallest). Across
    scenarios that differ only in the study seed the spread is the learning's noise: a strategy
    difference stands out of it when every scenario has its sign (`consistent`, of pairs only)
    and its mean exceeds the spread. Only what every scenario has is compared."""
    keys = ["robot", "levels", "measure", "compared"]
    long = []
    for name, frame in sets.items():
        alone = rates(frame).rename(columns={"strategy": "compared"})
        pairs = paired(frame).rename(columns={"pair": "compared", "difference": "mean"})
        long.append(pd.concat([alone, pairs])[keys + ["mean"]].assign(scenario=name))
    wide = pd.concat(long).pivot_table(index=keys, columns="scenario", values="mean", sort=False)
    wide = wide.reindex(columns=list(sets)).dropna()  # what every scenario has (r200 has r alone)
    out = wide.assign(mean=wide.mean(axis=1), spread=wide.max(axis=1) - wide.min(axis=1),
                      consistent=wide.gt(0).all(axis=1) | wide.lt(0).all(axis=1)).reset_index()
    out["consistent"] = out["consistent"].where(out["compared"].str.contains(" - "))  # of a pair, not a strategy alone
    return out.rename_axis(columns=None)


def survival(trials: pd.DataFrame, k_max: int, k_extended: int, step: int = SURVIVAL_STEP) -> pd.DataFrame:
    """Per robot, level and strategy, the % of runs that have not reached the goal after k
    iterations (Kaplan-Meier; runs still searching at k_extended are censored there), with its
    95 % interval, every `step` iterations and at K_max."""
    grid = np.array(sorted({*range(0, k_extended + 1, step), k_max, k_extended}))
    rows = []
    for (robot, level, strategy), group in trials.groupby(["robot", "level", "strategy"], sort=True):
        reached = group["reached_at"].astype("Float64").to_numpy(dtype=float, na_value=np.nan)
        found = np.isfinite(reached) & (reached <= k_extended)
        sf = ecdf(CensoredData(uncensored=reached[found], right=np.full((~found).sum(), float(k_extended)))).sf
        if found.any():
            with warnings.catch_warnings():  # undefined where no run is left: an empty bound
                warnings.simplefilter("ignore", RuntimeWarning)
                band = sf.confidence_interval(CONFIDENCE, method="log-log")
            value, low, high = (np.clip(f.evaluate(grid), 0, 1) for f in (sf, band.low, band.high))
        else:
            value = low = high = np.ones(len(grid))
        for k, v, lo, hi in zip(grid, value, low, high):
            rows.append({"robot": robot, "level": level, "strategy": strategy, "k": int(k), "runs": len(group),
                         "percent": 100.0 * v, "low": 100.0 * lo, "high": 100.0 * hi})
    return in_order(pd.DataFrame(rows), ["robot", "level", "strategy", "k"])


def hulls(details: list[dict], table: pd.DataFrame) -> pd.DataFrame:
    """Per failure set and strategy: the area of the convex hull of its primitives' end points
    as executed with the failure (m's learning cost, module sizes squared) beside its s-ratio."""
    rows = [{"robot": d["robot"], "level": failure_level(d["broken"]), "broken": d["broken"],
             "strategy": d["strategy"], "hull": end_point_hull(d["primitives"])} for d in details]
    out = pd.DataFrame(rows, columns=["robot", "level", "broken", "strategy", "hull"])
    out = out.merge(table[["robot", "level", "broken", "strategy", "sratio"]], on=["robot", "level", "broken", "strategy"])
    return in_order(out, ["robot", "level", "broken", "strategy"])


def hull_correlation(hull: pd.DataFrame) -> pd.DataFrame:
    """Per robot and strategy, over the sets given: Spearman's rank correlation of hull and s-ratio."""
    rows = []
    for (robot, strategy), group in hull.groupby(["robot", "strategy"], sort=True):
        rho, p = spearmanr(group["hull"], group["sratio"]) if group["sratio"].nunique() > 1 else (np.nan, np.nan)
        rows.append({"robot": robot, "strategy": strategy, "sets": len(group), "spearman": float(rho), "p": float(p)})
    return in_order(pd.DataFrame(rows, columns=["robot", "strategy", "sets", "spearman", "p"]), ["robot", "strategy"])


def in_order(frame: pd.DataFrame, keys: list) -> pd.DataFrame:
    """Rows sorted by `keys`, strategies in the paper's order (r, a, m)."""
    if frame.empty:
        return frame
    order = {s: k for k, s in enumerate(STRATEGIES)}
    return frame.sort_values(list(keys), key=lambda c: c.map(order) if c.name == "strategy" else c,
                             ignore_index=True, kind="stable")
