"""Calibrate the scene and planner: the healthy robots' s-ratio with strategy r for a variant.

The study's calibration target (issue 4, the paper's Fig. 10 at zero failures) is that the
healthy Lizard and Quadropod reach the goal in 20 of 20 runs with their predefined primitives.
This runs exactly the evaluate stage for that case, with already learned primitives
(results/primitives/{robot}/predefined.json by default) and a config variant given as JSON, so a
variant takes a minute instead of a relearning. The wall is out of the primitives' reach during
learning, so moving it or the goal leaves the learned primitives as they are.

    .venv/bin/python scripts/calibrate_scene.py lizard quadropod \\
        --set '{"scene": {"obstacles": [{"x": 10, "y": 0, "length": 1, "width": 6, "height": 2}]}}' \\
        --seed 11 --runs 100

--seed other than the study's estimates the per-run success rate on fresh runs, not just on
the 20 the study will draw. A variant may change only the planner (rrt, scene, seed): anything
else would need the primitives learned anew, which is the workflow's job. --configfile must name
the overlays the primitives were learned with (e.g. config/quick.yaml; config/smoke.yaml learns other ones).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from joblib import Parallel, delayed
from snakemake.exceptions import WorkflowError

from modexp.config import ConfigError, load, robot_path
from modexp.evaluation import evaluate
from modexp.failure import Failure
from modexp.io import InputError, read_json
from modexp.primitive import Learner
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]
PLANNER = ("rrt", "scene", "seed")  # what a variant may change without relearning the primitives


def healthy_runs(config: dict, robot: str, primitives: dict):
    """The evaluate stage's trial table for the healthy robot with strategy r, and the mean
    planning time of a run (s)."""
    learner = Learner.build(load_robot(robot_path(config, robot)), config)
    try:
        t0 = time.perf_counter()
        trials = evaluate(learner, robot, "r", [(Failure(), primitives)])[0][0]
        return trials, (time.perf_counter() - t0) / len(trials)
    finally:
        learner.sim.close()


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("robots", nargs="+")
    p.add_argument("--configfile", action="append", default=[],
                   help="overlay of config/config.yaml, relative to the working directory as for Snakemake, e.g. config/quick.yaml")
    p.add_argument("--set", default="{}", help="config variant as JSON, merged last")
    p.add_argument("--seed", type=int, help="study seed (default: the config's)")
    p.add_argument("--runs", type=int, help="planner runs per robot (default: rrt.runs)")
    p.add_argument("--primitives", default="results/primitives", help="folder of {robot}/predefined.json")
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
        primitives = {robot: read_json(ROOT / args.primitives / robot / "predefined.json", "primitives")
                      for robot in args.robots}
        for robot, made in primitives.items():
            if made.get("robot") != robot or made.get("kind") != "predefined" or made.get("failure") != "none":
                raise ConfigError(f"{robot}: {args.primitives}/{robot}/predefined.json holds no healthy predefined primitives of {robot}")
    except (json.JSONDecodeError, ConfigError, InputError, WorkflowError, OSError, TypeError) as err:
        sys.exit("calibrate_scene: " + " ".join(str(err).splitlines()[:2]))
    tables = Parallel(n_jobs=len(primitives))(delayed(healthy_runs)(config, r, p) for r, p in primitives.items())
    print(f"variant {json.dumps(variant)}")
    for robot, (t, seconds) in zip(primitives, tables):
        missed = t.loc[~t.success, "distance"].round(2).tolist()
        print(f"{robot:10s} {t.success.sum()}/{len(t)} reached  iterations {t.iterations.mean():.1f}"
              f"  planning {seconds:.2f} s/run  missed by {missed}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
