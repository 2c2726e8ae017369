"""The paper's findings beside ours, computed from a study's committed tables, with the verdict.

    python -m modexp.findings docs/evidence     # or docs/full: any folder with the study's tables

It reads the study's summary.csv, rates.csv and paired.csv (modexp.evidence made the last two),
and beside the study (by default in the folder above it) the seeds scenario
(scenarios/seeds: summary.csv, spread.csv) and the morphology study (morphology: paired.csv),
and prints two Markdown tables: the bar each of the paper's words stands for, and the findings,
one row per claim, robot and levels (levels 1-3 pooled first, then each level at the study's
resolution). docs/REPRODUCTION.md holds what it prints for docs/evidence, and
tests/test_findings.py fails when the two differ.

The verdict is `judge`'s, the only place the rule is written: a claim is judged on its 95 %
interval against its word's bar (BARS), and a comparison of strategies also on the sign test
over the sets that differ. A claim the scene or the planner was calibrated to meet (CALIBRATED)
holds by construction: its row says so and gives no verdict.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from .sratio import wilson

ALPHA = 0.05  # the sign test (or, for one set, Fisher's exact test) agrees when p < ALPHA
YES, NO, NOT_SHOWN, CALIBRATION = "**Yes**", "**No**", "not shown", "calibration target"


@dataclass(frozen=True)
class Bar:
    """What one of the paper's words means as a number: the claim holds above `value` (below,
    where `above` is false); a value of None is the healthy robot's own."""
    value: float | None
    above: bool
    on: str
    reason: str


BARS = {
    "reach the goal": Bar(95.0, True, "per-run success, %",
                          "said of the healthy robots with no qualifier, so nearly every run; 95 % allows one miss "
                          "in 20 (20 runs of 20 give Wilson [84-100], so one set's 20 runs cannot show it)"),
    "almost all": Bar(70.0, True, "share of sets at s-ratio 100 %",
                      "the paper gives no number; it says it of r and a beside m's \"more than 70 %\", so it means "
                      "at least that: the lenient reading, under which a No is a No for any stricter one and a Yes "
                      "says no more than \"more than 70 %\""),
    "more than 70 %": Bar(70.0, True, "share of sets at s-ratio 100 %", "the paper's own number (for m)"),
    "beats": Bar(0.0, True, "per-run success, x - y on the same sets, points", "any gain"),
    "suffers more": Bar(0.0, True, "per-run success, Lizard - Quadropod, points",
                        "any loss; the robots' sets differ, so no paired test: the gap between their intervals"),
    "falls": Bar(None, False, "mean primitive speed, module sizes per primitive",
                 "below the healthy robot's (one set: a value, not an interval)"),
    "faster": Bar(0.0, True, "mean primitive speed, x - y on the same sets", "any gain"),
}

# (robot, levels, strategy) -> what was calibrated so that the paper's finding there holds
# (issues 4, 18 and 25: the scene and the planner's rule were set on r and a, never on m).
CALIBRATED = {
    ("lizard", "0", "r"): "the scene",
    ("quadropod", "0", "r"): "the scene",
    ("lizard", "1", "a"): "the scene and the planner rule",
}
# The seeds scenario's learning that is the study's own (config/scenarios/seeds.yaml: it shares
# the study seed's learning and runs), so its rows are the study's, not another learning.
STUDY_LEARNING = "seed2015"


@dataclass(frozen=True)
class Evidence:
    """One claim's quantity: its value and 95 % interval (nan: none, one set), and for a
    comparison of strategies the sets x wins and loses and the test's p."""
    value: float
    low: float
    high: float
    wins: int | None = None
    losses: int | None = None
    p: float | None = None
    test: str | None = None


