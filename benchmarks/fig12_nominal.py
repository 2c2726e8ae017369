"""Issue 19's diagnosis: is Fig. 12's poor simulation's best the nominal PSO's seed, or its setup?

PSO with the stage's budget (pso.particles x reality.nominal_iterations) on the nominal model
under several seeds (the stage's own seed first), and from scratch on physical robots; then PSO
on the physical robots initialised from the best of those nominal runs, either with one particle
at the best or with the nominal runs' best final personal bests. Prints the best distance of each
run at iterations 1, 25, 80 and the last. The swarms of a phase step in lockstep, one rollout batch
per robot and iteration. --tau shortens the primitives to make it affordable (the stage: 30 s).

  PYTHONPATH=src python benchmarks/fig12_nominal.py --tau 2 --nominal 5 --physical 2
  PYTHONPATH=src python benchmarks/fig12_nominal.py --nominal 1 --first 1 --physical 0 --threads 2
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from modexp import realitygap
from modexp.config import load, robot_path
from modexp.model import compile_model, model_xml
from modexp.primitive import Learner, seed_for
from modexp.pso import PSO
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]
PHYSICAL_ITERATIONS = 80  # issue 19's synchronous swarm on the robot (1,600 trials, the supplement's run; issue 26)


def lockstep(pairs, settings, iterations):
    """Run (robot, swarm) pairs together for `iterations`; the swarms, each with its history."""
    for t in range(1, iterations + 1):
        for robot, swarm in pairs:
            swarm.tell(-robot.distance(swarm.ask()))
        if t % 10 == 0:  # progress, for runs that take long
            print(f"  iteration {t}: " + " ".join(f"{-swarm.best_cost:.1f}" for _, swarm in pairs), flush=True)
    return [swarm for _, swarm in pairs]


def report(name, swarm, marks):
    history = [-c for c in swarm.history]
    cells = "  ".join(f"it{m}={history[m - 1]:6.1f}" for m in marks if m <= len(history))
    print(f"{name:28s} {cells}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tau", type=float, default=None, help="s; default: reality.tau")
    ap.add_argument("--nominal", type=int, default=5, help="nominal PSO seeds")
    ap.add_argument("--first", type=int, default=0, help="first nominal seed (0: the stage's old one)")
    ap.add_argument("--physical", type=int, default=2, help="physical robots (the stage's draws 0..n-1)")
    ap.add_argument("--iterations", type=int, default=None, help="both budgets, for a quick check")
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    settings = load(ROOT)
    reality = settings["reality"]
    if args.tau:
        reality["tau"] = args.tau
    physical_iterations = PHYSICAL_ITERATIONS
    if args.iterations:
        physical_iterations = reality["nominal_iterations"] = args.iterations
    local = realitygap.reality_settings(settings)
    robot = load_robot(robot_path(settings, reality["robot"]))
    model = compile_model(model_xml(robot, local))
    nominal = realitygap.TravelledDistance(Learner.of_model(model, local, args.threads))
    lo, hi = nominal.learner.bounds()
    marks = (1, 25, 80, reality["nominal_iterations"])
    print(f"tau {reality['tau']} s, {settings['pso']['particles']} particles, "
          f"{reality['nominal_iterations']} nominal / {physical_iterations} physical iterations")

    keys = [("nominal", k) if k else ("nominal",) for k in range(args.first, args.first + args.nominal)]
    rngs = [np.random.default_rng(seed_for(settings["seed"], reality["robot"], "reality", *k)) for k in keys]
    swarms = lockstep([(nominal, PSO(lo, hi, settings["pso"], rng)) for rng in rngs], local, reality["nominal_iterations"])
    for k, swarm in zip(keys, swarms):
        report(f"nominal seed {k[1:] or 'old'}", swarm, marks)
    finals = np.array([-s.best_cost for s in swarms])
    print(f"nominal: mean {finals.mean():.1f}, min {finals.min():.1f}, max {finals.max():.1f} cm")

    physical = []
    for draw in range(args.physical):
        world, noise, scratch, init, *_ = (np.random.default_rng(k) for k in
                                           seed_for(settings["seed"], reality["robot"], "reality", draw).spawn(4))
        learner = Learner.of_model(realitygap.perturbed(model, reality["perturbation"], world), local, args.threads)
        physical.append((realitygap.TravelledDistance(learner, reality["perturbation"], noise), scratch, init))
    runs = lockstep([(p, PSO(lo, hi, settings["pso"], rng)) for p, rng, _ in physical], local,
                    reality["nominal_iterations"])
    for draw, swarm in enumerate(runs):
        report(f"physical {draw} scratch", swarm, marks)

    best = swarms[int(np.argmax(finals))].best
    pooled = np.concatenate([s.pbest for s in swarms])
    ranked = pooled[np.argsort(np.concatenate([s.pbest_cost for s in swarms]), kind="stable")]
    starts = {"one at the best": best[None], "personal bests": ranked[:settings["pso"]["particles"]]}
    for draw, (robot_, _, init) in enumerate(physical):
        print(f"physical {draw}: the best nominal solution measures {robot_.distance(best[None])[0]:.1f} cm")
        state = init.bit_generator.state
        for name, start in starts.items():
            init.bit_generator.state = state  # the same PSO randomness for both initialisations
            swarm, = lockstep([(robot_, PSO(lo, hi, settings["pso"], init, start))], local, physical_iterations)
            report(f"physical {draw} {name}", swarm, marks)


if __name__ == "__main__":
    main()
