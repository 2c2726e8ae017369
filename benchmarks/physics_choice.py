"""Which friction cone? Each choice side by side in one run, on the healthy robots:

  speed     bare mujoco.rollout physics steps/s (batch 80, random CPG settings, interleaved)
            and the ratio to the elliptic cone
  learned   the predefined primitives learned with the paper's PSO under that cone (the study's
            seed): D - d of each and their end points
  shift     the other cone's learned primitives replayed under this one: how far their end
            points move (module sizes), the physics difference without the search's
  s-ratio   strategy r on the healthy robot, rrt.runs RRT-MP runs with this cone's primitives

  python benchmarks/physics_choice.py [--robots lizard quadropod] [--config config/quick.yaml]
      [--set '{"pso": {"iterations": 10}}']   # a quicker, rougher look
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from bare_rollout import bare_rollouts

from modexp.config import load, merge, robot_path
from modexp.evaluation import evaluate
from modexp.failure import Failure
from modexp.primitive import Learner, learn_predefined, parameters, seed_for
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]
CONES = ("elliptic", "pyramidal")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", nargs="*", default=["lizard", "quadropod"])
    ap.add_argument("--config", nargs="*", default=[], help="overlays of config/config.yaml (paths as for Snakemake)")
    ap.add_argument("--set", default="{}", help="JSON merged into the config, e.g. a shorter PSO")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    config = merge(load(ROOT, *args.config), json.loads(args.set))
    healthy = Failure()
    for robot in args.robots:
        body = load_robot(robot_path(config, robot))
        learners = {cone: Learner.build(body, merge(config, {"physics": {"cone": cone}}), args.threads)
                    for cone in CONES}
        rate, _ = bare_rollouts(learners['elliptic'], {cone: lr.sim.model for cone, lr in learners.items()},
                                args.threads, args.repeats)
        learned, trials = {}, {}
        for cone, learner in learners.items():
            learned[cone] = learn_predefined(learner, healthy, seed_for(config["seed"], robot, healthy.name, "predefined"))
            trials[cone] = evaluate(learner, robot, "r", [(healthy, learned[cone])])[0][0]
        print(f"\n{robot}: PSO {config['pso']['particles']} x {config['pso']['iterations']}, "
              f"{config['rrt']['runs']} RRT-MP runs, {args.threads} threads")
        for cone, learner in learners.items():
            other = CONES[1 - CONES.index(cone)]
            replayed = learner.simulate(parameters(learned[other]), healthy).pivot[:, -1, :2] / learner.size
            ends = np.array([[p["end_pose"]["x"], p["end_pose"]["y"]] for p in learned[other]["primitives"]])
            shift = np.linalg.norm(replayed - ends, axis=1)
            print(f"  {cone:9s} speed {rate[cone]:8,.0f} steps/s ({rate[cone] / rate['elliptic']:.2f} x elliptic)"
                  f"  s-ratio r {100 * trials[cone].success.mean():3.0f} %")
            for p in learned[cone]["primitives"]:
                print(f"    {p['name']:8s} D-d {p['cost']:6.2f}  end ({p['end_pose']['x']:6.2f}, {p['end_pose']['y']:6.2f})")
            print(f"    {other}'s primitives replayed under {cone}: end points move "
                  + " ".join(f"{s:.2f}" for s in shift) + " module sizes")
        for learner in learners.values():
            learner.sim.close()


if __name__ == "__main__":
    main()
