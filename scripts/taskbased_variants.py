"""Diagnose task-based learning: the learning stage for one robot and failure set under config
variants, with what tells whether it converged.

For each variant (a JSON of config sections, merged on the config) it runs exactly the
taskbased stage (modexp.primitive.learn_taskbased, the study's seed) and prints the final hull
area, its ratio to the hull of the predefined (healthy) or adapted primitives' end points (a
feasible answer the learner should at least match, from results/primitives by default), the
growth over the last 10 iterations, the share of infeasible rollouts and the simulations spent.

    .venv/bin/python scripts/taskbased_variants.py lizard --configfile config/quick.yaml \\
        --set '{"primitives": {"taskbased_learner": "single"}}' \\
        --set '{"primitives": {"taskbased_learner": "single"}, "pso": {"vmax": 0.5}}'
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from modexp import failure as failures
from modexp.config import ConfigError, load, robot_path
from modexp.cost import end_point_hull
from modexp.io import InputError, read_json
from modexp.primitive import Learner, learn_taskbased, seed_for
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]


def diagnose(config: dict, robot: str, broken: str, threads: int) -> dict:
    learner = Learner.build(load_robot(robot_path(config, robot)), config, threads)
    try:
        failure = failures.parse(broken, learner.m)
        result = learn_taskbased(learner, failure, seed_for(config["seed"], robot, failure.name, "taskbased"))
    finally:
        learner.sim.close()
    history = np.array(result["history"][0], dtype=float)
    earlier = history[-11] if len(history) > 10 else np.nan
    return {"hull": result["hull_area"] or 0.0,
            "growth_last_10": history[-1] / earlier - 1 if earlier > 0 else np.nan,
            "infeasible_first": result["infeasible"][0], "infeasible_mean": float(np.mean(result["infeasible"])),
            "simulations": result["simulations"],
            "displacements": [round(p["displacement"], 2) for p in result["primitives"]]}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("robot")
    p.add_argument("--broken", default="none", help="failure set (default: the healthy robot)")
    p.add_argument("--configfile", action="append", default=[],
                   help="overlay of config/config.yaml, relative to the working directory as for Snakemake, e.g. config/quick.yaml")
    p.add_argument("--set", action="append", default=[], help="a variant as JSON config sections (repeatable)")
    p.add_argument("--primitives", default="results/primitives", help="where the learned primitives are")
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args(argv)
    try:
        variants = [json.loads(text) for text in args.set] or [{}]
        if not all(isinstance(v, dict) for v in variants):
            raise ConfigError("--set must be a JSON object of config sections")
        configs = [load(ROOT, *args.configfile, v) for v in variants]
        name = "predefined.json" if args.broken == "none" else f"adapted/{args.broken}.json"
        reference_file = ROOT / args.primitives / args.robot / name
        reference = end_point_hull(read_json(reference_file, "primitives")["primitives"]) if reference_file.exists() else None
    except (json.JSONDecodeError, ConfigError, InputError, OSError) as err:
        sys.exit("taskbased_variants: " + " ".join(str(err).splitlines()[:2]))
    print(f"{args.robot} {args.broken}: hull of the {name} end points: "
          + (f"{reference:.2f}" if reference is not None else f"(no {reference_file})"))
    for variant, config in zip(variants, configs):
        d = diagnose(config, args.robot, args.broken, args.threads)
        ratio = f"{d['hull'] / reference:.2f}" if reference else "-"  # none, or a hull of 0
        print(f"variant {json.dumps(variant)}: hull {d['hull']:.2f} (ratio {ratio}), growth over the last 10"
              f" iterations {100 * d['growth_last_10']:+.1f} %, infeasible {d['infeasible_first']:.2f} first /"
              f" {d['infeasible_mean']:.3f} mean, {d['simulations']} simulations, displacements {d['displacements']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
