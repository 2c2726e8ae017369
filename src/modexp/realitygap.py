"""Learning on the "physical" robot (paper Sec. V-B, Fig. 12), as a reality gap in simulation.

We have no robot, so the physical robot is the same robot file in a perturbed world that the
learner never sees: each module's mass, each servo's gain and torque limit, the floor's
friction drawn around the nominal values, a control delay, noise on every command and on the
localisation system's measurement of the travelled distance. One seed draws one physical robot.
The cost is the paper's: the distance travelled in `reality.tau` seconds, here in cm, maximised.
PSO on the physical robot runs from scratch and initialised with the simulation's best (the
nominal model's PSO result); on a physical robot every evaluation is one run of tau plus a reset.
"""

from __future__ import annotations

import copy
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


def optimise(robot: TravelledDistance, settings: dict, iterations: int, rng: np.random.Generator, start=None):
    """PSO maximising the travelled distance; the best measured cost after each iteration."""
    lo, hi = robot.learner.bounds()
    swarm = PSO(lo, hi, settings["pso"], rng, start)
    for _ in range(iterations):
        swarm.tell(-robot.distance(swarm.ask()))
    return swarm.best, [-c for c in swarm.history]


def experiment(robot: Robot, settings: dict, threads: int = 1) -> pd.DataFrame:
    """Fig. 12's table: per seed, PSO on that seed's physical robot from scratch and initialised
    with the simulation's best, best cost per iteration against evaluations and robot time."""
    reality = settings["reality"]
    local = reality_settings(settings)
    model = compile_model(model_xml(robot, local))
    nominal = TravelledDistance(Learner.of_model(model, local, threads))
    best, _ = optimise(nominal, local, reality["nominal_iterations"],
                       np.random.default_rng(seed_for(settings["seed"], reality["robot"], "reality", "nominal")))
    in_simulation = float(nominal.distance(best[None])[0])
    particles = settings["pso"]["particles"]
    rows = []
    for draw in range(reality["seeds"]):
        keys = seed_for(settings["seed"], reality["robot"], "reality", draw).spawn(4)
        world, noise, *runs = (np.random.default_rng(k) for k in keys)
        physical = Learner.of_model(perturbed(model, reality["perturbation"], world), local, threads)
        trial = TravelledDistance(physical, reality["perturbation"], noise)
        on_robot = float(trial.distance(best[None])[0])
        for run, rng, start in (("scratch", runs[0], None), ("initialised", runs[1], best)):
            _, history = optimise(trial, local, reality["iterations"], rng, start)
            for iteration, cost in enumerate(history, start=1):
                evaluations = iteration * particles
                rows.append({"seed": draw, "run": run, "iteration": iteration, "evaluations": evaluations,
                             "robot_minutes": evaluations * (reality["tau"] + reality["reset_time"]) / 60.0,
                             "best_cm": cost, "sim_best_in_simulation_cm": in_simulation,
                             "sim_best_on_robot_cm": on_robot})
        physical.sim.close()
    nominal.learner.sim.close()
    return pd.DataFrame(rows)
