"""Learning motion primitives with PSO (paper Sec. IV and V-A).

Three stages share one loop: the predefined primitives on the healthy robot, the same
primitives re-optimised with a failure (strategy a), and K task-based primitives learned
together with a failure (strategy m). Every PSO iteration is one batch of rollouts: the
four predefined swarms, or the K primitives of every task-based particle, together.

RRT-MP runs each primitive from wherever the last one ended, and a primitive scored from rest
alone can win its cost from the rest pose (unfolding, tipping forward) rather than from a
gait that repeats. With primitives.start = chained (default rest, the paper's) each learner
keeps its cost but measures it from the planner's starts too (_chained_scores): two batches
an iteration and about 5 to 8 times the rollouts, so fewer iterations within the paper's
simulations a set (_chained_job).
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
                "displacement": float(cost.distance(end[:2], self.start_pivot()[:2])),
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
    if chained(learner):
        return (yield from _chained_job(learner, failure, "predefined", names, swarms, list(names)))
    directions = np.repeat(names, n)
    infeasible = []
    for iteration in range(pso["iterations"]):
        outcome = yield lockstep.Request(np.concatenate([s.ask() for s in swarms]), failure)
        fitness = predefined_costs(learner, directions, outcome)
        for k, swarm in enumerate(swarms):
            swarm.tell(-fitness[k * n:(k + 1) * n])
        infeasible.append(_infeasible_share(outcome.feasible))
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


def _infeasible_share(feasible) -> float:
    """Share of an iteration's rollouts that were infeasible (the convergence diagnosis)."""
    return round(float(np.mean(~np.asarray(feasible, dtype=bool))), 6)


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
        infeasible.append(_infeasible_share(outcome.feasible))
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
        infeasible.append(_infeasible_share(outcome.feasible))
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
    names = [f"task{k + 1}" for k in range(K)]
    if chained(learner):
        lo, hi = learner.bounds()
        pso = learner.settings["pso"]
        if method == "single":
            swarms = [PSO(np.tile(lo, K), np.tile(hi, K), pso, np.random.default_rng(seed))]
        else:
            swarms = [PSO(lo, hi, pso, np.random.default_rng(s)) for s in seed.spawn(K)]
        result = yield from _chained_job(learner, failure, "taskbased", names, swarms, None)
        return {**result, "learner": method, "hull_area": result["primitives"][0]["cost"],
                "chained_hull": result["primitives"][0]["chained_cost"]}
    best, history, infeasible, simulations = yield from TASKBASED_LEARNERS[method](learner, failure, seed)
    outcome = yield lockstep.Request(best, failure)
    area = float(_hull_cost(learner, outcome, 1)[0])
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


def chained(learner: Learner) -> bool:
    """Whether the learners score candidates from the planner's starts too (primitives.start)."""
    return learner.settings["primitives"].get("start", "rest") == "chained"


def _chained_scores(learner: Learner, failure: Failure, x: np.ndarray, candidates: list, directions,
                    whole: bool = False) -> lockstep.Job:
    """The chained cost of candidate sets of primitives, in two batches of rollouts.

    `x` holds the distinct x^p rows; a candidate is (own, members): its own row and the rows
    of the set it would plan with (itself included; with `whole`, the single task-based swarm,
    a particle is its whole set).
    Its starts are the rest pose and the end, from rest, of each member feasible from there
    (its own end: x run twice; another's: the two-step chain). From each start it is scored by
    its learner's cost measured from that start: with `directions` (one per candidate) D - d
    of its own run towards a virtual goal placed from the start's pivot in its direction
    relative to the start's heading; without, the hull area of every member's end point from
    that start. The score is the mean over the starts. A run of its own that is infeasible
    from rest scores -inf, the paper's cost; any other infeasible run (turned over, diverged)
    ends where it started, as the planner gains nothing from it: D - d 0, its end point the
    start's pivot. So a candidate is penalised by each start it fails from, not rejected for
    one: a strict rejection left the swarms of shapes that mostly turn over without a single
    scored candidate (docs/REPRODUCTION.md, "Primitives that chain"). Runs shared by
    candidates (the context's members) are simulated once. Returns the scores, the rest
    batch's outcome, the simulations and the share of them that was infeasible."""
    first = yield lockstep.Request(x, failure)
    runs: dict[tuple[int, int], int] = {}
    plans = []
    for own, members in candidates:
        needed = [own] if directions is not None else list(members)  # what runs from each start
        owned = list(members) if whole else [own]
        starts = [s for s in members if first.feasible[s]] if first.feasible[owned].all() else None
        plans.append((needed, starts))
        for start in starts or ():
            for row in needed:
                runs.setdefault((row, start), len(runs))
    pairs = list(runs)
    second = None
    if pairs:
        second = yield lockstep.Request(x[[r for r, _ in pairs]], failure, first.end_state[[s for _, s in pairs]])
    size = learner.size
    vg = learner.settings["primitives"]["virtual_goal"] if directions is not None else None  # D - d's; the hull has none
    rest = (learner.start_pivot(), learner.start_heading())
    scores = np.full(len(candidates), cost.WORST)
    for c, (needed, starts) in enumerate(plans):
        if starts is None:
            continue
        values = []
        for start in [None, *starts]:
            if start is None:
                (pivot, heading), out, rows = rest, first, needed
            else:
                pivot, heading = first.pivot[start, -1] / size, float(first.heading[start])
                out, rows = second, [runs[(r, start)] for r in needed]
            ok = out.feasible[rows]
            ends = np.where(ok[:, None], out.pivot[rows, -1] / size, np.asarray(pivot)[None])  # infeasible: no move
            if directions is not None:
                goal = cost.virtual_goal(pivot, heading, directions[c], vg)
                values.append(float(cost.progress(pivot, ends, goal[None], True)[0]))
            else:
                values.append(cost.hull_area(ends[:, :2]))
        scores[c] = np.mean(values)
    feasible = np.concatenate([first.feasible, second.feasible if second is not None else np.zeros(0, bool)])
    return scores, first, len(x) + len(pairs), _infeasible_share(feasible)