def judge(evidence: Evidence, bar: float, above: bool = True) -> tuple[str, str]:
    """The verdict and its reason: Yes when the interval lies wholly on the claim's side of the
    bar and, for a comparison, its test agrees (p < ALPHA, the majority of the sets that differ
    on the same side); No the mirror; anything else not shown. A comparison on one set has no
    interval: its runs are the units and its test decides alone."""
    toward = 1.0 if above else -1.0
    if math.isnan(evidence.low) or math.isnan(evidence.high):
        if evidence.p is None:
            return NOT_SHOWN, "no interval"
        side, where = _sign(toward * (evidence.value - bar)), "the difference"
    else:
        low, high = sorted((toward * (evidence.low - bar), toward * (evidence.high - bar)))
        side, where = (1 if low > 0 else -1 if high < 0 else 0), "the interval"
    if side == 0:
        return NOT_SHOWN, f"{where} holds the bar ({bar:.3g})"
    place = f"{where} lies {'above' if side * toward > 0 else 'below'} {bar:.3g}"
    if evidence.p is None:
        return (YES if side > 0 else NO), place
    test = f"{evidence.test}: p = {evidence.p:.3g}"
    if evidence.wins is not None and where == "the interval":
        test += f", {evidence.wins + evidence.losses} sets differ"
    majority = _sign(toward * (evidence.wins - evidence.losses)) if evidence.wins is not None else side
    if evidence.p < ALPHA and majority == side:
        return (YES if side > 0 else NO), f"{place}; {test}"
    return NOT_SHOWN, f"{place}, but the test disagrees ({test})"


def _sign(x: float) -> int:
    return 1 if x > 0 else -1 if x < 0 else 0


def _signed(x: float, digits: int) -> str:
    return f"{x + 0.0:+.{digits}f}"


@dataclass
class Study:
    """The tables the findings rest on: the study's, the seeds scenario's and the morphology study's."""
    summary: pd.DataFrame
    rates: pd.DataFrame
    paired: pd.DataFrame
    seeds: pd.DataFrame
    spread: pd.DataFrame
    morphology: pd.DataFrame


def load(folder: Path, seeds: Path, morphology: Path) -> Study:
    """The tables, read as modexp wrote them (levels as text: "1-3" is a pooled label)."""
    paths = (folder / "summary.csv", folder / "rates.csv", folder / "paired.csv", seeds / "summary.csv",
             seeds / "spread.csv", morphology / "paired.csv")
    return Study(*(pd.read_csv(path, dtype={"levels": str, "broken": str}) for path in paths))


def _order(labels) -> list[str]:
    """The failed levels, pooled first ("1-3"), then each: healthy ("0") is not a failure."""
    return sorted((x for x in labels if x != "0"), key=lambda x: ("-" not in x, x))


def _pool(summary: pd.DataFrame, robot: str, label: str) -> pd.DataFrame:
    """summary.csv's rows of a robot's levels named by a label: "2" one level, "1-3" levels 1 to 3."""
    first, _, last = label.partition("-")
    return summary[(summary.robot == robot) & summary.level.between(int(first), int(last or first))]


def shares(summary: pd.DataFrame, rates: pd.DataFrame) -> pd.DataFrame:
    """Per robot, levels and strategy: the sets at s-ratio 100 % and their share's Wilson
    interval over the sets, summary.csv's per level and pooled over the levels that rates.csv
    pools (its label "1-3", modexp.evidence's): the pooled sets are the levels' sets together."""
    per_level = summary.assign(levels=summary.level.astype(str),
                               full=(summary.share_100 * summary.sets / 100).round().astype(int))
    out = [per_level]
    pools = rates.loc[rates.levels.str.contains("-"), ["robot", "levels"]].drop_duplicates()
    for robot, label in pools.itertuples(index=False):
        pooled = _pool(per_level, robot, label).groupby("strategy", sort=False)[["full", "sets"]].sum().reset_index()
        low, high = wilson(pooled.full, pooled.sets)
        out.append(pooled.assign(robot=robot, levels=label, share_100=100.0 * pooled.full / pooled.sets,
                                 share_100_low=low, share_100_high=high))
    return pd.concat(out, ignore_index=True)


def spreads(seeds: pd.DataFrame, spread: pd.DataFrame) -> dict:
    """The seeds scenario's spread between learnings (largest less smallest), keyed by (robot,
    levels, measure, compared): spread.csv's per-run success and speed, and the share of sets at
    s-ratio 100 % from its summary.csv (measure "share")."""
    out = {(r.robot, r.levels, r.measure, r.compared): r.spread for r in spread.itertuples()}
    share = seeds.groupby(["robot", "level", "strategy"]).share_100.agg(lambda s: s.max() - s.min())
    out |= {(robot, str(level), "share", strategy): value for (robot, level, strategy), value in share.items()}
    return out


