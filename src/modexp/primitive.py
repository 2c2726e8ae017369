"""Learning motion primitives with PSO (paper Sec. IV and V-A).

Three stages share one loop: the predefined primitives on the healthy robot, the same
primitives re-optimised with a failure (strategy a), and K task-based primitives learned
together with a failure (strategy m). Every PSO iteration is one batch of rollouts: the
four predefined swarms, or the K primitives of every task-based particle, together.
"""

from __future__ import annotations

import logging
import zlib
from dataclasses import dataclass

import mujoco
import numpy as np

from . import cost, cpg, lockstep
from .failure import Failure
from .model import compile_model, model_xml
from .pso import PSO, CooperativePSO
from .robot import Robot
from .backends import simulator
from .simulation import REASONS, Backend

log = logging.getLogger("modexp")
TRAJECTORY_STRIDE = 5  # keep every 5th pivot position in the JSON: smooth enough to draw


def seed_for(study_seed: int, *keys) -> np.random.SeedSequence:
    """Randomness of one job, from (study seed, robot, failure set, strategy, run): stable
    across processes, thread counts and job order."""
    return np.random.SeedSequence(study_seed, spawn_key=[zlib.crc32(str(k).encode()) for k in keys])


@dataclass
class Learner:
    """A robot model in simulation, with the CPG settings that turn x^p into controls."""

    sim: Backend
    settings: dict
    start: np.ndarray  # full physics start state

    @classmethod
    def open(cls, model_path: str, settings: dict, threads: int = 1) -> "Learner":
        """The model stage's MJCF file, as the workflow's stages use it."""
        return cls.of_model(mujoco.MjModel.from_xml_path(str(model_path)), settings, threads)

    @classmethod
    def build(cls, robot: Robot, settings: dict, threads: int = 1) -> "Learner":
        """The robot in the scene straight from its robot file, no MJCF file in between
        (tests, scripts, benchmarks)."""
        return cls.of_model(compile_model(model_xml(robot, settings)), settings, threads)

    @classmethod
    def of_model(cls, model: mujoco.MjModel, settings: dict, threads: int = 1) -> "Learner":
        """A compiled model, e.g. a perturbed one (the reality gap), on the `physics.backend`
        of the settings (the C backend where a stage's settings carry no physics)."""
        sim = simulator(model, settings.get("physics", {}).get("backend", "mujoco"), threads)
        return cls(sim, settings, sim.initial_state())

    @property
    def m(self) -> int:
        return self.sim.model.nu

    @property
    def size(self) -> float:
        return self.settings["module"]["size"]

    @property
    def nstep(self) -> int:
        return cpg.steps(self.settings["cpg"], self.sim.model.opt.timestep)

    def bounds(self):
        return cpg.bounds(self.m, self.settings["cpg"])

    @property
    def limit(self) -> float:
        """The joints' range (rad): commands beyond it are clipped."""
        return float(self.sim.model.jnt_range[:, 1].max())

    def controls(self, x: np.ndarray, steps: int | None = None) -> np.ndarray:
        return cpg.control(x, self.nstep if steps is None else steps, self.sim.model.opt.timestep, self.limit)

    def simulate(self, x: np.ndarray, failure, states=None, steps: int | None = None):
        """Roll out x^p from `states` (default: the start) for tau, or for `steps` physics steps,
        with one Failure for all rollouts or one per rollout."""
        states = self.start if states is None else states
        return self.sim.run(states, self.controls(x, steps), failure)

    @property
    def _kept(self) -> np.ndarray:
        """Trajectory samples kept in the JSON: every TRAJECTORY_STRIDE-th and the last."""
        return np.unique(np.r_[0:self.nstep + 1:TRAJECTORY_STRIDE, self.nstep])

    def start_pivot(self) -> np.ndarray:
        return self.start[1:4] / self.size

    def start_heading(self) -> float:
        w, _, _, z = self.start[4:8]
        return float(2 * np.arctan2(z, w))

    def describe(self, names, x: np.ndarray, outcome, costs) -> list[dict]:
        """What a primitive's JSON holds: parameters, cost, end pose and pivot trajectory."""
        out = []
        for k, name in enumerate(names):
            end = outcome.pivot[k, -1] / self.size
            out.append({
                "name": name,
                "params": np.asarray(x[k]).reshape(self.m, 4).tolist(),
                "cost": float(costs[k]),
                "feasible": bool(outcome.feasible[k]),
                "reason": REASONS[int(outcome.reason[k])],
                "end_pose": {"x": end[0], "y": end[1], "z": end[2], "yaw": float(outcome.heading[k])},
                "displacement": float(np.linalg.norm(end[:2] - self.start_pivot()[:2])),
                "trajectory": (outcome.pivot[k, self._kept, :2] / self.size).round(4).tolist(),
            })
        return out


