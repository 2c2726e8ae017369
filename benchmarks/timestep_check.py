"""Is the physics timestep fine enough? The healthy robots' predefined primitives, simulated at
dt, dt/2 and dt/4 from the start: how far apart their end points land (module sizes; the
criterion of docs/physics.md is 0.25), and each primitive's D - d at dt.

Two more columns tell discretisation error from chaos. A first-order integrator's error halves
with the step, so dt/2 vs dt/4 should be about half of dt vs dt/2 where dt is what moves the end
point. The floor is how far the end point moves at dt when the start is shifted by 1 micrometre:
a gait whose contacts amplify that much (a foot that lands or slips one step earlier) moves as
far with any timestep, and no dt makes it agree better than its floor.

  python benchmarks/timestep_check.py [--results results] [--config config/quick.yaml]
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
    ap.add_argument("--config", nargs="*", default=[], help="overlays of config/config.yaml (paths as for Snakemake)")
    ap.add_argument("--robots", nargs="*", default=["lizard", "quadropod"])
    args = ap.parse_args()
    config = load(ROOT, *args.config)
    for robot in args.robots:
        primitives = json.loads((Path(args.results) / f"primitives/{robot}/predefined.json").read_text())
        x = parameters(primitives)
        ends = []
        for share in (1, 2, 4):
            c = copy.deepcopy(config)
            c["physics"]["timestep"] = config["physics"]["timestep"] / share
            learner = Learner.build(load_robot(robot_path(c, robot)), c)
            ends.append(learner.simulate(x, Failure()).pivot[:, -1, :2] / learner.size)
            if share == 1:
                shifted = learner.start.copy()
                shifted[1] += 1e-6  # the pivot's x, m
                floor = np.linalg.norm(learner.simulate(x, Failure(), shifted).pivot[:, -1, :2] / learner.size
                                       - ends[0], axis=1)
            learner.sim.close()
        gap = np.linalg.norm(ends[0] - ends[1], axis=1)
        finer = np.linalg.norm(ends[1] - ends[2], axis=1)
        for p, g, f, c in zip(primitives["primitives"], gap, finer, floor):
            print(f"{robot:10s} {p['name']:8s} D-d at dt {p['cost']:6.2f}  end points dt vs dt/2: {g:.3f}"
                  f"  dt/2 vs dt/4: {f:.3f}  floor (start + 1 um): {c:.3f} module sizes")
        print(f"{robot:10s} max dt vs dt/2 {gap.max():.3f} (criterion 0.25)")


if __name__ == "__main__":
    main()
