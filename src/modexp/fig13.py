"""Fig. 13 (Sec. V): RRT-MP plans executed on the "physical" robots, open loop and with
replanning, against the size of the reality gap.

The paper ran RRT-MP on the physical Quadropod with its four primitives to a place ~2 m away
(~5 s of planning on board, ~2 minutes of execution). Our physical robots are Fig. 12's
(`realitygap.world`): the case's model drawn around its nominal values with the `reality`
spreads, one seed a robot, each spread scaled by a size of the gap (`fig13.gaps`; the same
draws, so robot k at gap 2 deviates twice as far as at gap 1), with the servos' delay and
command noise and the localisation system's noise on position and heading.

Open loop: the plan made in simulation from the start (the evaluation's run of the same seed)
runs primitive after primitive on the physical robot. Replanning: after each primitive the
localisation system measures the pivot's position and heading and the planner starts again
from there in simulation: the rest of its plan first, kept if it still reaches the goal from the
measured pose, else a new RRT-MP tree (a replan; one that does not grow leaves the robot the
old plan's rest); the robot executes the plan's next primitive, until the measurement is
within d_goal less twice the localisation's error of the goal (the radius it replans to, so
that it stops within d_goal in truth), `fig13.max_primitives` have run, or no plan has a step. A measured
pose becomes a simulation state as the state the planner predicted for the end of that
primitive (its tree node: shape, height, joint angles and motion) moved in the plane so that
its pivot sits at the measured position and heading: the localisation system sees the pose only.

Whole-robot checks on the physical robot: a run ends turned over when, at the end of a
primitive, the robot as a whole is upside down (`Backend.upright` below 0; a pivot that tips
for a moment, which the planner counts as infeasible, does not stop a real robot), or when its
simulation diverged (a result, not a crash); wall contacts count the primitives during which
any module touched an obstacle, and the robot goes on after a touch.

Results are functions of (config, code, seed): the planning's wall time depends on the machine
and goes to a separate timing table, the tables count each plan's rollouts.
"""

from __future__ import annotations

import copy
import logging
import math
import time
from dataclasses import dataclass, field

import mujoco
import numpy as np
import pandas as pd

from . import cost
from . import failure as failures
from . import lockstep
from .config import FIG13_MODES as MODES, FIG13_SCENE as SCENE, FIG13_TASK as TASK  # noqa: F401 (the module's names)
from .config import Fig13Case as Case, check_fig13 as check, fig13_cases as cases  # noqa: F401
from .evaluation import STRATEGIES, run_seed
from .failure import Failure
from .primitive import Learner, parameters, seed_for
from .realitygap import servo_commands, world
from .rrt_mp import grow, plan, replay_states
from .simulation import DIVERGED, yaw
from .sratio import wilson

log = logging.getLogger("modexp")
PATH_STRIDE = 10  # physics steps between the recorded path's points (0.1 s at dt 0.01)


def planning_settings(settings: dict, case: Case) -> dict:
    """What RRT-MP plans a case with: the study's scene, or the task's open floor with its goal
    and bounds; a plan is made by K_max, so no run goes on past it."""
    out = copy.deepcopy(settings)
    out["rrt"]["k_extended"] = settings["rrt"]["k_max"]
    if case.scene == TASK:
        task = settings["fig13"]["task"]
        out["scene"] = dict(settings["scene"], goal=task["goal"], bounds=task["bounds"], obstacles=[])
    return out


def scaled(settings: dict, gap: float) -> dict:
    """The reality spreads, the control delay and the localisation's noise times the gap's size."""
    spreads = {key: value * gap for key, value in settings["reality"]["perturbation"].items()}
    return dict(spreads, heading_noise=math.radians(settings["fig13"]["heading_noise"]) * gap)