def _noted(why: str, spread: float | None, distance: float, digits: int) -> str:
    """The reason, and where the learnings' spread exceeds the claim's distance to its bar, that too."""
    if spread is not None and spread > abs(distance):
        return (f"{why}; the seeds' spread between learnings ({spread:.{digits}f}) exceeds the distance to the bar"
                f" ({abs(distance):.{digits}f})")
    return why


def _calibration(robot: str, levels: str, strategy: str) -> str | None:
    """Why a (robot, levels, strategy) cell holds by construction, or None where it was not calibrated."""
    if (robot, levels, strategy) in CALIBRATED:
        return f"set by {CALIBRATED[robot, levels, strategy]}: holds by construction, not evidence"
    return None


def _pooled_calibration(robot: str, strategy: str, label: str, summary: pd.DataFrame) -> str | None:
    """Pooled levels that hold a calibrated level: which, and how many of the pool's sets it gives."""
    pool = _pool(summary[summary.strategy == strategy], robot, label)
    inside = pool[[(robot, str(level), strategy) in CALIBRATED for level in pool.level]]
    if inside.empty or len(pool) < 2:
        return None
    levels = ", ".join(str(level) for level in inside.level)
    return f"includes the calibrated level {levels} ({inside.sets.sum()} of {pool.sets.sum()} sets)"


def healthy_rows(study: Study, spread: dict) -> list[dict]:
    """"Healthy robots reach the goal with r": the study's healthy r, then each other learning's."""
    claim, bar = "Healthy robots reach the goal with r.", BARS["reach the goal"]
    rows = []
    healthy = study.rates[(study.rates.levels == "0") & (study.rates.strategy == "r") & (study.rates.measure == "success")]
    for r in healthy.itertuples():
        verdict, why = judge(Evidence(r.mean, r.wilson_low, r.wilson_high), bar.value)
        calibrated = _calibration(r.robot, "0", "r")
        if calibrated:
            verdict, why = CALIBRATION, calibrated
        rows.append({"claim": claim, "robot": r.robot, "levels": "0", "verdict": verdict,
                     "ours": f"{int(r.successes)}/{int(r.runs)} runs, Wilson [{r.wilson_low:.1f}-{r.wilson_high:.1f}]",
                     "why": _noted(why, spread.get((r.robot, "0", "success", "r")), r.mean - bar.value, 1)})
    runs = healthy.set_index("robot").runs  # the seeds scenario runs the study's rrt.runs per set
    others = study.seeds[(study.seeds.level == 0) & (study.seeds.strategy == "r") & (study.seeds.scenario != STUDY_LEARNING)]
    for r in others.itertuples():
        n = int(runs[r.robot])
        successes = r.mean_sratio * n / 100
        if abs(successes - round(successes)) > 1e-6:
            raise ValueError(f"seeds scenario {r.scenario}: healthy r {r.mean_sratio} % is not a count of {n} runs")
        low, high = (float(b[0]) for b in wilson([round(successes)], [n]))
        verdict, why = judge(Evidence(r.mean_sratio, low, high), bar.value)
        rows.append({"claim": claim, "robot": r.robot, "levels": "0", "verdict": verdict, "why": why,
                     "ours": f"{r.scenario}'s learning: {round(successes)}/{n} runs, Wilson [{low:.1f}-{high:.1f}]"})
    return rows


def share_rows(study: Study, spread: dict, robot: str, strategy: str, word: str) -> list[dict]:
    """"<strategy> reaches s-ratio 100 % for <word> sets", per levels (Wilson over the sets)."""
    bar = BARS[word]
    claim = f"{robot.title()}: {strategy} reaches s-ratio 100 % for {word} of the sets."
    table = shares(study.summary, study.rates)
    table = table[(table.robot == robot) & (table.strategy == strategy)].set_index("levels")
    rows = []
    for label in _order(table.index):
        s = table.loc[label]
        verdict, why = judge(Evidence(s.share_100, s.share_100_low, s.share_100_high), bar.value)
        calibrated = _calibration(robot, label, strategy)
        pooled = _pooled_calibration(robot, strategy, label, study.summary)
        if calibrated:
            verdict, why = CALIBRATION, calibrated
        elif pooled:
            why = f"{why}; {pooled}"
        rows.append({"claim": claim, "robot": robot, "levels": label, "verdict": verdict,
                     "ours": f"{s.full} of {s.sets} sets, {s.share_100:.1f} %"
                             f" [{s.share_100_low:.1f}-{s.share_100_high:.1f}]",
                     "why": _noted(why, spread.get((robot, label, "share", strategy)), s.share_100 - bar.value, 1)})
    return rows


