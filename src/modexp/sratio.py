"""s-ratio tables (paper Sec. V-A): the share of RRT-MP runs that reached the goal, and the
summaries behind Figs 9 and 10."""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.stats import binomtest

from . import cost, failure
from .evaluation import STRATEGIES

THRESHOLDS = np.arange(0, 101, 5)
BUDGET_STEP = 25  # iterations between the budgets of budget.csv


def sratio(trials: pd.DataFrame) -> pd.DataFrame:
    """One row per robot, strategy and failure set: s-ratio (% of runs that reached the goal)."""
    keys = ["robot", "strategy", "level", "broken"]
    out = trials.groupby(keys, sort=True).agg(runs=("success", "size"), successes=("success", "sum"),
                                               mean_iterations=("iterations", "mean")).reset_index()
    out["sratio"] = 100.0 * out["successes"] / out["runs"]
    return out


def curve(table: pd.DataFrame, thresholds=THRESHOLDS) -> pd.DataFrame:
    """Fig. 10: per robot, level and strategy, the % of the B_i failure sets whose s-ratio is at
    least each threshold."""
    rows = []
    for (robot, level, strategy), group in table.groupby(["robot", "level", "strategy"], sort=True):
        values = group["sratio"].to_numpy()
        for threshold in thresholds:
            rows.append({"robot": robot, "level": level, "strategy": strategy, "threshold": threshold,
                         "sets": len(values), "percent": 100.0 * float(np.mean(values >= threshold))})
    return pd.DataFrame(rows)


def summary(table: pd.DataFrame, speed: pd.DataFrame, trials: pd.DataFrame | None = None,
            edges: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per robot, level and strategy: sets, share with s-ratio = 100 % and >= 50 %, mean s-ratio,
    median primitive speed; and with the trials (the runs `table` was made of), the median
    closest approach to the goal of the runs that missed it (`closest_missed`, module sizes;
    empty where none missed, and everywhere without the trials); with `edges` (edge_lengths),
    the median edge length of the saved trees from the start and from later nodes
    (`edge_start`, `edge_later`: whether the primitives keep moving the robot once under way)."""
    keys = ["robot", "level", "strategy"]
    grouped = table.groupby(keys, sort=True)
    out = grouped.agg(sets=("sratio", "size"), mean_sratio=("sratio", "mean")).reset_index()
    full = grouped["sratio"].apply(lambda s: int((s >= 100).sum())).to_numpy()
    out["share_100"] = 100.0 * full / out["sets"]
    out["share_50"] = grouped["sratio"].apply(lambda s: 100.0 * (s >= 50).mean()).to_numpy()
    low, high = wilson(full, out["sets"])
    out["share_100_low"], out["share_100_high"] = low, high
    median = speed.groupby(["robot", "level", "strategy"])["speed"].median().rename("median_speed")
    out = out.join(median, on=keys)
    if trials is not None and "closest" in trials:
        missed = trials[~trials["success"].astype(bool)]
        out = out.join(missed.groupby(keys)["closest"].median().rename("closest_missed"), on=keys)
    else:
        out["closest_missed"] = np.nan
    for column, from_start in (("edge_start", True), ("edge_later", False)):
        if edges is None:
            out[column] = np.nan
            continue
        chosen = edges[edges["from_start"] == from_start]
        out = out.join(chosen.groupby(keys)["length"].median().rename(column), on=keys)
    order = {s: k for k, s in enumerate(STRATEGIES)}
    out = out.sort_values(["robot", "level", "strategy"], key=lambda c: c.map(order) if c.name == "strategy" else c)
    return out[["robot", "level", "strategy", "sets", "share_100", "share_100_low", "share_100_high", "share_50",
                "mean_sratio", "median_speed", "closest_missed", "edge_start", "edge_later"]]


def wilson(successes, trials, confidence: float = 0.95):
    """The Wilson score interval of a share, in %: a share of failure sets is a binomial
    proportion over few sets (8 to 14 a level here), where the normal interval is too narrow."""
    bounds = [binomtest(int(k), int(n)).proportion_ci(confidence, method="wilson") for k, n in zip(successes, trials)]
    return (np.array([100.0 * b.low for b in bounds]), np.array([100.0 * b.high for b in bounds]))


def speeds(details: list[dict]) -> pd.DataFrame:
    """Fig. 9's data: each primitive's speed (module sizes per primitive) as executed in each
    evaluation job (an infeasible primitive moves the robot nowhere useful: speed 0)."""
    rows = []
    for d in details:
        for p in d["primitives"]:
            rows.append({"robot": d["robot"], "strategy": d["strategy"], "broken": d["broken"],
                         "level": failure.level(d["broken"]),
                         "primitive": p["name"], "speed": p["displacement"] if p["feasible"] else 0.0})
    return pd.DataFrame(rows, columns=["robot", "strategy", "broken", "level", "primitive", "speed"])


def edge_lengths(details: list[dict]) -> pd.DataFrame:
    """Every edge of each evaluation's saved tree (run 0's): its planar length (module sizes)
    and whether it leaves the start or a later node, for summary()'s edge columns."""
    rows = []
    for d in details:
        tree = d.get("tree") or {}
        pivots = np.asarray(tree.get("pivot") or np.zeros((0, 2)), dtype=float)
        for node, parent in enumerate(tree.get("parent") or []):
            if parent >= 0:
                rows.append({"robot": d["robot"], "strategy": d["strategy"], "broken": d["broken"],
                             "level": failure.level(d["broken"]), "from_start": parent == 0,
                             "length": float(cost.distance(pivots[node], pivots[parent]))})
    return pd.DataFrame(rows, columns=["robot", "strategy", "broken", "level", "from_start", "length"])


def budgets(k_max: int, k_extended: int) -> list[int]:
    """The budgets k of budget.csv: every BUDGET_STEP iterations, K_max and k_extended."""
    return sorted({*range(BUDGET_STEP, k_extended + 1, BUDGET_STEP), k_max, k_extended})


def budget(trials: pd.DataFrame, k_max: int, k_extended: int) -> pd.DataFrame:
    """The s-ratio of each robot, failure set and strategy had RRT-MP stopped after k
    iterations, for every budget k up to k_extended: the runs that reached the goal by k.
    At k = K_max it is sratio.csv's."""
    keys = ["robot", "level", "broken", "strategy"]
    reached = trials["reached_at"].astype("Float64").fillna(np.inf).to_numpy(dtype=float)
    frames = []
    for k in budgets(k_max, k_extended):
        by_k = trials[keys].assign(k=k, sratio=100.0 * (reached <= k))
        frames.append(by_k.groupby(keys + ["k"], sort=True)["sratio"].mean().reset_index())
    return pd.concat(frames).sort_values(keys + ["k"], ignore_index=True)


def budget_share(table: pd.DataFrame) -> pd.DataFrame:
    """Per robot, level, strategy and budget k: the % of failure sets whose s-ratio is 100 %."""
    grouped = table.groupby(["robot", "level", "strategy", "k"], sort=True)["sratio"]
    return grouped.agg(sets="size", percent=lambda s: 100.0 * (s >= 100).mean()).reset_index()