def at_pose(learner: Learner, state: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """The planner's start for a measured pose (x, y in module sizes, heading in rad): the
    predicted state moved in the plane, its pivot at (x, y), turned about the vertical to the
    heading (the free joint's world-frame velocity turned with it; its angular velocity is in the
    body's frame, its height and every joint stay the prediction's)."""
    out = np.array(state, dtype=float)
    nq = learner.sim.model.nq
    quat = out[4:8].copy()
    turn = pose[2] - float(yaw(quat))
    spin = np.array([math.cos(turn / 2), 0.0, 0.0, math.sin(turn / 2)])
    mujoco.mju_mulQuat(out[4:8], spin, quat)
    out[1:3] = pose[:2] * learner.size
    c, s = math.cos(turn), math.sin(turn)
    vx, vy = out[1 + nq], out[2 + nq]
    out[1 + nq], out[2 + nq] = c * vx - s * vy, s * vx + c * vy
    return out


@dataclass
class Execution:
    """One run on a physical robot: its true state and the commands still in the servos' delay
    line, and what it did so far."""

    robot: Learner  # the physical robot (a perturbed model)
    gap: dict  # the scaled spreads (`scaled`)
    failure: Failure
    rng: np.random.Generator  # command and localisation noise of this run
    state: np.ndarray = None
    pending: np.ndarray | None = None
    path: list = field(default_factory=list)
    primitives: int = 0
    seconds: float = 0.0
    contacts: int = 0
    turned_over: bool = False
    diverged: bool = False

    def __post_init__(self):
        self.state = self.robot.start
        self.path = [self.state[1:3] / self.robot.size]

    def run(self, step: dict) -> bool:
        """Execute one primitive of a plan (its x^p for its tau, the last one cut where the plan
        reached the goal); False when the run cannot go on (turned over or diverged)."""
        dt = self.robot.sim.model.opt.timestep
        steps = int(round(step["tau"] / dt))
        sent = self.robot.controls(np.ravel(step["params"])[None], steps)
        acted, self.pending = servo_commands(self.robot, sent, self.gap, self.rng, self.pending)
        outcome = self.robot.sim.run(self.state[None], acted, self.failure)
        self.primitives += 1
        self.seconds += steps * dt
        self.contacts += int(outcome.touched[0])
        if outcome.reason[0] == DIVERGED:
            self.diverged = True
            return False
        pivots = outcome.pivot[0, :, :2] / self.robot.size
        self.path.extend(pivots[PATH_STRIDE::PATH_STRIDE])
        if steps % PATH_STRIDE:
            self.path.append(pivots[-1])
        self.state = outcome.end_state[0]
        if self.robot.sim.upright(self.state, self.robot.start)[0] < 0:
            self.turned_over = True
            return False
        return True

    @property
    def end(self) -> np.ndarray:
        return self.state[1:3] / self.robot.size

    def measure(self) -> np.ndarray:
        """The localisation system's pose of the pivot: (x, y) in module sizes and heading, noisy."""
        xy = self.end + self.gap["measurement_noise"] / self.robot.size * self.rng.standard_normal(2)
        return np.r_[xy, float(yaw(self.state[4:8])) + self.gap["heading_noise"] * self.rng.standard_normal()]


def first_seed(settings: dict, case: Case, run: int) -> np.random.SeedSequence:
    """The first plan's seed: in the study's scene the evaluation's run of the same number, so
    the plans and their success in simulation are the study's trials'; the task's of its own."""
    if case.scene == SCENE:
        return run_seed(settings, case.robot, case.broken, case.strategy, run)
    return run_seed(settings, case.robot, case.broken, case.strategy, "fig13", TASK, run)


def own_seed(settings: dict, case: Case, *keys) -> np.random.SeedSequence:
    return seed_for(settings["seed"], case.robot, case.broken, case.strategy, "fig13", case.scene, *keys)


def physical_robots(model: mujoco.MjModel, settings: dict, case: Case, gap: dict) -> list[Learner]:
    """The case's physical robots at one size of the gap, drawn as Fig. 12 draws them, one seed
    a robot of the same name and scene (so r, a and m run on the same robots)."""
    return [world(model, gap, seed_for(settings["seed"], case.robot, "fig13", case.scene, "physical", k), settings,
                  1).learner for k in range(settings["fig13"]["robots"])]


def _plan_record(result) -> dict:
    return {"reached": bool(result.success), "iterations": int(result.iterations), "rollouts": int(result.simulations)}


def _run_row(case: Case, gap: float, mode: str, run: int, robots: int, ex: Execution, goal, d_goal, plans,
             planned_end=None, kept: int = 0, checks: int = 0, stop: str = "plan_end") -> dict:
    distance = float(cost.distance(ex.end, goal))
    return {"case": case.name, "robot": case.robot, "strategy": case.strategy, "broken": case.broken,
            "scene": case.scene, "gap": gap, "mode": mode, "run": run, "physical": run % robots,
            "planned": plans[0]["reached"], "success": distance < d_goal and not (ex.turned_over or ex.diverged),
            "end_distance": distance,
            "end_offset": float(cost.distance(ex.end, planned_end)) if planned_end is not None else np.nan,
            "stop": "turned_over" if ex.turned_over else "diverged" if ex.diverged else stop,
            "primitives": ex.primitives, "replans": len(plans) - 1, "kept": kept, "check_rollouts": checks,
            "robot_seconds": round(ex.seconds, 6),
            "wall_contacts": ex.contacts, "turned_over": ex.turned_over, "diverged": ex.diverged,
            "rollouts_per_plan": float(np.mean([p["rollouts"] for p in plans])),
            "plan_rollouts": " ".join(str(p["rollouts"]) for p in plans)}


def run_case(case: Case, model_path: str, primitives_json: dict, settings: dict, threads: int = 1):
    """Every run of one case: per gap size, open loop and with replanning. Returns the runs'
    rows, their paths (planned and executed) and the planning's wall time (not a result)."""
    local = planning_settings(settings, case)
    fig, rrt, scene = settings["fig13"], local["rrt"], local["scene"]
    learner = Learner.open(model_path, local, threads)
    failure = failures.parse(case.broken, learner.m)
    x = parameters(primitives_json, learner.m)
    names = [p["name"] for p in primitives_json["primitives"]]
    goal, d_goal = np.array([scene["goal"]["x"], scene["goal"]["y"]]), rrt["d_goal"]
    runs, robots = range(fig["runs"]), fig["robots"]
    timing, rows = [], []
    first = []
    for run in runs:  # one at a time, so each plan's planning time is its own
        t0 = time.perf_counter()
        first.append(plan(learner, x, failure, np.random.default_rng(first_seed(settings, case, run)), local))
        timing.append({"case": case.name, "plans": "first", "count": 1,
                       "seconds": time.perf_counter() - t0})
    planned = [[s[1:3] / learner.size for s in np.concatenate(replay_states(learner, r.plan(names), failure))
                [::PATH_STRIDE]] if r.plan_nodes[1:] else [learner.start[1:3] / learner.size] for r in first]
    paths = {"scene": scene, "d_goal": d_goal, "planned": [np.round(p, 3).tolist() for p in planned], "executed": []}
    live, drawn = [], []
    for gap in fig["gaps"]:
        spreads = scaled(settings, gap)
        physical = physical_robots(learner.sim.model, local, case, spreads)
        drawn += physical

        def execution(run, mode):
            return Execution(physical[run % robots], spreads, failure,
                             np.random.default_rng(own_seed(settings, case, "noise", gap, mode, run)))

        if "open_loop" in fig["modes"]:
            for run in runs:
                ex, steps = execution(run, "open_loop"), first[run].plan(names)
                for step in steps:
                    if not ex.run(step):
                        break
                end = first[run].tree.pivots[first[run].goal_node]
                rows.append(_run_row(case, gap, "open_loop", run, robots, ex, goal, d_goal,
                                     [_plan_record(first[run])], end))
                paths["executed"].append({"gap": gap, "mode": "open_loop", "run": run, "path": np.round(ex.path, 3).tolist()})
        if "replanning" in fig["modes"]:
            live += [{"gap": gap, "run": run, "ex": execution(run, "replanning"), "plan": _plan_of(first[run], names),
                      "plans": [_plan_record(first[run])], "kept": 0, "checks": 0, "rest": ([], [])} for run in runs]
    replanned = _replan(learner, x, failure, names, live, local, case, settings, timing)
    for r in replanned:
        rows.append(_run_row(case, r["gap"], "replanning", r["run"], robots, r["ex"], goal, d_goal, r["plans"],
                             kept=r["kept"], checks=r["checks"], stop=r["stop"]))
        paths["executed"].append({"gap": r["gap"], "mode": "replanning", "run": r["run"],
                                  "path": np.round(r["ex"].path, 3).tolist()})
    for each in (learner, *drawn):
        each.sim.close()
    return rows, paths, timing


def aimed(local: dict, settings: dict, gap: float) -> dict:
    """The planner's settings for replanning at a gap size: the robot stops when the measured
    pose is within d_goal less twice the localisation's error (at least half of d_goal), and
    plans to that radius, so that where it stops is within d_goal in truth."""
    error = settings["reality"]["perturbation"]["measurement_noise"] * gap / settings["module"]["size"]
    out = copy.deepcopy(local)
    out["rrt"]["d_goal"] = max(local["rrt"]["d_goal"] - 2 * error, local["rrt"]["d_goal"] / 2)
    return out


def _plan_of(result, names) -> tuple[list, list]:
    """A planner's result as a robot follows it: its steps and the states it predicts after each."""
    return result.plan(names), [result.tree.states[node] for node in result.plan_nodes[1:]]


def rest_of_plan(learner: Learner, steps: list, failure: Failure, start: np.ndarray, goal, rrt: dict):
    """The rest of the last plan from the measured pose, in simulation: kept, with the states it
    now predicts, when every step stays feasible and it still reaches the goal (cut where the
    pivot enters it, as the planner cuts); None otherwise. Returns also the rollouts it took."""
    dt, kept, ends, state = learner.sim.model.opt.timestep, [], [], start
    for k, step in enumerate(steps):
        outcome = learner.simulate(np.ravel(step["params"])[None], failure, state, steps=int(round(step["tau"] / dt)))
        outcome = learner.sim.judged(outcome, learner.start, rrt.get("turned_over", "pivot"))  # the planner's test
        if not outcome.feasible[0]:
            return None, k + 1
        inside = cost.distance(outcome.pivot[0, 1:, :2] / learner.size, goal) < rrt["d_goal"]
        if not rrt["goal_on_path"]:
            inside[:-1] = False
        if inside.any():
            arrived = int(np.flatnonzero(inside)[0]) + 1
            kept.append(dict(step, tau=arrived * dt))
            ends.append(outcome.states[0, arrived].copy())
            return (kept, ends), k + 1
        kept.append(step)
        ends.append(outcome.end_state[0])
        state = outcome.end_state[0]
    return None, len(steps)


def _replan(learner: Learner, x: np.ndarray, failure: Failure, names, live: list[dict], local: dict, case: Case,
            settings: dict, timing: list) -> list[dict]:
    """The replanning runs, all gaps together: each round every live run executes its plan's
    first primitive on its physical robot and is measured; from the measured pose the planner
    first runs the rest of its plan in simulation and keeps it if it still reaches the goal (a
    fresh tree each primitive would turn the robot from one side of the wall to the other), else
    grows a new tree, all the new trees in lockstep."""
    fig, scene = settings["fig13"], local["scene"]
    goal = np.array([scene["goal"]["x"], scene["goal"]["y"]])
    aims = {gap: aimed(local, settings, gap) for gap in fig["gaps"]}
    done = []
    while live:
        jobs, going, checks, t0 = [], [], 0, time.perf_counter()
        for r in live:
            ex, steps, ends = r["ex"], *r["plan"]
            if not steps or not ex.run(steps[0]):
                r["stop"] = "no_plan" if not steps else "fell"  # the tree did not grow; turned over or diverged
                done.append(r)
                continue
            aim = aims[r["gap"]]
            pose = ex.measure()
            inside = cost.distance(pose[:2], goal) < aim["rrt"]["d_goal"]
            if inside or ex.primitives >= fig["max_primitives"]:
                r["stop"] = "in_goal" if inside else "max_primitives"
                done.append(r)
                continue
            start = at_pose(learner, ends[0], pose)
            r["rest"] = (steps[1:], ends[1:])
            kept, rollouts = rest_of_plan(learner, steps[1:], failure, start, goal, aim["rrt"])
            checks += 1
            r["checks"] += rollouts
            if kept is not None:
                r["plan"] = kept
                r["kept"] += 1
                going.append(r)
                continue
            rng = np.random.default_rng(own_seed(settings, case, "replan", r["gap"], r["run"], len(r["plans"])))
            jobs.append((r, grow(learner, x, failure, rng, aim, start)))
        if checks:
            timing.append({"case": case.name, "plans": "check", "count": checks, "seconds": time.perf_counter() - t0})
        if jobs:
            t0 = time.perf_counter()
            results = lockstep.run(learner, [job for _, job in jobs])
            timing.append({"case": case.name, "plans": "replan", "count": len(jobs), "seconds": time.perf_counter() - t0})
            for (r, _), result in zip(jobs, results):
                # a tree that did not grow (every step from the pose infeasible, as when the
                # robot leans on the wall) leaves the robot its old plan's rest, if any
                r["plan"] = _plan_of(result, names) if result.plan_nodes[1:] else r["rest"]
                r["plans"].append(_plan_record(result))
                going.append(r)
        log.info("fig13 %s: %d runs planned again, %d kept their plan, %d done", case.name, len(jobs),
                 len(going) - len(jobs), len(done))
        live = sorted(going, key=lambda r: (fig["gaps"].index(r["gap"]), r["run"]))
    return sorted(done, key=lambda r: (fig["gaps"].index(r["gap"]), r["run"]))


KEYS = ["case", "robot", "strategy", "broken", "scene", "gap", "mode"]


def summary(runs: pd.DataFrame) -> pd.DataFrame:
    """Fig. 13's table: per case, gap size and mode, the success on the physical robots with its
    95 % Wilson interval beside the same runs' plans' success in simulation; medians over the
    runs of the end's distance to the goal, of how far it fell from the planned end (open loop),
    of the replans (new trees), the plans kept and the primitives, and of the robot minutes at the primitives' tau; each plan's
    rollouts (the planning's cost, machine-independent); the % of runs with a wall contact, turned
    over or diverged."""
    rows = []
    for key, group in runs.groupby(KEYS, sort=False):
        n, k, planned = len(group), int(group.success.sum()), int(group.planned.sum())
        (low, plow), (high, phigh) = wilson([k, planned], [n, n])
        plans = [int(v) for text in group.plan_rollouts for v in str(text).split()]
        rows.append({**dict(zip(KEYS, key)), "runs": n, "successes": k, "success": 100.0 * k / n, "low": low,
                     "high": high, "planned_success": 100.0 * planned / n, "planned_low": plow, "planned_high": phigh,
                     "end_distance": group.end_distance.median(), "end_offset": group.end_offset.median(),
                     "replans": group.replans.median(), "kept": group.kept.median(),
                     "primitives": group.primitives.median(),
                     "rollouts_per_plan": float(np.median(plans)), "plans": len(plans),
                     "execution_minutes": group.robot_seconds.median() / 60.0,
                     "wall_contact": 100.0 * (group.wall_contacts > 0).mean(),
                     "turned_over": 100.0 * group.turned_over.mean(), "diverged": 100.0 * group.diverged.mean()})
    return pd.DataFrame(rows)


def planning(timing: list[dict]) -> pd.DataFrame:
    """The planning's wall time per case, for the plans from the start (each alone), the checks
    of a plan's rest and the replans (grown in lockstep, the time of a round shared by its
    plans): machine-dependent, so beside the results, never in them."""
    frame = pd.DataFrame(timing, columns=["case", "plans", "count", "seconds"])
    table = frame.groupby(["case", "plans"], sort=False).agg(count=("count", "sum"), seconds=("seconds", "sum"))
    table["seconds_per_plan"] = table.seconds / table["count"]
    return table.reset_index()


def experiment(inputs, settings: dict, threads: int = 1):
    """Fig. 13 for (case, model file, primitives JSON) triples: the runs' table, the summary,
    the paths and the planning's wall time."""
    rows, paths, timing = [], {}, []
    for case, model, primitives in inputs:
        t0 = time.perf_counter()
        mine, paths[case.name], spent = run_case(case, model, primitives, settings, threads)
        rows += mine
        timing += spent
        done = pd.DataFrame(mine)
        log.info("fig13 %s in %.0f s: success %s", case.name, time.perf_counter() - t0, ", ".join(
            f"{mode} gap {gap:g} {100 * group.success.mean():.0f} %"
            for (mode, gap), group in done.groupby(["mode", "gap"], sort=False)))
    runs = pd.DataFrame(rows)
    return runs, summary(runs), paths, planning(timing)
