"""Primitives that chain (issue 35): chained learning and the whole-robot turned-over test
against the paper's rules, judged from the committed scenario comparisons by findings' rule.

    python -m modexp.chains docs/scenarios/chains

It reads FOLDER/summary.csv, the comparison of config/scenarios/chains.yaml (the random shapes,
the Dog and the S-bot, healthy); FOLDER/seeds/summary.csv, that of chains_seeds.yaml (the shapes
where both strategies fail, three study seeds); FOLDER/paper/paired.csv, that of
chains_paper.yaml (the Lizard's and the Quadropod's healthy and level-1 sets);
FOLDER/explained/seeds/summary.csv, that of chains_explained.yaml (the Dog and rand23, three study
seeds); FOLDER/full/summary.csv, that of chains_full.yaml (the failing shapes at 100 iterations);
FOLDER/paper_full/paired.csv, that of chains_paper_full.yaml (the Lizard at 100 iterations);
beside them docs/morphology/summary.csv (which shapes fail with the paper's rule) and
docs/scenarios/seeds/spread.csv (the paper robots' learning noise). It prints Markdown: the
median edge lengths, then one row per target with its verdict.

A scenario's name says what it changes (the config files' names): `chained_*` learns with
`primitives.start: chained`, else from rest; `*_robot` plans with `rrt.turned_over: robot`, else
the pivot; `*_sNNNN` runs with study seed NNNN, else the study's own.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import pandas as pd

from . import evidence, morphology
from .findings import ALPHA, BARS, NO, NOT_SHOWN, YES, Evidence, _compared, _difference, claim_lines, judge

STUDY_SEED = 2015
GOOD = 50.0  # the target: at least MANY of the failing shapes reach this s-ratio
MANY = 5
EXPLAINED = ("dog", "rand23")  # every chain feasible, yet r (the Dog) or m (rand23) misses
FULL = "chained_full"  # chains_full.yaml's chained learner at all 100 PSO iterations


def variant(name: str) -> dict:
    """What a scenario's name says it changes: its learning's start, its turned-over test, its seed."""
    seed = re.search(r"_s(\d{4})$", name)
    return {"start": "chained" if name.startswith("chained") else "rest",
            "test": "robot" if re.search(r"_robot(_s\d{4})?$", name) else "pivot",
            "seed": int(seed.group(1)) if seed else STUDY_SEED}


def shapes_per_set(summary: pd.DataFrame) -> pd.DataFrame:
    """Each healthy robot's s-ratio per scenario and strategy (compare's summary.csv: a healthy
    robot is one set), as per-set rows whose strategy is `scenario:strategy`, with the random
    shapes pooled as robot `random` (morphology.pooled): pairs over them are paired by shape."""
    healthy = summary[summary.level == 0]
    if (healthy.sets != 1).any():
        raise ValueError("summary.csv: a healthy robot with more than one set")
    sets = pd.DataFrame({"robot": healthy.robot, "level": 0, "broken": "none",
                         "strategy": healthy.scenario + ":" + healthy.strategy,
                         # per-run success in %: the shapes are the units, so runs are not needed
                         "runs": 100, "successes": healthy.mean_sratio, "success": healthy.mean_sratio,
                         "speed": healthy.median_speed})
    return morphology.pooled(sets)


def failing(morphology_summary: pd.DataFrame) -> list[str]:
    """The random shapes where both r and m reach s-ratio 0 with the paper's rule (docs/morphology)."""
    table = morphology_summary[morphology_summary.robot.map(morphology.is_generated)]
    zero = table.groupby("robot").sratio.max() == 0
    return sorted(zero[zero].index)


def edges(summary: pd.DataFrame, groups: dict[str, list[str]]) -> pd.DataFrame:
    """Per scenario, strategy and group of robots: the median over the robots of their trees'
    median edge length from the start and from later nodes (module sizes), and what share of
    the first step the primitives keep once under way."""
    rows = []
    healthy = summary[summary.level == 0]
    for (scenario, strategy), sub in healthy.groupby(["scenario", "strategy"], sort=False):
        for group, robots in groups.items():
            mine = sub[sub.robot.isin(robots)]
            start, later = mine.edge_start.median(), mine.edge_later.median()
            rows.append({"scenario": scenario, "strategy": strategy, "robots": group, "n": len(mine),
                         "edge_start": start, "edge_later": later, "kept": later / start})
    return pd.DataFrame(rows)