def pair_rows(study: Study, spread: dict, claim: str, pair: str, measure: str, word: str,
              robots=None, levels=None) -> list[dict]:
    """A comparison of strategies on the same sets (paired.csv), per robot and levels."""
    bar, digits = BARS[word], 1 if measure == "success" else 2
    rows = []
    table = study.paired[(study.paired.pair == pair) & (study.paired.measure == measure)]
    for robot in robots or sorted(table.robot.unique()):
        mine = table[table.robot == robot].set_index("levels")
        for label in levels or _order(mine.index):
            d = mine.loc[label]
            verdict, why = judge(_compared(d), bar.value)
            rows.append({"claim": claim, "robot": robot, "levels": label, "verdict": verdict,
                         "ours": f"{pair}: {_difference(d, digits)}",
                         "why": _noted(why, spread.get((robot, label, measure, pair)), d.difference, digits)})
    return rows


def _compared(d) -> Evidence:
    """A paired.csv row as the evidence of a comparison (its test: the sign test, or Fisher's)."""
    p = None if pd.isna(d.p) else float(d.p)
    return Evidence(float(d.difference), float(d.low), float(d.high), int(d.wins), int(d.losses), p, d.test)


def _difference(d, digits: int, units: str = "sets") -> str:
    """A paired difference with its interval and the sets won / lost / tied (one set: its runs decide)."""
    if pd.isna(d.low):
        return f"{_signed(d.difference, digits)} (one {units[:-1]}: its runs)"
    interval = f"[{_signed(d.low, digits)}, {_signed(d.high, digits)}]"
    return f"{_signed(d.difference, digits)} {interval}, {d.wins}/{d.losses}/{d.ties} {units}"


def robot_rows(study: Study, spread: dict, better: str = "lizard", worse: str = "quadropod") -> list[dict]:
    """"The Quadropod suffers more": per strategy and levels, the robots' per-run success; the
    difference's interval spans every value the two intervals allow (no overlap: it excludes 0)."""
    claim = f"The {worse.title()} suffers more than the {better.title()} (especially at levels 2-3)."
    bar = BARS["suffers more"]
    success = study.rates[study.rates.measure == "success"].set_index(["robot", "levels", "strategy"])
    rows = []
    for strategy in success.index.get_level_values("strategy").unique():
        for label in _order(success.loc[better].index.get_level_values("levels").unique()):
            b, w = success.loc[(better, label, strategy)], success.loc[(worse, label, strategy)]
            difference = b["mean"] - w["mean"]
            verdict, why = judge(Evidence(difference, b.low - w.high, b.high - w.low), bar.value)
            learnings = [spread[key] for key in ((better, label, "success", strategy), (worse, label, "success", strategy))
                         if key in spread]
            rows.append({"claim": claim, "robot": f"{better} - {worse}", "levels": label, "verdict": verdict,
                         "ours": f"{strategy}: {better} {b['mean']:.1f} [{b.low:.1f}-{b.high:.1f}], "
                                 f"{worse} {w['mean']:.1f} [{w.low:.1f}-{w.high:.1f}]",
                         "why": _noted(why, max(learnings, default=None), difference, 1)})
    return rows


def speed_rows(study: Study, spread: dict) -> list[dict]:
    """"Speed falls as modules break": each level's mean speed against the healthy robot's."""
    claim, bar = "Speed falls as modules break (Fig. 9).", BARS["falls"]
    speed = study.rates[study.rates.measure == "speed"].set_index(["robot", "levels", "strategy"])
    rows = []
    for robot in speed.index.get_level_values("robot").unique():
        for strategy in speed.loc[robot].index.get_level_values("strategy").unique():
            healthy = speed.loc[(robot, "0", strategy), "mean"]
            for label in _order(speed.loc[robot].index.get_level_values("levels").unique()):
                s = speed.loc[(robot, label, strategy)]
                verdict, why = judge(Evidence(s["mean"], s.low, s.high), healthy, bar.above)
                rows.append({"claim": claim, "robot": robot, "levels": label, "verdict": verdict,
                             "ours": f"{strategy}: {s['mean']:.2f} [{s.low:.2f}-{s.high:.2f}] against {healthy:.2f} healthy",
                             "why": _noted(why, spread.get((robot, label, "speed", strategy)), s["mean"] - healthy, 2)})
    return rows


