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


def _levels(table: pd.DataFrame):
    """Each level of each robot, then its failure levels (1 and up) pooled: (robot, label, rows)."""
    for robot, sub in table.groupby("robot", sort=True):
        for level, rows in sub.groupby("level", sort=True):
            yield robot, str(level), rows
        failed = sub[sub.level > 0]
        if failed["level"].nunique() > 1:
            yield robot, f"{failed.level.min()}-{failed.level.max()}", failed


def _interval(samples: tuple, statistic) -> tuple[float, float]:
    """A percentile bootstrap interval, resampling the tuple's arrays together (paired)."""
    if len(samples[0]) < 2:
        return np.nan, np.nan
    result = bootstrap(samples, statistic, paired=True, vectorized=False, n_resamples=RESAMPLES,
                       confidence_level=CONFIDENCE, method="percentile", random_state=np.random.default_rng(SEED))
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def rates(table: pd.DataFrame) -> pd.DataFrame:
    """Per robot, level and strategy: the % of runs that reached the goal by K_max, with the
    Wilson interval over runs (runs independent) and a bootstrap interval over failure sets
    (runs of one set share its primitives; the wider of the two is the honest one)."""
    rows = []
    for robot, levels, sub in _levels(table):
        for strategy in STRATEGIES:
            group = sub[sub.strategy == strategy]
            if group.empty:
                continue
            successes, runs = group["successes"].to_numpy(), group["runs"].to_numpy()
            low, high = wilson([successes.sum()], [runs.sum()], CONFIDENCE)
            set_low, set_high = _interval((successes, runs), lambda s, n: 100.0 * s.sum() / n.sum())
            rows.append({"robot": robot, "levels": levels, "strategy": strategy, "sets": len(group),
                         "runs": int(runs.sum()), "successes": int(successes.sum()),
                         "rate": 100.0 * successes.sum() / runs.sum(), "rate_low": low[0], "rate_high": high[0],
                         "sets_low": set_low, "sets_high": set_high})
    return pd.DataFrame(rows)


def paired(table: pd.DataFrame, pairs=PAIRS) -> pd.DataFrame:
    """Per robot and level, strategy x against y on the same failure sets: the mean of the
    per-set differences of per-run success (points of s-ratio), with a bootstrap interval over
    the sets, how many sets each wins, and a two-sided sign test over the sets that differ.
    A level of one set (the healthy robot) compares its runs instead: Fisher's exact test,
    no interval over sets."""
    wide = table.pivot_table(index=["robot", "level", "broken"], columns="strategy", values=["successes", "runs"])
    rows = []
    for robot, levels, sub in _levels(table):
        cells = wide.loc[sub.drop_duplicates(["robot", "level", "broken"]).set_index(["robot", "level", "broken"]).index]
        for x, y in pairs:
            if x not in cells["runs"] or y not in cells["runs"]:
                continue
            both = cells[[("runs", x), ("runs", y)]].notna().all(axis=1)
            sx, nx = cells[("successes", x)][both].to_numpy(), cells[("runs", x)][both].to_numpy()
            sy, ny = cells[("successes", y)][both].to_numpy(), cells[("runs", y)][both].to_numpy()
            if not len(sx):
                continue
            diff = 100.0 * (sx / nx - sy / ny)
            low, high = _interval((diff,), np.mean)
            wins, losses = int((diff > 0).sum()), int((diff < 0).sum())
            if len(diff) > 1:
                test, p = "sign test over sets", binomtest(wins, wins + losses).pvalue if wins + losses else 1.0
            else:
                test = "Fisher's exact test over runs"
                p = fisher_exact([[sx[0], nx[0] - sx[0]], [sy[0], ny[0] - sy[0]]]).pvalue
            rows.append({"robot": robot, "levels": levels, "pair": f"{x} - {y}", "sets": len(diff),
                         "difference": float(diff.mean()), "low": low, "high": high, "wins": wins,
                         "losses": losses, "ties": len(diff) - wins - losses, "p": float(p), "test": test})
    return pd.DataFrame(rows, columns=["robot", "levels", "pair", "sets", "difference", "low", "high", "wins", "losses",
                                       "ties", "p", "test"])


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
    return _in_order(pd.DataFrame(rows), ["robot", "level", "strategy", "k"])


def hulls(details: list[dict], table: pd.DataFrame) -> pd.DataFrame:
    """Per failure set and strategy: the area of the convex hull of its primitives' end points
    as executed with the failure (m's learning cost, module sizes squared) beside its s-ratio."""
    rows = [{"robot": d["robot"], "level": failure_level(d["broken"]), "broken": d["broken"],
             "strategy": d["strategy"], "hull": end_point_hull(d["primitives"])} for d in details]
    out = pd.DataFrame(rows, columns=["robot", "level", "broken", "strategy", "hull"])
    out = out.merge(table[["robot", "level", "broken", "strategy", "sratio"]], on=["robot", "level", "broken", "strategy"])
    return _in_order(out, ["robot", "level", "broken", "strategy"])


def hull_correlation(hull: pd.DataFrame) -> pd.DataFrame:
    """Per robot and strategy, over the failed sets: Spearman's rank correlation of hull and s-ratio."""
    rows = []
    for (robot, strategy), group in hull[hull.level > 0].groupby(["robot", "strategy"], sort=True):
        rho, p = spearmanr(group["hull"], group["sratio"]) if group["sratio"].nunique() > 1 else (np.nan, np.nan)
        rows.append({"robot": robot, "strategy": strategy, "sets": len(group), "spearman": float(rho), "p": float(p)})
    return _in_order(pd.DataFrame(rows, columns=["robot", "strategy", "sets", "spearman", "p"]), ["robot", "strategy"])


def _in_order(frame: pd.DataFrame, keys: list) -> pd.DataFrame:
    """Rows sorted by `keys`, strategies in the paper's order (r, a, m)."""
    if frame.empty:
        return frame
    order = {s: k for k, s in enumerate(STRATEGIES)}
    return frame.sort_values(list(keys), key=lambda c: c.map(order) if c.name == "strategy" else c,
                             ignore_index=True, kind="stable")