def pair_row(sets: pd.DataFrame, x: str, y: str, robot: str, claim: str, bar: float = 0.0) -> dict:
    """x against y (`scenario:strategy`) on the same robot's sets, judged by findings' rule."""
    table = evidence.paired(sets[sets.robot == robot], pairs=[(x, y)])
    d = table[table.measure == "success"].iloc[0]
    verdict, why = judge(_compared(d), bar)
    units = "shapes" if robot == morphology.RANDOM else "sets"
    return {"claim": claim, "robots": robot, "ours": f"{x} - {y}: {_difference(d, 1, units)}",
            "verdict": verdict, "why": why}


def shape_rows(summary: pd.DataFrame, fails: list[str]) -> list[dict]:
    """Chained against rest over the random shapes, for r and m, with either turned-over test,
    and over the held-out shapes alone; the whole-robot test against the pivot's; and the
    failing shapes that chained learning lifts to GOOD."""
    sets = shapes_per_set(summary)
    shapes = sets[sets.robot != morphology.RANDOM]
    held_out = morphology.pooled(shapes[shapes.robot.map(lambda r: morphology.is_generated(r) and int(r[4:]) > 24)])
    rows = []
    for strategy in ("r", "m"):
        for test in ("pivot", "robot"):
            rest, chained = _named(summary, "rest", test, strategy), _named(summary, "chained", test, strategy)
            if rest and chained:
                x, y = f"{chained}:{strategy}", f"{rest}:{strategy}"
                rows.append(pair_row(sets, x, y, morphology.RANDOM, f"Chained beats rest over the random shapes ({test} test)."))
                if (held_out.robot == morphology.RANDOM).any():
                    rows.append(pair_row(held_out, x, y, morphology.RANDOM,
                                         "The same on the held-out shapes (rand25 on, drawn for this test)."))
        rest, robot = _named(summary, "rest", "pivot", strategy), _named(summary, "rest", "robot", strategy)
        if rest and robot:
            rows.append(pair_row(sets, f"{robot}:{strategy}", f"{rest}:{strategy}", morphology.RANDOM,
                                 "The whole-robot test raises the success (rest learning)."))
    for strategy in ("r", "m"):
        chained = _named(summary, "chained", "pivot", strategy)
        if chained:
            rows.append(lifted_row(summary, chained, strategy, fails))
    return rows


def lifted_row(summary: pd.DataFrame, scenario: str, strategy: str, fails: list[str]) -> dict:
    """The issue's target: at least MANY of the failing shapes reach GOOD with this scenario."""
    got = summary[(summary.scenario == scenario) & summary.robot.isin(fails) & (summary.strategy == strategy)]
    good = int((got.mean_sratio >= GOOD).sum())
    return {"claim": f"At least {MANY} of the {len(fails)} shapes where both fail reach {GOOD:g} % "
                     "(the issue's target).", "robots": ", ".join(fails),
            "ours": f"{scenario}:{strategy}: {good} of {len(got)} shapes"
                    f" ({', '.join(f'{r.robot} {r.mean_sratio:.0f}' for r in got.itertuples())})",
            "verdict": YES if good >= MANY else NO, "why": f"{good} {'>=' if good >= MANY else '<'} {MANY}"}


def robot_rows(paired: pd.DataFrame, robots=EXPLAINED, scenario="chained") -> list[dict]:
    """Chained (or FULL) against rest on the robots whose chains are all feasible and still fail
    ("The Dog and rand23, explained"): one robot, so Fisher's test over its runs decides."""
    learning = "Chained learning at 100 iterations" if scenario == FULL else "Chained learning"
    rows = []
    for robot in robots:
        for strategy in ("r", "m"):
            pair = f"{scenario}:{strategy} - rest:{strategy}"
            d = paired[(paired.robot == robot) & (paired.measure == "success") & (paired.pair == pair)]
            if len(d):
                verdict, why = judge(_compared(d.iloc[0]), 0.0)
                rows.append({"claim": f"{learning} lifts a robot whose chains are all feasible (pivot test).",
                             "robots": robot, "ours": f"{pair}: {_difference(d.iloc[0], 1)}",
                             "verdict": verdict, "why": why})
    return rows


