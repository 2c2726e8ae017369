"""The failure-recovery evaluation (paper Sec. V-A): RRT-MP runs per robot, strategy and failure set.

Strategy r plans with the healthy robot's predefined primitives on the broken robot, a with
the predefined primitives re-optimised with the failure, m with the task-based primitives
learned with the failure; the Snakemake rule picks the primitives file, this module runs.
"""

from __future__ import annotations

import logging
import time

import numpy as np
import pandas as pd

from . import failure as failures
from . import lockstep
from .failure import Failure
from .primitive import Learner, parameters, predefined_costs, seed_for
from .rrt_mp import grow

log = logging.getLogger("modexp")
STRATEGIES = ("r", "a", "m")
# success and what follows are the run at K_max (the paper's); reached_at and
# extension_simulations come from the same run continued up to rrt.k_extended. idle_iterations:
# the iterations up to K_max (or the goal) that added nothing to the tree; closest: the tree's
# closest approach to the goal, module sizes (along its edges with rrt.goal_on_path; below
# d_goal iff success)
TRIAL_COLUMNS = ["robot", "strategy", "broken", "level", "run", "seed", "success", "iterations", "tree_size",
                 "plan_length", "distance", "simulations", "cache_hits", "idle_iterations", "closest",
                 "reached_at", "extension_simulations"]
AT_K_MAX = TRIAL_COLUMNS[:TRIAL_COLUMNS.index("reached_at")]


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


def run_seed(settings: dict, robot: str, broken: str, strategy: str, *run) -> np.random.SeedSequence:
    """The seed of an RRT-MP run of a robot, failure set and strategy: rrt.seed draws other runs
    from the same primitives (fresh seeds for a calibration); null, the study seed."""
    seed = settings["seed"] if settings["rrt"].get("seed") is None else settings["rrt"]["seed"]
    return seed_for(seed, robot, broken, strategy, *run)


def evaluate(learner: Learner, robot: str, strategy: str, sets) -> list[tuple]:
    """rrt.runs seeded RRT-MP runs on each (failure, primitives JSON) of `sets`, all trees
    grown in lockstep; per set, the trial rows, the plans and run 0's tree."""
    settings = learner.settings
    runs = range(settings["rrt"]["runs"])
    jobs, seeds = [], []
    for failure, primitives_json in sets:
        primitives = parameters(primitives_json, learner.m)
        for run in runs:
            seeds.append(run_seed(settings, robot, failure.name, strategy, run))
            jobs.append(grow(learner, primitives, failure, np.random.default_rng(seeds[-1])))
    t0 = time.perf_counter()
    results = iter(zip(lockstep.run(learner, jobs), seeds))
    log.info("%d RRT-MP runs of %d failure sets in lockstep: planning time %.2f s", len(jobs), len(sets),
             time.perf_counter() - t0)
    out = []
    for failure, primitives_json in sets:
        names = [p["name"] for p in primitives_json["primitives"]]
        rows, plans, tree = [], [], None
        for run in runs:
            result, seed = next(results)
            steps = result.plan(names)
            rows.append({
                "robot": robot, "strategy": strategy, "broken": failure.name, "level": failures.level(failure.name),
                "run": run, "seed": int(seed.generate_state(1)[0]), "success": result.success,
                "iterations": result.iterations, "tree_size": len(result.tree.states), "plan_length": len(steps),
                "distance": result.distance, "simulations": result.simulations, "cache_hits": result.cache_hits,
                "idle_iterations": result.idle_iterations, "closest": result.closest,
                "reached_at": result.reached_at, "extension_simulations": result.extension_simulations,
            })
            log.info("%s run %d: %s in %d iterations%s", failure.name, run,
                     "reached the goal" if result.success else "missed", result.iterations,
                     "" if result.success else f", reached at {result.reached_at} past K_max"
                     if result.reached_at is not None else ", not reached by k_extended")
            plans.append({"run": run, "success": result.success, "steps": steps})
            if run == 0:
                tree = dict(result.tree.to_json(), plan=result.plan_nodes, success=result.success)
        table = pd.DataFrame(rows, columns=TRIAL_COLUMNS).astype({"reached_at": "Int64"})  # empty: not reached
        out.append((table, plans, tree))
    return out
