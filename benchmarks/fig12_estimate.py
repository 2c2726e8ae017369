"""The realitygap stage's time on `threads` cores, from a measured rollout rate and its rollout count.

Measures the CPU seconds of one PSO iteration's batch of rollouts of reality.tau on the nominal
model (process time, so a busy machine does not inflate it), and counts the stage's rollouts from
the config: nominal_seeds PSO runs in the nominal and in the randomised simulation, the ranking of
their personal bests, and per physical robot the simulation's bests measured and the three runs
of reality.trials each.
The estimate assumes the rollout threads scale, so it is a lower bound on a busy machine.

  PYTHONPATH=src python benchmarks/fig12_estimate.py
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from modexp import realitygap
from modexp.config import load, robot_path
from modexp.primitive import Learner
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]


def stage_rollouts(settings: dict) -> int:
    reality, particles = settings["reality"], settings["pso"]["particles"]
    swarms = reality["nominal_seeds"] * particles  # rollouts per simulation iteration, each simulation
    simulation = 2 * swarms * reality["nominal_iterations"] + swarms * (1 + reality["ensemble"])
    physical = reality["seeds"] * (2 + len(realitygap.RUNS) * reality["trials"])
    return simulation + physical


def main() -> None:
    settings = load(ROOT)
    local = realitygap.reality_settings(settings)
    learner = Learner.build(load_robot(robot_path(settings, settings["reality"]["robot"])), local)
    x = np.random.default_rng(0).uniform(*learner.bounds(), size=(settings["pso"]["particles"], 4 * learner.m))
    robot = realitygap.TravelledDistance(learner)
    robot.distance(x)  # warm-up
    start = time.process_time()
    robot.distance(x)
    each = (time.process_time() - start) / len(x)
    learner.sim.close()
    count, cores = stage_rollouts(settings), settings["threads"]
    print(f"{each:.4f} CPU s per rollout of {local['cpg']['tau']} s; {count} rollouts; "
          f"{count * each / cores / 60:.1f} min on {cores} cores")


if __name__ == "__main__":
    main()
