"""Learning on the "physical" robot (paper Sec. V-B, Fig. 12), as a reality gap in simulation.

We have no robot, so the physical robot is the same robot file in a perturbed world that the
learner never sees: each module's mass, each servo's gain and torque limit, the floor's
friction drawn around the nominal values, a control delay, noise on every command and on the
localisation system's measurement of the travelled distance. One seed draws one physical robot.
The cost is the paper's: the distance travelled in `reality.tau` seconds, here in cm, maximised.
PSO on the physical robot runs from scratch, initialised with the simulation's best (the best of
`reality.nominal_seeds` PSO runs on the nominal model), and, beyond the paper, initialised with
the best of as many runs in a domain-randomised simulation (worlds drawn with the same spreads,
apart from the physical robots). The robot's budget is counted in trials, one evaluation of tau
each: the paper's 80 iterations took ~40 minutes, one 30 s trial an iteration, so PSO on the robot
is asynchronous by default (a particle moves right after its own trial).
"""

from __future__ import annotations

import copy
import logging
from dataclasses import dataclass

import mujoco
import numpy as np
import pandas as pd

from . import cost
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


def servo_commands(learner: Learner, controls: np.ndarray, perturbation: dict, rng: np.random.Generator,
                   pending: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """What a physical robot's servos act on, given the commands sent (batch, steps, m): each
    `delay` late, so the first steps act on `pending` (the commands sent before and not yet
    acted on; at the start none, the servos hold 0), and with command noise. Returns them and
    the commands left pending at the end (what the next primitive's first steps act on)."""
    delay = int(round(perturbation["delay"] / learner.sim.model.opt.timestep))
    pending = np.zeros_like(controls[:, :delay]) if pending is None else pending
    stream = np.concatenate([pending, controls], axis=1)
    steps = controls.shape[1]
    acted = stream[:, :steps]
    noise = perturbation["control_noise"] * rng.standard_normal(acted.shape)
    return np.clip(acted + noise, -learner.limit, learner.limit), stream[:, steps:]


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
            controls, _ = servo_commands(self.learner, controls, self.perturbation, self.rng)
        outcome = self.learner.sim.run(self.learner.start, controls, Failure())
        travelled = cost.distance(outcome.pivot[:, -1, :2], outcome.pivot[:, 0, :2]) * CM
        if self.perturbation is not None:  # the localisation system's error
            travelled = travelled + self.perturbation["measurement_noise"] * CM * self.rng.standard_normal(len(x))
        return np.where(outcome.feasible, travelled, -np.inf)


RUNS = ("scratch", "initialised", "randomised")  # from random motions, the nominal best, the randomised best


class AsynchronousPSO(PSO):
    """PSO that scores one particle per iteration, in turn, and moves it at once with the best
    known then (asynchronous PSO, Carlisle & Dozier 2001): one trial per iteration, as the paper's
    robot time has it. The same rule (1), so with the same trials it differs from `PSO` only in
    when the global best reaches a particle."""

    turn = 0

    def ask(self) -> np.ndarray:
        return self.x[self.turn][None].copy()

    def tell(self, cost) -> np.ndarray:
        i, cost = self.turn, float(np.asarray(cost, dtype=float).reshape(-1)[0])
        cost = np.inf if np.isnan(cost) else cost
        self.evaluations += 1
        better = cost < self.pbest_cost[i]
        if better:
            self.pbest[i], self.pbest_cost[i] = self.x[i], cost
        if self.pbest_cost[i] < self.best_cost or not np.isfinite(self.best_cost):
            self.best, self.best_cost = self.pbest[i].copy(), float(self.pbest_cost[i])
        self.history.append(self.best_cost)
        r1, r2 = self.rng.random((2, self.x.shape[1]))
        v = (self.inertia * self.v[i] + self.phi1 * r1 * (self.pbest[i] - self.x[i])
             + self.phi2 * r2 * (self.best - self.x[i]))
        v = np.clip(v, -self.vmax, self.vmax)
        moved = self.x[i] + v
        v[(moved < self.lo) | (moved > self.hi)] = 0.0
        self.x[i], self.v[i] = np.clip(moved, self.lo, self.hi), v
        self.turn = (i + 1) % len(self.x)
        return np.array([better])


def physical_swarm(lo, hi, settings: dict, rng: np.random.Generator, start_at) -> tuple[PSO, int]:
    """The swarm on the robot and its iterations for `reality.trials`: asynchronous, one trial an
    iteration; synchronous, pso.particles trials an iteration (the simulation's PSO)."""
    trials, particles = settings["reality"]["trials"], settings["pso"]["particles"]
    if settings["reality"]["update"] == "asynchronous":
        return AsynchronousPSO(lo, hi, settings["pso"], rng, start_at), trials
    if trials % particles:
        raise ValueError(f"reality.trials {trials} is not a whole number of synchronous iterations of "
                         f"{particles} particles")
    return PSO(lo, hi, settings["pso"], rng, start_at), trials // particles


def supplement_settings(settings: dict) -> dict:
    """The supplement's long run: `reality.supplement` trials, synchronous like the simulation's
    PSO (20 x 80 = 1,600: where the physical robots' optima lie, far beyond the paper's budget)."""
    out = copy.deepcopy(settings)
    out["reality"].update(trials=settings["reality"]["supplement"], update="synchronous")
    return out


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


def simulation_bests(robot: Robot, settings: dict, threads: int = 1):
    """What the physical runs start from: the model, and per initialised run its simulation's
    ranked personal bests with the best's simulated distance (the nominal and the randomised)."""
    reality = settings["reality"]
    local = reality_settings(settings)
    model = compile_model(model_xml(robot, local))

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
    for run, (_, score) in learned.items():  # the stage takes minutes: say where it is
        log.info("realitygap: the %s run's simulation's best travels %.1f cm in simulation", run, score)
    for each in (nominal, *worlds):
        each.learner.sim.close()
    return model, learned


def on_physical_robots(model: mujoco.MjModel, learned: dict, settings: dict, threads: int = 1) -> pd.DataFrame:
    """Fig. 12's table: per seed, PSO on that seed's physical robot for `reality.trials` from
    scratch and from each simulation's personal bests, the best so far per iteration against
    trials (`evaluations`) and robot time."""
    reality = settings["reality"]
    local = reality_settings(settings)
    minutes = (reality["tau"] + reality["reset_time"]) / 60.0  # robot time per trial
    starts = {run: start(ranked, reality["initialise"], settings["pso"]["particles"])
              for run, (ranked, _) in learned.items()}
    starts["scratch"] = None
    bests = np.stack([ranked[0] for ranked, _ in learned.values()])
    rows = []
    for draw in range(reality["seeds"]):
        physical_key, *run_keys = seed_for(settings["seed"], reality["robot"], "reality", draw).spawn(1 + len(RUNS))
        trial = world(model, reality["perturbation"], physical_key, local, threads)
        lo, hi = trial.learner.bounds()
        on_robot = dict(zip(learned, trial.distance(bests)))
        made = [physical_swarm(lo, hi, settings, np.random.default_rng(k), starts[run]) for run, k in zip(RUNS, run_keys)]
        swarms = lockstep([trial], [swarm for swarm, _ in made], made[0][1])
        for run, swarm in zip(RUNS, swarms):
            sim_best = "randomised" if run == "randomised" else "initialised"  # scratch rows: the nominal best
            per_iteration = swarm.evaluations // len(swarm.history)
            for iteration, cost in enumerate(swarm.history, start=1):
                evaluations = iteration * per_iteration
                rows.append({"seed": draw, "run": run, "iteration": iteration, "evaluations": evaluations,
                             "robot_minutes": evaluations * minutes,
                             "best_cm": -cost, "sim_best_in_simulation_cm": learned[sim_best][1],
                             "sim_best_on_robot_cm": float(on_robot[sim_best])})
        trial.learner.sim.close()
        log.info("realitygap: physical robot %d after %d trials: %s cm", draw, reality["trials"],
                 ", ".join(f"{run} {-swarm.best_cost:.1f}" for run, swarm in zip(RUNS, swarms)))
    return pd.DataFrame(rows)


def experiment(robot: Robot, settings: dict, threads: int = 1) -> pd.DataFrame:
    """Fig. 12's table (or, with supplement_settings, the supplement's): the simulations' bests,
    then the three runs on each physical robot."""
    model, learned = simulation_bests(robot, settings, threads)
    return on_physical_robots(model, learned, settings, threads)
