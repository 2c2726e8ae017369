"""Physics throughput of the MuJoCo Warp backend against the C backend, and the paper study's
projected time on this device.

For each robot: physics steps/s and simulations/s (rollouts of tau) of the C backend (one batch
of a PSO iteration, --threads threads) and of MuJoCo Warp at each world count (one warm-up batch
for the kernels and the CUDA graph, then a timed one). Then the paper study's physics, counted:
learning and evaluation simulations from a run's results (--results; a smaller study such as the
quick one is scaled to the paper config's job counts), the Fig. 12 stage's rollouts from the
config; and the study's time on each backend at the measured rates, printed last.

  python benchmarks/gpu_throughput.py [--device cpu|cuda] [--worlds 1024 4096 32768] [--steps 200]

--device cuda: 1k to 32k worlds, full rollouts of tau. --device cpu (Warp's CPU device, slow: a
step costs ~10 ms of kernel launches whatever the batch): 4 to 64 worlds of 20 steps by default.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

from modexp.config import load, robot_path, study_sets
from modexp.failure import Failure
from modexp.primitive import Learner
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]
WORLDS = {"cuda": [1024, 2048, 4096, 8192, 16384, 32768], "cpu": [4, 16, 64]}
STEPS = {"cuda": None, "cpu": 20}  # None: a whole rollout of tau
TARGET = 15 * 60  # s; the target for the whole paper study on one GPU


def rate(sim, learner, batch: int, steps: int, repeats: int = 1) -> float:
    """Physics steps per second of `batch` seeded rollouts of `steps` steps from the start,
    after one untimed batch (kernel compilation, CUDA graph capture, thread start)."""
    lo, hi = learner.bounds()
    x = np.random.default_rng(0).uniform(lo, hi, size=(batch, lo.size))
    controls = learner.controls(x, steps)
    sim.run(learner.start, controls, Failure())
    t0 = time.perf_counter()
    for _ in range(repeats):
        sim.run(learner.start, controls, Failure())
    return batch * steps * repeats / (time.perf_counter() - t0)


def learning_per_job(config: dict) -> dict[str, int]:
    """Simulations of one learning job by kind, the formula that `simulations` in every
    primitives JSON records (tests/test_warp.py checks one)."""
    pso, K = config["pso"], config["primitives"]["taskbased"]
    n = len(config["primitives"]["predefined"])
    return {"predefined": pso["particles"] * pso["iterations"] * n + n, "adapted": pso["particles"] * pso["iterations"] * n + n,
            "taskbased": K * pso["particles"] * pso["iterations"] + K}


def counted(config: dict, run: dict, results: Path) -> tuple[dict, list[str]]:
    """The paper study's (robot -> (simulations of tau, rollouts of reality.tau)), and where
    each count came from: job counts from `config` (the paper's), simulations per job and per
    RRT-MP run from the results of a run with config `run`."""
    notes, per_job = [], learning_per_job(config)
    measured = defaultdict(list)
    for path in sorted(results.glob("primitives/*/**/*.json")):
        if "executed" in path.parts:
            continue
        data = json.loads(path.read_text())
        kind = data.get("kind")
        if kind in per_job and "simulations" in data:
            measured[kind].append(data["simulations"])
    for kind, values in measured.items():
        mean = float(np.mean(values))
        notes.append(f"learning, {kind}: {mean:,.0f} simulations per job, the mean of {len(values)} jobs in {results}"
                     f" (the paper config's formula: {per_job[kind]:,})")
        if run["pso"] == config["pso"]:
            per_job[kind] = mean  # a run at the paper's PSO budget: its own count
    if not measured:
        notes.append(f"learning: no primitives under {results}; the formula the JSONs record, {per_job}")
    plans = defaultdict(list)  # robot -> simulations of each RRT-MP run
    for path in sorted(results.glob("trials/*/*/*.csv")):
        with path.open() as handle:
            for row in csv.DictReader(handle):
                plans[row["robot"]].append(float(row["simulations"]))
    rrt, K = config["rrt"], len(config["primitives"]["predefined"])
    totals = {}
    for robot in config["robots"]:
        sets = len(study_sets(config, robot))
        learning = per_job["predefined"] + sets * (per_job["adapted"] + per_job["taskbased"])
        if plans[robot]:
            per_run = float(np.mean(plans[robot]))
            notes.append(f"evaluation, {robot}: {per_run:,.1f} simulations per RRT-MP run, the mean of"
                         f" {len(plans[robot])} runs in {results}/trials")
        else:
            per_run = rrt["k_max"] * K + 1
            notes.append(f"evaluation, {robot}: no trials under {results}; the bound k_max x {K} + 1 = {per_run}"
                         " per run (an upper bound, not a count)")
        evaluation = sets * 3 * (rrt["runs"] * per_run + K)  # each evaluate job also executes its primitives once
        totals[robot] = [learning + evaluation, 0]
        notes.append(f"{robot}: {sets} failure sets, {learning:,.0f} learning + {evaluation:,.0f} evaluation simulations")
    reality = config["reality"]
    rollouts = (reality["nominal_iterations"] * config["pso"]["particles"] + 1
                + reality["seeds"] * (2 + 3 * reality["trials"]))  # three runs of `trials` trials per physical robot
    totals.setdefault(reality["robot"], [0, 0])[1] = rollouts
    notes.append(f"Fig. 12 stage ({reality['robot']}): {rollouts:,} rollouts of {reality['tau']} s")
    return totals, notes


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--device", choices=["cpu", "cuda"], default="cuda")
    ap.add_argument("--worlds", type=int, nargs="*", help="world counts (default: 1k-32k on cuda, 4-64 on cpu)")
    ap.add_argument("--steps", type=int, help="physics steps per rollout (default: tau on cuda, 20 on cpu)")
    ap.add_argument("--threads", type=int, default=os.cpu_count(), help="threads of the C backend (default: every core)")
    ap.add_argument("--robots", nargs="*", default=["lizard", "quadropod"])
    ap.add_argument("--results", default="results", help="a run's results: its simulations are counted")
    ap.add_argument("--config", nargs="*", default=[], help="overlays of config/config.yaml of the run in --results (paths as for Snakemake)")
    args = ap.parse_args()
    from modexp.simulation_warp import WarpSimulator

    paper = load(ROOT)
    worlds = args.worlds or WORLDS[args.device]
    rates = {}
    for robot in args.robots:
        learner = Learner.build(load_robot(robot_path(paper, robot)), paper, args.threads)
        steps = args.steps or STEPS[args.device] or learner.nstep
        c_rate = rate(learner.sim, learner, 4 * paper["pso"]["particles"], learner.nstep, repeats=3)  # whole rollouts: cheap here
        print(f"{robot}: C backend, {args.threads} threads, batch {4 * paper['pso']['particles']}: "
              f"{c_rate:,.0f} steps/s, {c_rate / learner.nstep:,.1f} simulations/s (tau = {learner.nstep} steps)")
        warp = WarpSimulator(learner.sim.model, device=args.device)
        best = 0.0
        for n in worlds:
            w_rate = rate(warp, learner, n, steps)
            best = max(best, w_rate)
            print(f"{robot}: MuJoCo Warp on {warp.device}, {n:>6} worlds x {steps} steps: {w_rate:,.0f} steps/s,"
                  f" {w_rate / learner.nstep:,.1f} simulations/s ({w_rate / c_rate:.2f} x the C backend)")
            warp._worlds.clear()  # one world count's buffers at a time
        rates[robot] = (c_rate, best, learner.nstep)
        warp.close()
        learner.sim.close()
    totals, notes = counted(paper, load(ROOT, *args.config), Path(args.results))
    print("\nthe paper study's physics:")
    for note in notes:
        print(f"  {note}")
    steps_of = {robot: sims * rates[robot][2] + reality * int(round(paper["reality"]["tau"] / paper["physics"]["timestep"]))
                for robot, (sims, reality) in totals.items() if robot in rates}
    total_steps = sum(steps_of.values())
    c_time = sum(s / rates[r][0] for r, s in steps_of.items())
    w_time = sum(s / rates[r][1] for r, s in steps_of.items())
    print(f"  {total_steps:,.0f} physics steps in all ({', '.join(f'{r} {s:,.0f}' for r, s in steps_of.items())})")
    print(f"  to take {TARGET // 60} min it needs {total_steps / TARGET:,.0f} steps/s")
    print(f"\nprojected time of the whole paper study's physics (a projection: measured rates x counted steps; every"
          f" simulation at the best measured rate, so shards must fill the worlds; host work and job starts not counted):"
          f"\n  C backend, {args.threads} threads: {c_time / 3600:,.2f} h;"
          f" MuJoCo Warp on {args.device}, its best world count: {w_time / 3600:,.2f} h ({w_time / 60:,.1f} min)")


if __name__ == "__main__":
    main()
