"""How close sharded, lockstep jobs run to bare mujoco.rollout, with each friction cone.

Measured side by side in one run, per robot and cone, in physics steps per second:
  bare       one mujoco.rollout call of 80 rollouts (a PSO iteration's batch) on precomputed controls
  pso        PSO iterations of a shard of failure sets in lockstep (the adapted stage's job)
  rrt        RRT-MP runs of a shard of failure sets, all trees in lockstep (the evaluate stage's job)
  rrt-1      the same runs one tree at a time (no lockstep: a batch of 4 per iteration)
and each one's ratio to bare, then the pyramidal cone's speed-up over the elliptic one.

  python benchmarks/shard_efficiency.py [--robots lizard quadropod] [--shard 10] [--runs 4] [--k-max 40]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from bare_rollout import bare_rollouts

from modexp import cpg, lockstep
from modexp.config import load, merge, robot_path
from modexp.failure import failure_sets, parse
from modexp.primitive import Learner, predefined_job, seed_for
from modexp.robot import load_robot
from modexp.rrt_mp import grow

ROOT = Path(__file__).resolve().parents[1]


def timed(fn, *args) -> tuple[object, float]:
    t0 = time.perf_counter()
    out = fn(*args)
    return out, time.perf_counter() - t0


def one_at_a_time(learner: Learner, jobs) -> list:
    return [lockstep.run(learner, [job])[0] for job in jobs]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", nargs="*", default=["lizard", "quadropod"])
    ap.add_argument("--shard", type=int, default=10, help="failure sets per shard (level-2 sets)")
    ap.add_argument("--iterations", type=int, default=10, help="PSO iterations measured")
    ap.add_argument("--runs", type=int, default=4, help="RRT-MP runs per failure set")
    ap.add_argument("--k-max", type=int, default=40, help="RRT-MP iterations at most")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    config = load(ROOT)
    config = merge(config, {"pso": {"iterations": args.iterations}, "rrt": {"runs": args.runs, "k_max": args.k_max}})
    print(f"shard of {args.shard} level-2 failure sets, {args.threads} threads; physics steps/s (ratio to bare)")
    for robot in args.robots:
        body = load_robot(robot_path(config, robot))
        rate = {}
        for cone in ("elliptic", "pyramidal"):
            learner = Learner.build(body, merge(config, {"physics": {"cone": cone}}), args.threads)
            sets = [parse(name, learner.m) for name in failure_sets(learner.m, [2], args.shard, config["seed"])]
            nstep = learner.nstep
            rate["bare", cone] = bare_rollouts(learner, {cone: learner.sim.model}, args.threads, args.repeats)[0][cone]
            swarms = [predefined_job(learner, f, seed_for(config["seed"], robot, f.name, "adapted")) for f in sets]
            results, wall = timed(lockstep.run, learner, swarms)
            rate["pso", cone] = sum(r["simulations"] for r in results) * nstep / wall
            primitives = cpg.random(np.random.default_rng(1), 4, *learner.bounds())
            trees = [grow(learner, primitives, f, np.random.default_rng(run)) for f in sets for run in range(args.runs)]
            results, wall = timed(lockstep.run, learner, trees)
            rate["rrt", cone] = sum(r.simulations for r in results) * nstep / wall
            trees = [grow(learner, primitives, f, np.random.default_rng(run)) for f in sets for run in range(args.runs)]
            alone, wall = timed(one_at_a_time, learner, trees)
            rate["rrt-1", cone] = sum(r.simulations for r in alone) * nstep / wall
            assert [r.plan_nodes for r in alone] == [r.plan_nodes for r in results]  # lockstep changes no plan
            learner.sim.close()
        for cone in ("elliptic", "pyramidal"):
            print(f"{robot:10s} {cone:9s} " + "  ".join(
                f"{name} {rate[name, cone]:8,.0f} ({rate[name, cone] / rate['bare', cone]:.2f})"
                for name in ("bare", "pso", "rrt", "rrt-1")))
        print(f"{robot:10s} pyramidal / elliptic: " + "  ".join(
            f"{name} {rate[name, 'pyramidal'] / rate[name, 'elliptic']:.2f}" for name in ("bare", "pso", "rrt", "rrt-1")))


if __name__ == "__main__":
    main()
