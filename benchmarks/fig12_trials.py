"""Issue 26's evidence: how PSO spends the paper's 80 trials on a physical robot.

The stage's simulations' bests once (cached with --cache, they are most of the time), then on
the same physical robots (the stage's seeds first) each variant of the physical swarm for
reality.trials: asynchronous (a particle moves right after its own trial, one trial an
iteration) or synchronous (a whole swarm an iteration), with a swarm size; `async:20` is the
stage's default. Prints per variant and run the best at 25 and 80 trials, mean (range), the
synchronous ones at their last iteration within 25, and writes every row with --out.

  PYTHONPATH=src python benchmarks/fig12_trials.py --seeds 6 --cache /tmp/fig12_sim.npz --out docs/fig12/variants.csv
"""

from __future__ import annotations

import argparse
import copy
import time
from pathlib import Path

import numpy as np
import pandas as pd

from modexp import realitygap
from modexp.config import load, robot_path
from modexp.model import compile_model, model_xml
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = ("async:20", "sync:20", "sync:10", "sync:5", "async:10", "async:5")


def bests(settings, threads, cache):
    """The stage's simulation_bests, from the cache when it holds them."""
    if cache and Path(cache).exists():
        saved = np.load(cache)
        model = compile_model(model_xml(load_robot(robot_path(settings, settings["reality"]["robot"])),
                                        realitygap.reality_settings(settings)))
        return model, {run: (saved[run], float(saved[f"{run}_score"])) for run in ("initialised", "randomised")}
    model, learned = realitygap.simulation_bests(load_robot(robot_path(settings, settings["reality"]["robot"])),
                                                 settings, threads)
    if cache:
        np.savez(cache, **{run: ranked for run, (ranked, _) in learned.items()},
                 **{f"{run}_score": score for run, (_, score) in learned.items()})
    return model, learned


def at(table, trials):
    """Per run, each robot's best at its last row with at most `trials` evaluations."""
    rows = table[table.evaluations <= trials].sort_values("evaluations").groupby(["run", "seed"]).last()
    return rows.best_cm.unstack("seed"), int(rows.evaluations.max())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=None, help="physical robots; default: reality.seeds")
    ap.add_argument("--variants", nargs="+", default=VARIANTS, help="update:particles, e.g. async:20 sync:5")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--cache", help="npz of the simulations' bests, written or read")
    ap.add_argument("--out", help="CSV of every variant's rows")
    ap.add_argument("--configfile", nargs="*", default=[], help="overlays (config/smoke.yaml: a quick check)")
    args = ap.parse_args()
    settings = load(ROOT, *args.configfile)
    if args.seeds:
        settings["reality"]["seeds"] = args.seeds
    started = time.perf_counter()
    model, learned = bests(settings, args.threads, args.cache)
    print(f"simulations' bests: {', '.join(f'{run} {score:.1f} cm' for run, (_, score) in learned.items())} "
          f"({time.perf_counter() - started:.0f} s)", flush=True)
    tables = []
    for variant in args.variants:
        update, particles = variant.split(":")
        local = copy.deepcopy(settings)
        local["pso"]["particles"] = int(particles)
        local["reality"]["update"] = {"async": "asynchronous", "sync": "synchronous"}[update]
        started = time.perf_counter()
        table = realitygap.on_physical_robots(model, learned, local, args.threads).assign(variant=variant)
        tables.append(table)
        early, n25 = at(table, 25)
        late, n80 = at(table, settings["reality"]["trials"])
        print(f"{variant} ({time.perf_counter() - started:.0f} s)", flush=True)
        for run in realitygap.RUNS:
            a, b = early.loc[run], late.loc[run]
            print(f"  {run:12s} {n25} trials {a.mean():6.1f} ({a.min():.1f}-{a.max():.1f})   "
                  f"{n80} trials {b.mean():6.1f} ({b.min():.1f}-{b.max():.1f}) cm", flush=True)
        wins = int((early.loc["initialised"] >= late.loc["scratch"]).sum())
        print(f"  initialised at {n25} >= scratch at {n80}: mean {early.loc['initialised'].mean():.1f} vs "
              f"{late.loc['scratch'].mean():.1f} cm; on {wins} of {late.shape[1]} robots", flush=True)
    if args.out:
        pd.concat(tables).to_csv(args.out, index=False, float_format="%.6g")


if __name__ == "__main__":
    main()