def predefined_costs(learner: Learner, directions, outcome) -> np.ndarray:
    """D - d of each rollout towards the virtual goal of its primitive's direction."""
    start = learner.start_pivot()
    goals = np.array([cost.virtual_goal(start, learner.start_heading(), d, learner.settings["primitives"]["virtual_goal"])
                      for d in directions])
    return cost.progress(start, outcome.pivot[:, -1] / learner.size, goals, outcome.feasible)


def learn_predefined(learner: Learner, failure: Failure, seed: np.random.SeedSequence, start=None) -> dict:
    """The predefined primitives of one failure set (a shard of one)."""
    return lockstep.run(learner, [predefined_job(learner, failure, seed, start)])[0]


def predefined_job(learner: Learner, failure: Failure, seed: np.random.SeedSequence, start=None) -> lockstep.Job:
    """The predefined primitives (cost D - d), one swarm each, all swarms in one batch.

    `start` (one x^p per primitive) puts one particle of each swarm at a known solution:
    the adaptation (strategy a) starts from the healthy robot's primitives.
    """
    names = learner.settings["primitives"]["predefined"]
    pso = learner.settings["pso"]
    lo, hi = learner.bounds()
    rngs = [np.random.default_rng(s) for s in seed.spawn(len(names))]
    swarms = [PSO(lo, hi, pso, rng, None if start is None else start[k]) for k, rng in enumerate(rngs)]
    n = pso["particles"]
    directions = np.repeat(names, n)
    infeasible = []
    for iteration in range(pso["iterations"]):
        outcome = yield lockstep.Request(np.concatenate([s.ask() for s in swarms]), failure)
        fitness = predefined_costs(learner, directions, outcome)
        for k, swarm in enumerate(swarms):
            swarm.tell(-fitness[k * n:(k + 1) * n])
        infeasible.append(_infeasible_share(outcome))
        log.info("%s iteration %d/%d best D-d: %s", failure.name, iteration + 1, pso["iterations"],
                 " ".join(f"{name}={-s.best_cost:.3f}" for name, s in zip(names, swarms)))
    best = np.array([s.best for s in swarms])
    outcome = yield lockstep.Request(best, failure)
    primitives = learner.describe(names, best, outcome, predefined_costs(learner, names, outcome))
    return {
        "kind": "predefined",
        "failure": failure.name,
        "primitives": primitives,
        "history": [[-c for c in s.history] for s in swarms],
        "infeasible": infeasible,
        "simulations": sum(s.evaluations for s in swarms) + len(names),
    }


def _infeasible_share(outcome) -> float:
    """Share of an iteration's rollouts that were infeasible (the convergence diagnosis)."""
    return round(float(np.mean(~outcome.feasible)), 6)


def _hull_cost(learner: Learner, outcome, batch: int) -> np.ndarray:
    K = learner.settings["primitives"]["taskbased"]
    ends = (outcome.pivot[:, -1, :2] / learner.size).reshape(batch, K, 2)
    return cost.taskbased(ends, outcome.feasible.reshape(batch, K))


