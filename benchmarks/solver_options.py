"""Which MuJoCo solver options make the study's physics cheaper? Each variant side by side in one
run: bare mujoco.rollout physics steps/s of the same 80 random CPG settings (interleaved rounds,
median), the ratio to the elliptic cone (the model's cone before it became a config value), and
how far the variant moves the end points against it (median and 90th percentile, module sizes).

  python benchmarks/solver_options.py [--robots quadropod lizard] [--threads 2] [--repeats 3]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco
import numpy as np
from bare_rollout import bare_rollouts

from modexp.config import load, merge, robot_path
from modexp.model import build_mjcf
from modexp.primitive import Learner
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = {  # MJCF <option> attributes on top of the config's physics
    "elliptic": {"cone": "elliptic"},
    "pyramidal": {"cone": "pyramidal"},
    "pyramidal, tolerance 1e-6": {"cone": "pyramidal", "tolerance": 1e-6},
    "pyramidal, CG solver": {"cone": "pyramidal", "solver": "CG"},
    "pyramidal, 20 iterations": {"cone": "pyramidal", "iterations": 20, "ls_iterations": 10},
    "pyramidal, no warm start": {"cone": "pyramidal", "flag": {"warmstart": "disable"}},
    "pyramidal, Euler": {"cone": "pyramidal", "integrator": "Euler"},
}


def variant_model(robot, config: dict, options: dict) -> mujoco.MjModel:
    root = build_mjcf(robot, config)
    for key, value in options.items():
        if key == "flag":
            root.option.flag.set_attributes(**value)
        else:
            setattr(root.option, key, value)
    return mujoco.MjModel.from_xml_string(root.to_xml_string())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", nargs="*", default=["quadropod", "lizard"])
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    config = merge(load(ROOT), {"physics": {"cone": "elliptic"}})
    for name in args.robots:
        robot = load_robot(robot_path(config, name))
        learner = Learner.build(robot, config)
        models = {label: variant_model(robot, config, options) for label, options in VARIANTS.items()}
        rate, ends = bare_rollouts(learner, models, args.threads, args.repeats)
        for label in models:
            gap = np.linalg.norm(ends[label][:, 1:3] - ends["elliptic"][:, 1:3], axis=1) / learner.size
            print(f"{name:10s} {label:26s} {rate[label]:8,.0f} steps/s"
                  f"  x{rate[label] / rate['elliptic']:.2f}  end points moved: median {np.median(gap):.3f},"
                  f" 90 % {np.quantile(gap, 0.9):.3f}")
        learner.sim.close()


if __name__ == "__main__":
    main()