def _chained_job(learner: Learner, failure: Failure, kind: str, names, swarms, directions) -> lockstep.Job:
    """Learning with primitives.start = chained (see _chained_scores), for every learner.

    A candidate is scored in the set it would plan with: one swarm per primitive (predefined,
    adapted, cooperative task-based) puts each particle in the context of the other swarms'
    bests at the iteration's start, and rescores each best in that context every iteration
    (a chained cost changes with the context and, unlike the rest hull, needs simulations to
    rescore; the swarms are scored side by side rather than one after another). Only the bests
    are rescored: another particle's personal best keeps the cost of the context it was found
    in until the particle beats it, as in a PSO on a changing objective that re-evaluates its
    best alone; rescoring every personal best would double the rollouts. One swarm over
    all K primitives (single task-based) scores each particle's own set. The paper's cost of the
    result (D - d or the hull from rest) stays each primitive's `cost`, the chained one its
    `chained_cost`.

    Rollouts per PSO iteration, at most (P primitives or swarms, n particles): one swarm per
    primitive (P + P n)(1 + P) for D - d, P n (2 P) + P + P^2 for the hull; single swarm
    n (K + K^2); the paper's rest cost P n. Then P + P^2 for the result. With
    primitives.chained_budget = simulations (the default) the swarms run iterations, up to
    pso.iterations, while the next one at its most and the result stay within the paper's
    learner's simulations for the set (P n pso.iterations + P: 8,004); at least one. Runs
    from an infeasible start are not simulated, so the iterations a set gets vary with how
    often its candidates turn over. With `iterations` they run pso.iterations whatever the cost.
    """
    P = len(names)
    n = len(swarms[0].x)
    m4 = learner.bounds()[0].size
    single = swarms[0].lo.size != m4  # one swarm over the whole set
    iterations = learner.settings["pso"]["iterations"]
    budget = P * n * iterations + P if learner.settings["primitives"].get("chained_budget", "simulations") == \
        "simulations" else np.inf
    infeasible, simulations, iteration = [], 0, 0
    while iteration < iterations:
        if single:
            x = swarms[0].ask().reshape(-1, m4)
            candidates = [(i * P, list(range(i * P, (i + 1) * P))) for i in range(n)]
        else:
            x = np.concatenate([s.ask() for s in swarms] + [np.array([s.best for s in swarms])])
            context = list(range(P * n, P * n + P))
            candidates = [(k * n + i, context[:k] + [k * n + i] + context[k + 1:]) for k in range(P) for i in range(n)]
            candidates += [(row, context) for row in context]
        dirs = None if directions is None else [directions[c[0] // n] if c[0] < P * n else directions[c[0] - P * n]
                                                for c in candidates]
        most = len(x) + len({(row, start) for own, members in candidates for start in members
                             for row in ([own] if directions is not None else members)})
        if iteration and simulations + most + P + P * P > budget:
            break
        scores, _, sims, share = yield from _chained_scores(learner, failure, x, candidates, dirs, single)
        simulations += sims
        infeasible.append(share)
        if single:
            swarms[0].tell(-scores)
        else:
            for k, swarm in enumerate(swarms):
                same = (swarm.pbest == swarm.best).all(axis=1)
                swarm.rescore(np.where(same, -scores[P * n + k], swarm.pbest_cost), -scores[P * n + k])
                swarm.tell(-scores[k * n:(k + 1) * n])
        iteration += 1
        log.info("%s iteration %d (at most %d) best chained cost: %s", failure.name, iteration, iterations,
                 " ".join(f"{-s.best_cost:.3f}" for s in swarms))
    best = swarms[0].best.reshape(P, m4) if single else np.array([s.best for s in swarms])
    candidates = [(k, list(range(P))) for k in range(P)]
    # the task-based result is one set: a primitive infeasible from rest leaves it the worst, as its paper hull
    chained_cost, outcome, sims, _ = yield from _chained_scores(learner, failure, best, candidates, directions,
                                                                single or directions is None)
    paper = (predefined_costs(learner, names, outcome) if directions is not None
             else np.full(P, _hull_cost(learner, outcome, 1)[0]))
    primitives = learner.describe(names, best, outcome, paper)
    for primitive, value in zip(primitives, chained_cost):
        primitive["chained_cost"] = float(value)
    return {
        "kind": kind,
        "failure": failure.name,
        "start": "chained",
        "iterations": iteration,
        "primitives": primitives,
        "history": [[-c for c in s.history] for s in swarms],
        "infeasible": infeasible,
        "simulations": simulations + sims,
    }


def parameters(primitives_json: dict, m: int | None = None) -> np.ndarray:
    """The x^p of each primitive in a primitives JSON, as rows (K, 4m); with `m`, refuse
    primitives made for a robot with another number of modules."""
    x = np.array([np.ravel(p["params"]) for p in primitives_json["primitives"]])
    if m is not None and (x.ndim != 2 or x.shape[1] != 4 * m):
        raise ValueError(f"primitives of robot {primitives_json.get('robot')!r} do not fit a robot of {m} modules")
    return x