def _single_swarm(learner: Learner, failure: Failure, seed: np.random.SeedSequence):
    """The paper's vector x^ = (x^1..x^K) as one swarm of `particles` in K x 4m dimensions."""
    K = learner.settings["primitives"]["taskbased"]
    pso = learner.settings["pso"]
    lo, hi = learner.bounds()
    swarm = PSO(np.tile(lo, K), np.tile(hi, K), pso, np.random.default_rng(seed))
    infeasible = []
    for iteration in range(pso["iterations"]):
        x = swarm.ask()
        outcome = yield lockstep.Request(x.reshape(-1, lo.size), failure)
        swarm.tell(-_hull_cost(learner, outcome, len(x)))
        infeasible.append(_infeasible_share(outcome))
        log.info("%s iteration %d/%d best hull area: %.3f", failure.name, iteration + 1, pso["iterations"],
                 -swarm.best_cost)
    return swarm.best.reshape(K, lo.size), swarm.history, infeasible, swarm.evaluations * K


def _cooperative(learner: Learner, failure: Failure, seed: np.random.SeedSequence):
    """x^ = (x^1..x^K) split by primitive: one swarm of `particles` per primitive, each
    particle scored by the hull of its end point with the other primitives' best ones."""
    K = learner.settings["primitives"]["taskbased"]
    pso = learner.settings["pso"]
    lo, hi = learner.bounds()

    rngs = [np.random.default_rng(s) for s in seed.spawn(K)]
    swarm = CooperativePSO(lo, hi, K, pso, rngs, lambda ends: -cost.known_hull(ends))
    infeasible = []
    for iteration in range(pso["iterations"]):
        outcome = yield lockstep.Request(swarm.ask(), failure)
        ends = outcome.pivot[:, -1, :2] / learner.size
        swarm.tell([end if ok else None for end, ok in zip(ends, outcome.feasible)])
        infeasible.append(_infeasible_share(outcome))
        log.info("%s iteration %d/%d best hull area: %.3f", failure.name, iteration + 1, pso["iterations"],
                 -swarm.best_cost)
    return swarm.best, swarm.history, infeasible, swarm.evaluations


TASKBASED_LEARNERS = {"cooperative": _cooperative, "single": _single_swarm}


def learn_taskbased(learner: Learner, failure: Failure, seed: np.random.SeedSequence) -> dict:
    """The task-based primitives of one failure set (a shard of one)."""
    return lockstep.run(learner, [taskbased_job(learner, failure, seed)])[0]


def taskbased_job(learner: Learner, failure: Failure, seed: np.random.SeedSequence) -> lockstep.Job:
    """K primitives learned together under one cost, the hull area of their end points, by
    the learner that `primitives.taskbased_learner` names."""
    K = learner.settings["primitives"]["taskbased"]
    method = learner.settings["primitives"]["taskbased_learner"]
    best, history, infeasible, simulations = yield from TASKBASED_LEARNERS[method](learner, failure, seed)
    outcome = yield lockstep.Request(best, failure)
    area = float(_hull_cost(learner, outcome, 1)[0])
    names = [f"task{k + 1}" for k in range(K)]
    primitives = learner.describe(names, best, outcome, np.full(K, area))
    return {
        "kind": "taskbased",
        "learner": method,
        "failure": failure.name,
        "hull_area": area,
        "primitives": primitives,
        "history": [[-c for c in history]],
        "infeasible": infeasible,
        "simulations": simulations + K,
    }


def parameters(primitives_json: dict, m: int | None = None) -> np.ndarray:
    """The x^p of each primitive in a primitives JSON, as rows (K, 4m); with `m`, refuse
    primitives made for a robot with another number of modules."""
    x = np.array([np.ravel(p["params"]) for p in primitives_json["primitives"]])
    if m is not None and (x.ndim != 2 or x.shape[1] != 4 * m):
        raise ValueError(f"primitives of robot {primitives_json.get('robot')!r} do not fit a robot of {m} modules")
    return x
