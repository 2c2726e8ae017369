"""Calibrate the scene and planner: a strategy's s-ratios on chosen failure sets for a variant.

The scene's free constants (goal, wall, q_rand bounds, goal_bias, p_random) are calibrated on
the paper's baseline findings only (docs/REPRODUCTION.md, "Scene calibration"): healthy robots
with strategy r reach the goal in (nearly) every run, and with strategy a "almost all" of the
Lizard's level-1 sets reach s-ratio 100 %. This runs exactly the evaluate stage for those cases
with already learned primitives (results/primitives/{robot}/predefined.json for r,
adapted/{broken}.json for a, taskbased/{broken}.json for m) and a config variant given as JSON,
so a variant takes minutes instead of a relearning. The wall is out of the primitives' reach
during learning, so moving it or the goal leaves the learned primitives as they are.

    .venv/bin/python scripts/calibrate_scene.py lizard quadropod --seed 11 --runs 100
    .venv/bin/python scripts/calibrate_scene.py lizard --strategy a --levels 1 \\
        --primitives /path/to/results/primitives --set '{"scene": {"goal": {"x": 14, "y": 0}}}'

--seed other than the study's estimates the per-run success rate on fresh runs, not just on
the 20 the study will draw. A variant may change only the planner (rrt, scene, seed): anything
else would need the primitives learned anew, which is the workflow's job. --configfile must name
the overlays the primitives were learned with (e.g. config/quick.yaml; config/smoke.yaml learns other ones).
Each run goes on past K_max up to rrt.k_extended, so a variant also shows the s-ratio it would
have at twice the budget.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from joblib import Parallel, delayed
from snakemake.exceptions import WorkflowError

from modexp import failure as failures
from modexp.config import KIND, ConfigError, load, primitives_path, robot_path
from modexp.evaluation import STRATEGIES, evaluate
from modexp.io import InputError, read_json
from modexp.primitive import Learner
from modexp.robot import load_robot
from modexp.rrt_mp import blocked, k_extended

ROOT = Path(__file__).resolve().parents[1]
PLANNER = ("rrt", "scene", "seed")  # what a variant may change without relearning the primitives

def read_primitives(folder: Path, robot: str, strategy: str, broken: str) -> dict:
    path = Path(primitives_path(folder, robot, strategy, broken))
    made = read_json(path, "primitives")
    wanted = "none" if strategy == "r" else broken
    if made.get("robot") != robot or made.get("kind") != KIND[strategy] or made.get("failure") != wanted:
        raise ConfigError(f"{path}: holds no {KIND[strategy]} primitives of {robot} for failure set {wanted}")
    return made


def runs(config: dict, robot: str, strategy: str, sets: list[tuple], threads: int):
    """The evaluate stage's trial tables of each (failure, primitives) set, and the mean
    planning time of a run (s)."""
    learner = Learner.build(load_robot(robot_path(config, robot)), config, threads)
    try:
        t0 = time.perf_counter()
        results = evaluate(learner, robot, strategy, sets)
        seconds = (time.perf_counter() - t0) / sum(len(t) for t, _, _ in results)
        start = learner.start_pivot()[:2]
        through = sum(blocked([start] + [step["pivot"] for step in p["steps"]], config["scene"]["obstacles"])
                      for _, plans, _ in results for p in plans if p["success"])
        return [t for t, _, _ in results], seconds, through
    finally:
        learner.sim.close()


def report(robot: str, tables, seconds: float, rrt: dict) -> str:
    """One line per robot, and one per failure set when there are several."""
    k_max, k_ext = rrt["k_max"], k_extended(rrt)
    lines = []
    for t in tables:
        reached = t.reached_at.dropna()
        lines.append(f"  {t.broken.iloc[0]:10s} s-ratio {100 * t.success.mean():5.1f} %"
                     f" ({t.success.sum()}/{len(t)}), at k = {k_ext}: {100 * len(reached) / len(t):5.1f} %,"
                     f" median iterations to the goal {reached.median() if len(reached) else float('nan'):.0f}")
    total = sum(t.success.sum() for t in tables)
    count = sum(len(t) for t in tables)
    full = sum(bool(t.success.all()) for t in tables)
    missed = [round(d, 2) for t in tables for d in t.loc[~t.success, "distance"]]
    head = (f"{robot:10s} {total}/{count} reached by K_max = {k_max}; sets at s-ratio 100 %: {full}/{len(tables)};"
            f"  iterations {sum(t.iterations.sum() for t in tables) / count:.1f}  planning {seconds:.2f} s/run"
            f"  missed by {missed[:12]}{' ...' if len(missed) > 12 else ''}")
    return "\n".join([head] + (lines if len(tables) > 1 else []))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("robots", nargs="+")
    p.add_argument("--configfile", action="append", default=[],
                   help="overlay of config/config.yaml, relative to the working directory as for Snakemake, e.g. config/quick.yaml")
    p.add_argument("--set", default="{}", help="config variant as JSON, merged last")
    p.add_argument("--seed", type=int, help="study seed (default: the config's)")
    p.add_argument("--runs", type=int, help="planner runs per robot and set (default: rrt.runs)")
    p.add_argument("--strategy", choices=STRATEGIES, default="r", help="r (default), a or m")
    p.add_argument("--sets", nargs="+", default=[], help="failure sets, e.g. none 3 2-6 (default: none)")
    p.add_argument("--levels", nargs="+", type=int, default=[], help="every failure set of these levels")
    p.add_argument("--threads", type=int, default=2, help="rollout threads in all (default 2)")
    p.add_argument("--primitives", default="results/primitives",
                   help="folder of the learned {robot}/predefined.json, adapted/ and taskbased/ (relative to the working directory)")
    args = p.parse_args(argv)
    try:
        variant = json.loads(args.set)
        if not isinstance(variant, dict):
            raise ConfigError("--set must be a JSON object of config sections")
        other = sorted(set(variant) - set(PLANNER))
        if other:
            raise ConfigError(f"--set changes {other}; a variant may change only {list(PLANNER)} (the rest needs relearning)")
        if args.seed is not None:
            variant["seed"] = args.seed
        if args.runs is not None:
            variant["rrt"] = dict(variant.get("rrt") or {}, runs=args.runs)
        config = load(ROOT, *args.configfile, variant)
        folder = Path(args.primitives)
        jobs = {}
        for robot in args.robots:
            m = len(load_robot(robot_path(config, robot)).modules)
            names = list(args.sets) + failures.failure_sets(m, args.levels) if args.sets or args.levels else ["none"]
            sets = [failures.parse(name, m) for name in dict.fromkeys(names)]
            jobs[robot] = [(f, read_primitives(folder, robot, args.strategy, f.name)) for f in sets]
    except (json.JSONDecodeError, ConfigError, InputError, WorkflowError, OSError, TypeError, ValueError) as err:
        sys.exit("calibrate_scene: " + " ".join(str(err).splitlines()[:2]))
    threads = max(1, args.threads // len(jobs))
    results = Parallel(n_jobs=len(jobs))(delayed(runs)(config, robot, args.strategy, sets, threads)
                                         for robot, sets in jobs.items())
    print(f"variant {json.dumps(variant)}, strategy {args.strategy}")
    scene = config["scene"]
    line = [(scene["start"]["x"], scene["start"]["y"]), (scene["goal"]["x"], scene["goal"]["y"])]
    print(f"the straight line from start to goal {'crosses' if blocked(line, scene['obstacles']) else 'misses'} the wall")
    for robot, (tables, seconds, through) in zip(jobs, results):
        print(report(robot, tables, seconds, config["rrt"]))
        print(f"  plans to the goal whose step ends, joined by straight lines, cross the wall: {through}"
              f" of {sum(t.success.sum() for t in tables)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
