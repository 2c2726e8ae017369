"""How much a PSO iteration through modexp costs over a bare mujoco.rollout call.

Measured side by side in one run, on the same model, batch size and threads:
  (a) one PSO iteration of the predefined stage (controls, rollout, feasibility, D - d, tell)
  (b) one bare mujoco.rollout call on precomputed controls
prints their physics steps per second and the ratio (a)/(b) (target >= 0.95), then the
simulations per second of a short predefined PSO job.

  python benchmarks/rollout_overhead.py [--robot lizard] [--threads 2] [--repeats 5]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from mujoco import rollout

from modexp.config import load, robot_path
from modexp.failure import Failure
from modexp.primitive import Learner, learn_predefined, predefined_costs, seed_for
from modexp.pso import PSO
from modexp.robot import load_robot
from modexp.simulation import CONTROL

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="lizard")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--config", nargs="*", default=[], help="overlays of config/config.yaml (paths as for Snakemake), e.g. config/quick.yaml")
    args = ap.parse_args()
    config = load(ROOT, *args.config)
    learner = Learner.build(load_robot(robot_path(config, args.robot)), config, args.threads)
    names = config["primitives"]["predefined"]
    n = config["pso"]["particles"]
    lo, hi = learner.bounds()
    rng = np.random.default_rng(0)
    swarms = [PSO(lo, hi, config["pso"], rng) for _ in names]
    directions = np.repeat(names, n)
    batch, nstep = n * len(names), learner.nstep
    failure = Failure()

    start = [s.x.copy() for s in swarms]

    def modexp_iteration():
        for s, x0 in zip(swarms, start):  # the same particles each time, as the bare call
            s.x = x0.copy()
        x = np.concatenate([s.ask() for s in swarms])
        f = predefined_costs(learner, directions, learner.simulate(x, failure))
        for k, s in enumerate(swarms):
            s.tell(-f[k * n:(k + 1) * n])

    x = np.concatenate(start)
    controls = np.concatenate([learner.controls(x), np.zeros((batch, nstep, learner.sim.model.neq))], axis=2)
    states = np.repeat(learner.start[None], batch, axis=0)
    datas = learner.sim.datas
    model = learner.sim.model
    with rollout.Rollout(nthread=args.threads if args.threads > 1 else 0) as pool:
        def bare():
            pool.rollout(model, datas, states, controls, control_spec=CONTROL)

        timings = {"modexp": [], "bare": []}
        modexp_iteration(), bare()  # warm up both
        for _ in range(args.repeats):  # interleaved, so drift hits both alike
            for name, fn in (("modexp", modexp_iteration), ("bare", bare)):
                t0 = time.perf_counter()
                fn()
                timings[name].append(time.perf_counter() - t0)
    rate = {k: batch * nstep / np.median(v) for k, v in timings.items()}
    print(f"robot {args.robot}, batch {batch}, {nstep} steps, {args.threads} threads, median of {args.repeats}")
    print(f"(a) PSO iteration through modexp: {rate['modexp']:,.0f} physics steps/s")
    print(f"(b) bare mujoco.rollout:          {rate['bare']:,.0f} physics steps/s")
    print(f"ratio (a)/(b): {rate['modexp'] / rate['bare']:.3f}  (target >= 0.95)")
    job = dict(config, pso=dict(config["pso"], iterations=5))
    learner.settings = job
    t0 = time.perf_counter()
    result = learn_predefined(learner, failure, seed_for(0, "bench"))
    wall = time.perf_counter() - t0
    print(f"predefined PSO job (5 iterations): {result['simulations'] / wall:,.1f} simulations/s "
          f"({result['simulations']} simulations in {wall:.1f} s)")
    learner.sim.close()


if __name__ == "__main__":
    main()
