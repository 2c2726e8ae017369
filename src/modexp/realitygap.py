"""Learning on the "physical" robot (paper Sec. V-B, Fig. 12), as a reality gap in simulation.

We have no robot, so the physical robot is the same robot file in a perturbed world that the
learner never sees: each module's mass, each servo's gain and torque limit, the floor's
friction drawn around the nominal values, a control delay, noise on every command and on the
localisation system's measurement of the travelled distance. One seed draws one physical robot.
The cost is the paper's: the distance travelled in `reality.tau` seconds, here in cm, maximised.
PSO on the physical robot runs from scratch, initialised with the simulation's best (the best of
`reality.nominal_seeds` PSO runs on the nominal model), and, beyond the paper, initialised with
the best of as many runs in a domain-randomised simulation (worlds drawn with the same spreads,
apart from the physical robots); on a physical robot every evaluation is one run of tau plus a reset.
"""

from __future__ import annotations

import copy
import logging
from dataclasses import dataclass

import mujoco
import numpy as np
import pandas as pd

from .failure import Failure
from .model import compile_model, model_xml
from .primitive import Learner, seed_for
from .pso import PSO
from .robot import Robot

CM = 100.0  # cm per m: the paper gives Fig. 12 in cm
log = logging.getLogger("modexp")


def reality_settings(settings: dict) -> dict:
    """The study's settings for this experiment: the open floor (the paper's HW runs had no
    wall, and a 30 s walk would reach ours) and primitives of `reality.tau` seconds."""
    out = copy.deepcopy(settings)
    out["scene"]["obstacles"] = []
    out["cpg"]["tau"] = settings["reality"]["tau"]
    return out


def perturbed(model: mujoco.MjModel, perturbation: dict, rng: np.random.Generator) -> mujoco.MjModel:
    """One physical robot: the nominal model with its masses, servos and friction drawn
    around their nominal values (relative normal spreads, never below half the nominal)."""
    physical = copy.copy(model)

    def factor(spread, n=None):
        return np.maximum(0.5, 1.0 + spread * rng.standard_normal(n))

    bodies = slice(1, model.nbody)  # every module half; the world body holds only the floor
    mass = factor(perturbation["mass"], model.nbody - 1)
    physical.body_mass[bodies] = model.body_mass[bodies] * mass
    physical.body_inertia[bodies] = model.body_inertia[bodies] * mass[:, None]  # the same density
    physical.geom_friction[:, 0] = model.geom_friction[:, 0] * factor(perturbation["friction"])
    kp = factor(perturbation["kp"], model.nu)
    physical.actuator_gainprm[:, 0] = model.actuator_gainprm[:, 0] * kp
    physical.actuator_biasprm[:, 1] = model.actuator_biasprm[:, 1] * kp  # position servo: bias = -kp q
    physical.actuator_forcerange[:] = model.actuator_forcerange * factor(perturbation["force_limit"], model.nu)[:, None]
    mujoco.mj_setConst(physical, mujoco.MjData(physical))
    return physical


@dataclass
class TravelledDistance:
    """The cost of Fig. 12 on one robot, nominal or physical: the distance its pivot travels in
    tau, in cm, as the localisation system measures it."""

    learner: Learner
    perturbation: dict | None = None  # None: the nominal simulation, exact and noiseless
    rng: np.random.Generator | None = None

    def distance(self, x: np.ndarray) -> np.ndarray:
        controls = self.learner.controls(x)
        if self.perturbation is not None:
            delay = int(round(self.perturbation["delay"] / self.learner.sim.model.opt.timestep))
            if delay:  # the servos act on commands `delay` late; before the first, they hold 0
                controls = np.concatenate([np.zeros_like(controls[:, :delay]), controls[:, :-delay]], axis=1)
            limit = self.learner.limit
            controls = np.clip(controls + self.perturbation["control_noise"] * self.rng.standard_normal(controls.shape),
                               -limit, limit)
        outcome = self.learner.sim.run(self.learner.start, controls, Failure())
        travelled = np.linalg.norm(outcome.pivot[:, -1, :2] - outcome.pivot[:, 0, :2], axis=1) * CM
        if self.perturbation is not None:  # the localisation system's error
            travelled = travelled + self.perturbation["measurement_noise"] * CM * self.rng.standard_normal(len(x))
        return np.where(outcome.feasible, travelled, -np.inf)


RUNS = ("scratch", "initialised", "randomised")  # from random motions, the nominal best, the randomised best


def lockstep(robots: list[TravelledDistance], swarms: list[PSO], iterations: int) -> list[PSO]:
    """PSO maximising the travelled distance, the swarms together: at iteration t every particle
    is scored in robots[t % len(robots)], one rollout batch, so a randomised world is the same
    for all particles of an iteration and the threads get the whole batch."""
    for t in range(iterations):
        distance = robots[t % len(robots)].distance(np.concatenate([s.ask() for s in swarms]))
        for swarm, part in zip(swarms, np.split(distance, len(swarms))):
            swarm.tell(-part)
    return swarms


