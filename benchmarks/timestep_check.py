"""Is the physics timestep fine enough? The healthy robots' predefined primitives, simulated at
dt and at dt/2 from the start: how far apart their end points land (module sizes; the README's
criterion is 0.25), and each primitive's D - d at dt.

  python benchmarks/timestep_check.py [--results results] [--config quick.yaml]
"""

from __future__ import annotations

import argparse
import copy
import json
from pathlib import Path

import numpy as np

from modexp.config import load, robot_path
from modexp.failure import Failure
from modexp.primitive import Learner, parameters
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", default="results")
    ap.add_argument("--config", nargs="*", default=[], help="overlays of config/config.yaml")
    ap.add_argument("--robots", nargs="*", default=["lizard", "quadropod"])
    args = ap.parse_args()
    config = load(ROOT, *args.config)
    for robot in args.robots:
        primitives = json.loads((Path(args.results) / f"primitives/{robot}/predefined.json").read_text())
        x = parameters(primitives)
        ends = []
        for dt in (config["physics"]["timestep"], config["physics"]["timestep"] / 2):
            c = copy.deepcopy(config)
            c["physics"]["timestep"] = dt
            learner = Learner.build(load_robot(robot_path(c, robot)), c)
            out = learner.simulate(x, Failure())
            ends.append(out.pivot[:, -1, :2] / learner.size)
            learner.sim.close()
        gap = np.linalg.norm(ends[0] - ends[1], axis=1)
        for p, g in zip(primitives["primitives"], gap):
            print(f"{robot:10s} {p['name']:8s} D-d at dt {p['cost']:6.2f}  end points dt vs dt/2: {g:.3f} module sizes")
        print(f"{robot:10s} max {gap.max():.3f} (criterion 0.25)")


if __name__ == "__main__":
    main()
