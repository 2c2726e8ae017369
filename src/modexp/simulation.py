"""Batched physics: many (start state, control array, failure) triples in one mujoco.rollout call.

Python never runs inside the physics loop. A failure is data: each failure set gets a copy
of the one compiled model with its joints' lock constraints switched on, and a batch is
simply a list of models, so one call can mix failure sets. Infeasible outcomes (turned
over, touched an obstacle, diverged) are flagged, never raised.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, fields

import mujoco
import numpy as np
from mujoco import rollout

from .failure import Failure
from .model import CONTACT_SENSOR, joint_qpos

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
# The lock constraints' switches travel with the controls: rollout leaves eq_active alone
# otherwise, so a thread's MjData would keep the last rollout's failure.
CONTROL = mujoco.mjtState.mjSTATE_CTRL | mujoco.mjtState.mjSTATE_EQ_ACTIVE

FEASIBLE, TURNED_OVER, TOUCHED_OBSTACLE, DIVERGED = 0, 1, 2, 3
REASONS = {FEASIBLE: "feasible", TURNED_OVER: "turned over", TOUCHED_OBSTACLE: "touched an obstacle", DIVERGED: "diverged"}


@dataclass
class Outcome:
    """What the costs and the planner need from a batch of rollouts."""

    end_state: np.ndarray  # (batch, nstate) full physics state at the end: a copy of states[:, -1], so
    #   whoever keeps an end state (a tree node) does not keep the whole trajectory alive
    pivot: np.ndarray  # (batch, steps + 1, 3) pivot position, start included
    heading: np.ndarray  # (batch,) pivot yaw at the end, rad
    joints: np.ndarray  # (batch, steps + 1, m) joint angles in module order, rad
    reason: np.ndarray  # (batch,) FEASIBLE or why not
    touched: np.ndarray  # (batch,) some module touched an obstacle, whatever `reason` says (a robot that
    #   turned over may have touched it too)
    states: np.ndarray  # (batch, steps + 1, nstate) full physics state at every step, start included

    @property
    def feasible(self) -> np.ndarray:
        return self.reason == FEASIBLE

    def rows(self, rows) -> "Outcome":
        """The outcome of some rollouts of the batch (a lockstep job's share)."""
        return Outcome(**{f.name: getattr(self, f.name)[rows] for f in fields(self)})


class Backend:
    """What every backend shares: the host model, its state layout, the failures as inputs and
    the outcome of a batch, so infeasibility means the same whichever physics ran."""

    def __init__(self, model: mujoco.MjModel):
        self.model = model
        self.nstate = mujoco.mj_stateSize(model, STATE)
        self._failed_models: dict[Failure, mujoco.MjModel] = {Failure(): model}
        sensor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, CONTACT_SENSOR)
        self._contact = model.sensor_adr[sensor] if sensor >= 0 else None
        self.joint_qpos = joint_qpos(model, model.nu)

    def close(self):
        pass

    def initial_state(self) -> np.ndarray:
        """The model's start pose (the scene's start), at rest, joints at 0."""
        data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, data)
        state = np.empty(self.nstate)
        mujoco.mj_getState(self.model, data, state, STATE)
        return state

    def model_for(self, failure: Failure) -> mujoco.MjModel:
        """The compiled model with the failure's joints locked at their stuck angles."""
        if failure not in self._failed_models:
            failed = copy.copy(self.model)
            for joint, angle in zip(failure.joints, failure.angles):  # switched on through the controls
                failed.eq_data[joint, :] = 0
                failed.eq_data[joint, 0] = angle
            self._failed_models[failure] = failed
        return self._failed_models[failure]

    def _inputs(self, states, controls, failures):
        """(states, controls, locks, failures), one row per rollout: a stuck joint is locked
        (its equality constraint on in `locks`) and its control is its stuck angle."""
        states = np.atleast_2d(np.asarray(states, dtype=float))
        controls = np.array(controls, dtype=float)
        batch, nstep = controls.shape[0], controls.shape[1]
        if states.shape[0] == 1 and batch > 1:
            states = np.repeat(states, batch, axis=0)
        if isinstance(failures, Failure):
            failures = [failures] * batch
        locks = np.zeros((batch, nstep, self.model.neq))
        for k, failure in enumerate(failures):  # a stuck joint is locked and ignores its control
            for joint, angle in zip(failure.joints, failure.angles):
                controls[k, :, joint] = angle
                locks[k, :, joint] = 1
        return states, controls, locks, failures

    def _outcome(self, states: np.ndarray, touched: np.ndarray, diverged: np.ndarray) -> Outcome:
        """The outcome from the full physics trajectory (batch, steps + 1, nstate), start included."""
        qpos = states[:, :, 1:1 + self.model.nq]  # the full physics state starts with time
        pos, quat = qpos[:, :, 0:3], qpos[:, :, 3:7]
        up_z = 1.0 - 2.0 * (quat[:, :, 1] ** 2 + quat[:, :, 2] ** 2)
        reason = reasons(touched, (up_z < 0).any(axis=1), diverged)
        return Outcome(end_state=states[:, -1].copy(), pivot=pos, heading=yaw(quat[:, -1]),
                       joints=qpos[:, :, self.joint_qpos], reason=reason, touched=np.asarray(touched, dtype=bool),
                       states=states)

    def upright(self, states: np.ndarray, rest: np.ndarray) -> np.ndarray:
        """The robot's uprightness in full physics states (any leading shape, e.g. (batch, steps
        + 1)): over its bodies, weighted by mass, the height of each body's axis that points up
        in `rest` (1 upright, -1 upside down). "Turned over" of a rollout looks at the pivot
        alone; this is the robot as a whole (rrt.turned_over: robot; docs/physics.md)."""
        states = np.asarray(states, dtype=float)
        states = states[None] if states.ndim == 1 else states
        up = body_rotations(self.model, rest[None])[0, :, 2, :]  # per body, the local axis pointing up at rest
        height = (body_rotations(self.model, states)[..., 2, :] * up).sum(axis=-1)  # not BLAS: cost.distance
        mass = self.model.body_mass[robot_bodies(self.model)]
        return (height * (mass / mass.sum())).sum(axis=-1)

    def judged(self, outcome: Outcome, rest: np.ndarray, test: str = "pivot") -> Outcome:
        """The outcome with "turned over" judged by `test`: pivot (as simulated: the pivot's up
        axis below horizontal at some step) or robot (upright() below 0 at some step)."""
        if test == "pivot":
            return outcome
        flipped = (self.upright(outcome.states, rest) < 0).any(axis=-1)
        reason = reasons(outcome.touched, flipped, outcome.reason == DIVERGED)
        return Outcome(**{**{f.name: getattr(outcome, f.name) for f in fields(outcome)}, "reason": reason})