def world(model: mujoco.MjModel, perturbation: dict, key: np.random.SeedSequence, settings: dict,
          threads: int, measured: bool = True) -> TravelledDistance:
    """One perturbed world from its seed, a physical robot or (measured=False) one of the
    domain-randomised simulation's worlds, which knows the spreads but measures exactly."""
    shape, noise = (np.random.default_rng(k) for k in key.spawn(2))
    learner = Learner.of_model(perturbed(model, perturbation, shape), settings, threads)
    return TravelledDistance(learner, perturbation if measured else dict(perturbation, measurement_noise=0.0), noise)


def learned_in_simulation(robots: list[TravelledDistance], settings: dict, keys, score) -> tuple[np.ndarray, float]:
    """The simulation's best as a user gets it, simulation time being cheap: PSO with the nominal
    budget under each seed of `keys` on `robots`, then all runs' final personal bests ranked by
    `score`, the simulated distance. Returns them best first, and the first one's score."""
    lo, hi = robots[0].learner.bounds()
    swarms = [PSO(lo, hi, settings["pso"], np.random.default_rng(key)) for key in keys]
    lockstep(robots, swarms, settings["reality"]["nominal_iterations"])
    pbests = np.concatenate([swarm.pbest for swarm in swarms])
    scores = score(pbests)
    order = np.argsort(-scores, kind="stable")
    return pbests[order], float(scores[order[0]])


def start(ranked: np.ndarray, initialise: str, particles: int) -> np.ndarray:
    """The physical swarm's start from the simulation's personal bests, best first: `best`, one
    particle at the best and the rest random; `personal_bests`, the best `particles` of them."""
    return ranked[:1] if initialise == "best" else ranked[:particles]


def experiment(robot: Robot, settings: dict, threads: int = 1) -> pd.DataFrame:
    """Fig. 12's table: per seed, PSO on that seed's physical robot from scratch, initialised with
    the nominal simulation's best and with the domain-randomised simulation's best, the best
    cost per iteration against evaluations and robot time."""
    reality = settings["reality"]
    local = reality_settings(settings)
    model = compile_model(model_xml(robot, local))
    particles = settings["pso"]["particles"]

    def key(*keys):
        return seed_for(settings["seed"], reality["robot"], "reality", *keys)

    seeds = range(reality["nominal_seeds"])
    nominal = TravelledDistance(Learner.of_model(model, local, threads))
    worlds = [world(model, reality["perturbation"], key("ensemble", e), local, threads, measured=False)
              for e in range(reality["ensemble"])]
    learned = {
        "initialised": learned_in_simulation([nominal], settings, [key("nominal", k) for k in seeds], nominal.distance),
        "randomised": learned_in_simulation(worlds, settings, [key("randomised", k) for k in seeds],
                                            lambda x: np.mean([w.distance(x) for w in worlds], axis=0)),
    }
    starts = {run: start(ranked, reality["initialise"], particles) for run, (ranked, _) in learned.items()}
    starts["scratch"] = None
    for run, (_, score) in learned.items():  # the stage takes minutes: say where it is
        log.info("realitygap: the %s run's simulation's best travels %.1f cm in simulation", run, score)
    bests = np.stack([ranked[0] for ranked, _ in learned.values()])
    lo, hi = nominal.learner.bounds()
    rows = []
    for draw in range(reality["seeds"]):
        physical_key, *run_keys = key(draw).spawn(1 + len(RUNS))
        trial = world(model, reality["perturbation"], physical_key, local, threads)
        on_robot = dict(zip(learned, trial.distance(bests)))
        swarms = [PSO(lo, hi, settings["pso"], np.random.default_rng(k), starts[run]) for run, k in zip(RUNS, run_keys)]
        lockstep([trial], swarms, reality["iterations"])
        for run, swarm in zip(RUNS, swarms):
            sim_best = "randomised" if run == "randomised" else "initialised"  # scratch rows: the nominal best
            for iteration, cost in enumerate(swarm.history, start=1):
                evaluations = iteration * particles
                rows.append({"seed": draw, "run": run, "iteration": iteration, "evaluations": evaluations,
                             "robot_minutes": evaluations * (reality["tau"] + reality["reset_time"]) / 60.0,
                             "best_cm": -cost, "sim_best_in_simulation_cm": learned[sim_best][1],
                             "sim_best_on_robot_cm": float(on_robot[sim_best])})
        trial.learner.sim.close()
        log.info("realitygap: physical robot %d: %s cm", draw,
                 ", ".join(f"{run} {-swarm.best_cost:.1f}" for run, swarm in zip(RUNS, swarms)))
    for each in (nominal, *worlds):
        each.learner.sim.close()
    return pd.DataFrame(rows)