def full_rows(summary: pd.DataFrame, fails: list[str]) -> list[dict]:
    """chains_full.yaml: the chained learner at all 100 iterations (FULL) on the failing shapes,
    against rest and against the same learner at the paper's budget (`chained`), paired by shape;
    and the issue's target again: is a miss at the paper's budget the budget's?"""
    sets = shapes_per_set(summary)
    rows = []
    for strategy in ("r", "m"):
        if not ((summary.scenario == FULL) & (summary.strategy == strategy)).any():
            continue
        for other, claim in (("rest", "Chained at 100 iterations beats rest on the failing shapes."),
                             ("chained", "100 iterations beat the paper's budget (chained learning, failing shapes).")):
            rows.append(pair_row(sets, f"{FULL}:{strategy}", f"{other}:{strategy}", morphology.RANDOM, claim))
        rows.append(lifted_row(summary, FULL, strategy, fails))
    return rows


def _named(summary: pd.DataFrame, start: str, test: str, strategy: str) -> str | None:
    """The first scenario of the study seed with this start and test that has `strategy`."""
    for name in dict.fromkeys(summary.scenario):
        v = variant(name)
        if (v["start"], v["test"], v["seed"]) == (start, test, STUDY_SEED) and \
                ((summary.scenario == name) & (summary.strategy == strategy)).any():
            return name
    return None


def seed_rows(seeds: pd.DataFrame, robot: str | None = None) -> list[dict]:
    """Per strategy: chained's gain over rest on the failing shapes (or one robot) with each study
    seed, against the spread of each rule's mean between the seeds (the learning's noise): the
    gain exceeds the noise when its smallest value over the seeds is above the larger spread."""
    healthy = seeds[seeds.level == 0].assign(**{k: seeds.scenario.map(lambda n, k=k: variant(n)[k])
                                                for k in ("start", "test", "seed")})
    means = healthy.groupby(["strategy", "start", "seed"]).mean_sratio.mean()
    what, rows = robot or "the failing shapes", []
    for strategy in ("r", "m"):
        if strategy not in means.index.get_level_values(0):
            continue
        rest, chained = means.loc[(strategy, "rest")], means.loc[(strategy, "chained")]
        gain = (chained - rest).dropna()
        noise = max(rest.max() - rest.min(), chained.max() - chained.min())
        verdict = YES if gain.min() > noise else NO if gain.max() < noise else NOT_SHOWN
        rows.append({"claim": f"The gain exceeds the spread between learning seeds ({what}).",
                     "robots": robot or f"{healthy.robot.nunique()} shapes",
                     "ours": f"{strategy}: gain " + ", ".join(f"{s} {g:+.1f}" for s, g in gain.items())
                             + f" points; spread rest {rest.max() - rest.min():.1f}, chained {chained.max() - chained.min():.1f}",
                     "verdict": verdict,
                     "why": f"smallest gain {gain.min():+.1f} against the larger spread {noise:.1f}"})
    return rows


def paper_rows(paired: pd.DataFrame, spread: pd.DataFrame) -> list[dict]:
    """The paper's robots, healthy and level 1: chained against rest for r, a and m (no loss
    beyond the learning's noise: the interval above minus the seeds scenario's spread of that
    strategy, the Lizard's, as the only one measured; judged on the interval alone, since the
    sign test tests a difference from 0, not from a margin), and the whole-robot test's effect."""
    success = paired[paired.measure == "success"]
    noise = spread[(spread.measure == "success") & ~spread.compared.str.contains(" - ")]
    noise = noise.set_index(["levels", "compared"]).spread
    rows = []
    for pair in sorted(p for p in set(success.pair) if p.split(" - ")[1].startswith("rest:")):
        x, y = pair.split(" - ")
        if x.split(":")[1] != y.split(":")[1]:
            continue  # only a strategy against itself
        strategy, (mine, theirs) = x.split(":")[1], (variant(x.split(":")[0]), variant(y.split(":")[0]))
        for d in success[success.pair == pair].itertuples():
            if mine["start"] == "chained" and mine["test"] == theirs["test"]:
                margin = float(noise.get((str(d.levels), strategy), 0.0))
                budget = "100 iterations" if x.split(":")[0] == FULL else "same budget"
                claim = f"Nothing lost on the paper's robots beyond the seeds' spread (chained, {budget})."
                if pd.isna(d.low):  # one set: Fisher's test over its runs can show a loss, never its absence
                    lost = d.p < ALPHA and d.difference < -margin
                    verdict = NO if lost else NOT_SHOWN
                    why = (f"one set: Fisher's p = {d.p:.3g}" + (f", a loss beyond {margin:.3g}" if lost else
                           "; its runs can show a loss, never its absence"))
                else:
                    verdict, why = judge(Evidence(d.difference, d.low, d.high), -margin)
            elif mine["test"] == "robot" and theirs["test"] == "pivot" and mine["start"] == theirs["start"]:
                verdict, why = judge(_compared(d), BARS["beats"].value)
                claim = "The whole-robot test raises the paper's robots' success (rest learning)."
            else:
                continue
            rows.append({"claim": claim, "robots": f"{d.robot} level {d.levels}",
                         "ours": f"{pair}: {_difference(d, 1)}", "verdict": verdict, "why": why})
    return rows


