"""What the s-ratio at every budget costs: the evaluate stage with the runs going on past K_max
up to rrt.k_extended (the default, 2 x K_max) against k_extended = K_max, side by side in one run.

    .venv/bin/python benchmarks/budget_extension.py --primitives <study>/results/primitives \
        --configfile config/evidence.yaml --robot lizard --strategy m --sets 2 4 5

Prints the planning time (the best of --repeat alternating rounds, so a loaded machine slows
both alike) and the simulations of both, and their ratios; asserts that both give the same trial
rows at K_max.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from modexp import failure as failures
from modexp.config import load, primitives_path, robot_path
from modexp.evaluation import AT_K_MAX, STRATEGIES, evaluate
from modexp.io import read_json
from modexp.primitive import Learner
from modexp.robot import load_robot
from modexp.rrt_mp import k_extended

ROOT = Path(__file__).resolve().parents[1]


def timed(config, robot, strategy, sets, threads):
    learner = Learner.build(load_robot(robot_path(config, robot)), config, threads)
    try:
        t0 = time.perf_counter()
        tables = [t for t, _, _ in evaluate(learner, robot, strategy, sets)]
        return tables, time.perf_counter() - t0
    finally:
        learner.sim.close()


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--primitives", required=True, help="a study's results/primitives folder")
    p.add_argument("--configfile", action="append", default=[], help="overlays the primitives were learned with")
    p.add_argument("--robot", default="lizard")
    p.add_argument("--strategy", choices=STRATEGIES, default="m")
    p.add_argument("--sets", nargs="+", default=["2", "4", "5"])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--repeat", type=int, default=2, help="alternating rounds of both (default 2)")
    args = p.parse_args(argv)
    config = load(ROOT, *args.configfile)
    m = len(load_robot(robot_path(config, args.robot)).modules)
    sets = [(failures.parse(name, m), read_json(Path(primitives_path(args.primitives, args.robot, args.strategy, name)),
                                                 "primitives")) for name in args.sets]
    k_max = config["rrt"]["k_max"]
    plain = dict(config, rrt=dict(config["rrt"], k_extended=k_max))
    times = {"short": [], "long": []}
    for _ in range(args.repeat):
        short, seconds = timed(plain, args.robot, args.strategy, sets, args.threads)
        times["short"].append(seconds)
        long, seconds = timed(config, args.robot, args.strategy, sets, args.threads)
        times["long"].append(seconds)
    t_short, t_long = min(times["short"]), min(times["long"])
    for a, b in zip(short, long):
        assert a[AT_K_MAX].equals(b[AT_K_MAX]), "the extension changed a run at K_max"
    sims_short = sum(t.simulations.sum() for t in short)
    sims_long = sims_short + sum(t.extension_simulations.sum() for t in long)
    missed = sum((~t.success).sum() for t in long)
    print(f"{args.robot} {args.strategy} sets {' '.join(args.sets)}: {sum(len(t) for t in long)} runs, {missed} missed by K_max = {k_max}")
    print(f"k_extended = K_max: {t_short:7.1f} s, {sims_short:7d} simulations")
    print(f"k_extended = {k_extended(config['rrt'])}: {t_long:7.1f} s, {sims_long:7d} simulations")
    print(f"ratio: time {t_long / t_short:.2f}, simulations {sims_long / sims_short:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