def reasons(touched, turned_over, diverged) -> np.ndarray:
    """Why each rollout is infeasible, or FEASIBLE; diverged above turned over above touched."""
    reason = np.full(len(touched), FEASIBLE)
    reason[np.asarray(touched, dtype=bool)] = TOUCHED_OBSTACLE
    reason[np.asarray(turned_over, dtype=bool)] = TURNED_OVER
    reason[np.asarray(diverged, dtype=bool)] = DIVERGED
    return reason


def robot_bodies(model: mujoco.MjModel) -> np.ndarray:
    """The robot's bodies: the pivot's (the body of the free joint) and every body below it, not
    the world or the scene's obstacles."""
    root = int(model.jnt_bodyid[np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_FREE)[0]])
    bodies = [root]
    for body in range(root + 1, model.nbody):
        if model.body_parentid[body] in bodies:
            bodies.append(body)
    return np.array(bodies)


def body_rotations(model: mujoco.MjModel, states: np.ndarray) -> np.ndarray:
    """The robot's bodies' world rotation matrices (..., bodies, 3, 3) in full physics states,
    by mj_kinematics' rule for a free joint and hinges (parent * body frame * each hinge's turn
    about its axis), vectorised over the states: a rollout's every step costs no Python loop."""
    qpos = states[..., 1:1 + model.nq]
    quats: dict[int, np.ndarray] = {}
    for body in robot_bodies(model):
        joints = range(model.body_jntadr[body], model.body_jntadr[body] + model.body_jntnum[body])
        if any(model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE for j in joints):
            adr = model.jnt_qposadr[joints[0]] + 3
            q = qpos[..., adr:adr + 4] / np.linalg.norm(qpos[..., adr:adr + 4], axis=-1, keepdims=True)
        else:
            q = _quat_mul(quats[int(model.body_parentid[body])], model.body_quat[body])
            for j in joints:
                angle = (qpos[..., model.jnt_qposadr[j]] - model.qpos0[model.jnt_qposadr[j]])[..., None] / 2
                q = _quat_mul(q, np.concatenate([np.cos(angle), np.sin(angle) * model.jnt_axis[j]], axis=-1))
        quats[int(body)] = q
    return _quat_matrix(np.stack([quats[int(b)] for b in robot_bodies(model)], axis=-2))


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    aw, ax, ay, az = np.moveaxis(np.broadcast_to(a, np.broadcast_shapes(a.shape, b.shape)), -1, 0)
    bw, bx, by, bz = np.moveaxis(np.broadcast_to(b, np.broadcast_shapes(a.shape, b.shape)), -1, 0)
    return np.stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def _quat_matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=-1),
                     np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=-1),
                     np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1)], axis=-2)


def yaw(quat: np.ndarray) -> np.ndarray:
    """The heading (rad) of orientations given as quaternions (w, x, y, z) along the last axis."""
    w, x, y, z = (quat[..., k] for k in range(4))
    return np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


class Simulator(Backend):
    """One compiled model, a persistent rollout thread pool, and the failures' model copies."""

    def __init__(self, model: mujoco.MjModel, nthread: int = 1):
        super().__init__(model)
        self.nthread = max(1, int(nthread))
        self.pool = rollout.Rollout(nthread=self.nthread if self.nthread > 1 else 0)
        self.datas = [mujoco.MjData(model) for _ in range(self.nthread)]

    def close(self):
        self.pool.close()

    def run(self, states: np.ndarray, controls: np.ndarray, failures) -> Outcome:
        """Roll out a batch. `failures` is one Failure for the whole batch or one per rollout."""
        states, controls, locks, failures = self._inputs(states, controls, failures)
        models = [self.model_for(f) for f in failures]
        if all(m is models[0] for m in models):
            models = models[0]  # one failure set: hand rollout the model once
        with np.errstate(all="ignore"):
            state, sensordata = self.pool.rollout(models, self.datas, states, np.concatenate([controls, locks], axis=2),
                                                  control_spec=CONTROL)
        trajectory = np.concatenate([states[:, None, :], state], axis=1)
        touched = np.zeros(state.shape[0], dtype=bool)
        if self._contact is not None:
            touched = (sensordata[:, :, self._contact] > 0).any(axis=1)
        time = trajectory[:, :, 0]
        diverged = ~np.isfinite(trajectory).all(axis=(1, 2)) | (np.diff(time, axis=1) <= 0).any(axis=1)
        return self._outcome(trajectory, touched, diverged)