def morphology_rows(study: Study) -> list[dict]:
    """The conclusion's "unusual configurations": m - r on the Dog and over the random robots."""
    claim = "Task-based primitives can be derived for unusual configurations (the conclusion; Fig. 11's Dog)."
    table = study.morphology[(study.morphology.measure == "success") & (study.morphology.pair == "m - r")]
    rows = []
    for name in ("dog", "random"):
        d = table[table.robot == name].iloc[0]
        verdict, why = judge(_compared(d), BARS["beats"].value)
        rows.append({"claim": claim, "robot": name, "levels": "0", "verdict": verdict,
                     "ours": f"m - r: {_difference(d, 1, 'robots')}", "why": why})
    return rows


def findings(study: Study) -> list[dict]:
    """Every row of the findings table, in the order of REPRODUCTION's claims."""
    spread = spreads(study.seeds, study.spread)
    return [*healthy_rows(study, spread),
            *share_rows(study, spread, "lizard", "r", "almost all"),
            *share_rows(study, spread, "lizard", "a", "almost all"),
            *share_rows(study, spread, "lizard", "m", "more than 70 %"),
            *pair_rows(study, spread, "a beats m (the paper's Lizard: a better than m).", "a - m", "success", "beats"),
            *pair_rows(study, spread, "a beats r (adapting helps).", "a - r", "success", "beats"),
            *pair_rows(study, spread, "m beats r.", "m - r", "success", "beats"),
            *robot_rows(study, spread),
            *pair_rows(study, spread, "The Quadropod, levels 2-3: a is superior to the other methods.", "a - r",
                       "success", "beats", robots=["quadropod"], levels=["2", "3"]),
            *pair_rows(study, spread, "The Quadropod, levels 2-3: a is superior to the other methods.", "a - m",
                       "success", "beats", robots=["quadropod"], levels=["2", "3"]),
            *speed_rows(study, spread),
            *pair_rows(study, spread, "a is faster than m (the paper's reason why a beats m).", "a - m", "speed", "faster"),
            *morphology_rows(study)]


def markdown(study: Study) -> str:
    """The bars table and the findings table, as REPRODUCTION holds them."""
    lines = ["| the paper's word | its bar | on | why |", "| --- | --- | --- | --- |"]
    for word, bar in BARS.items():
        value = "the healthy robot's" if bar.value is None else f"{bar.value:g}"
        lines.append(f"| {word} | {'above' if bar.above else 'below'} {value} | {bar.on} | {bar.reason} |")
    lines += ["", "| the paper | robot | levels | ours (95 % interval) | verdict | why |",
              "| --- | --- | --- | --- | --- | --- |"]
    lines += claim_lines(findings(study), ["robot", "levels", "ours", "verdict", "why"])
    return "\n".join(lines) + "\n"


def claim_lines(rows: list[dict], columns: list[str]) -> list[str]:
    """Markdown rows, a claim named on its first row only."""
    lines, claim = [], None
    for row in rows:
        shown, claim = ("" if row["claim"] == claim else row["claim"]), row["claim"]
        lines.append("| " + " | ".join([shown, *(str(row[c]) for c in columns)]) + " |")
    return lines


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m modexp.findings", description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path, help="a study's tables: summary.csv, rates.csv, paired.csv (docs/evidence)")
    p.add_argument("--seeds", type=Path, help="the seeds scenario's tables (default: FOLDER/../scenarios/seeds)")
    p.add_argument("--morphology", type=Path, help="the morphology study's tables (default: FOLDER/../morphology)")
    args = p.parse_args(argv)
    seeds = args.seeds or args.folder.parent / "scenarios" / "seeds"
    morphology = args.morphology or args.folder.parent / "morphology"
    try:
        text = markdown(load(args.folder, seeds, morphology))
    except (OSError, ValueError) as err:
        sys.exit(f"modexp.findings: {err}")
    except (KeyError, IndexError) as err:  # a table without a robot, level or pair the findings need
        sys.exit(f"modexp.findings: {args.folder}: the tables lack {err}"
                 " (the findings need the Lizard and the Quadropod at levels 0-3)")
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