def markdown(folder: Path, morphology_summary: Path, seeds_spread: Path) -> str:
    summary = pd.read_csv(folder / "summary.csv")
    fails = failing(pd.read_csv(morphology_summary))
    generated = sorted(r for r in set(summary.robot) if morphology.is_generated(r))
    groups = {"random": generated, "failing": fails, "held out": [r for r in generated if int(r[4:]) > 24],
              "dog": ["dog"], "sbot": ["sbot"]}
    table = edges(summary, groups)
    full = pd.read_csv(folder / "full" / "summary.csv") if (folder / "full" / "summary.csv").exists() else None
    if full is not None:  # chains_full.yaml's own arm, on its robots
        table = pd.concat([table, edges(full[full.scenario == FULL], {"failing": fails, "dog": ["dog"]})])
    lines = ["| scenario | strategy | robots | n | edge from the start | from later nodes | kept |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in table.itertuples():
        lines.append(f"| {r.scenario} | {r.strategy} | {r.robots} | {r.n} | {r.edge_start:.2f} | {r.edge_later:.2f}"
                     f" | {r.kept:.0%} |")
    rows = shape_rows(summary, fails)
    if (folder / "paired.csv").exists():
        rows += robot_rows(pd.read_csv(folder / "paired.csv", dtype={"levels": str}))
    if full is not None:
        rows += full_rows(full, fails)
        rows += robot_rows(pd.read_csv(folder / "full" / "paired.csv", dtype={"levels": str}), ["dog"], FULL)
    if (folder / "seeds" / "summary.csv").exists():
        rows += seed_rows(pd.read_csv(folder / "seeds" / "summary.csv"))
    if (folder / "explained" / "seeds" / "summary.csv").exists():
        explained = pd.read_csv(folder / "explained" / "seeds" / "summary.csv")
        for robot in EXPLAINED:
            rows += seed_rows(explained[explained.robot == robot], robot)
    # paper_full/: its own arm alone, as its rest and chained arms are paper/'s (by key)
    papers = [(paper, arms) for paper, arms in (("paper", ""), ("paper_full", f"{FULL}:"))
              if (folder / paper / "paired.csv").exists()]
    spread = pd.read_csv(seeds_spread, dtype={"levels": str}) if papers else None
    for paper, arms in papers:
        paired = pd.read_csv(folder / paper / "paired.csv", dtype={"levels": str})
        rows += paper_rows(paired[paired.pair.str.startswith(arms)], spread)
    lines += ["", "| target | robots | ours (95 % interval) | verdict | why |", "| --- | --- | --- | --- | --- |"]
    lines += claim_lines(rows, ["robots", "ours", "verdict", "why"])
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m modexp.chains", description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path, help="the chains comparison (docs/scenarios/chains), seeds/, paper/, explained/seeds/ and full/ in it")
    p.add_argument("--morphology", type=Path, help="the morphology study's summary.csv (default: docs/morphology)")
    p.add_argument("--seeds-spread", type=Path, help="the seeds scenario's spread.csv (default: docs/scenarios/seeds)")
    args = p.parse_args(argv)
    docs = args.folder.resolve().parents[1]
    try:
        text = markdown(args.folder, args.morphology or docs / "morphology" / "summary.csv",
                        args.seeds_spread or docs / "scenarios" / "seeds" / "spread.csv")
    except (OSError, ValueError, KeyError, IndexError, AttributeError) as err:  # AttributeError: a column missing
        sys.exit(f"modexp.chains: {args.folder}: {err}")
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
