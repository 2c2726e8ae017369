"""The failure-recovery evaluation (paper Sec. V-A): RRT-MP runs per robot, strategy and failure set.

Strategy r plans with the healthy robot's predefined primitives on the broken robot, a with
the predefined primitives re-optimised with the failure, m with the task-based primitives
learned with the failure; the Snakemake rule picks the primitives file, this module runs.
"""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd

from . import failure as failures
from .failure import Failure
from .primitive import Learner, parameters, predefined_costs, seed_for
from .rrt_mp import plan

log = logging.getLogger("modexp")
STRATEGIES = ("r", "a", "m")
TRIAL_COLUMNS = ["robot", "strategy", "broken", "level", "run", "seed", "success", "iterations", "tree_size",
                 "plan_length", "distance", "simulations", "cache_hits"]


def execute(learner: Learner, primitives_json: dict, failure: Failure) -> list[dict]:
    """Each primitive once from the start on the (broken) robot: its speed and trajectory.

    Speed is the pivot's planar displacement over tau in module sizes, comparable across
    strategies (Fig. 9); predefined primitives also get D - d towards their own direction.
    """
    x = parameters(primitives_json, learner.m)
    outcome = learner.simulate(x, failure)
    names = [p["name"] for p in primitives_json["primitives"]]
    if primitives_json["kind"] == "taskbased":
        costs = np.full(len(names), np.nan)
    else:
        costs = predefined_costs(learner, names, outcome)
    return learner.describe(names, x, outcome, costs)


def evaluate(learner: Learner, primitives_json: dict, failure: Failure, robot: str, strategy: str):
    """rrt.runs seeded RRT-MP runs; returns the trial rows, the plans and run 0's tree."""
    settings = learner.settings
    primitives = parameters(primitives_json, learner.m)
    names = [p["name"] for p in primitives_json["primitives"]]
    rows, plans, tree = [], [], None
    for run in range(settings["rrt"]["runs"]):
        seed = seed_for(settings["seed"], robot, failure.name, strategy, run)
        result = plan(learner, primitives, failure, np.random.default_rng(seed))
        steps = result.plan(names)
        rows.append({
            "robot": robot, "strategy": strategy, "broken": failure.name, "level": failures.level(failure.name),
            "run": run, "seed": int(seed.generate_state(1)[0]), "success": result.success,
            "iterations": result.iterations, "tree_size": len(result.tree.states), "plan_length": len(steps),
            "distance": result.distance, "simulations": result.simulations, "cache_hits": result.cache_hits,
        })
        log.info("run %d: %s in %d iterations, planning time %.2f s", run,
                 "reached the goal" if result.success else "missed", result.iterations, result.wall_time)
        plans.append({"run": run, "success": result.success, "steps": steps})
        if run == 0:
            tree = dict(result.tree.to_json(), plan=result.plan_nodes, success=result.success)
    return pd.DataFrame(rows, columns=TRIAL_COLUMNS), plans, tree
