"""MuJoCo Warp backend (`physics.backend: warp`): one batch of rollouts as one batch of worlds.

The same interface and Outcome as the C backend (`simulation.Simulator`), so learning, planning
and evaluation do not change. Each rollout is a world of one `mujoco_warp` Data: its start state
(MuJoCo's full physics state), its controls, and its failure as data of that world (the stuck
joints' equality constraints switched on in `eq_active`, their angles in a per-world `eq_data`).
The physics runs in float32, so it agrees with the C backend within a tolerance, not bit for bit
(docs/scaling.md, "Running on a GPU"); on one device the same inputs give the same bytes.

On a CUDA device one physics step (control in, step, record out) is captured once as a CUDA
graph and replayed per step, so Python launches one graph per step, not hundreds of kernels; on
Warp's CPU device the same step runs plainly. The infeasibility flags mean what the C backend's
mean: touched an obstacle (the contact sensor), turned over (the pivot's up axis below the
horizon), diverged (a non-finite value or one beyond mjMAXVAL in qpos, qvel or qacc, where MuJoCo
C resets the data and warns).
"""

from __future__ import annotations

import collections
import copy

import mujoco
import numpy as np

import warp as wp  # the factory (modexp.backends) turns a missing package into one line

wp.config.log_level = wp.LOG_WARNING  # no "Module ... load" line per kernel on stdout
import mujoco_warp as mjw  # noqa: E402

from .simulation import STATE, Backend, Outcome  # noqa: E402

# Overflows that lose contacts or constraint rows: the world's physics is wrong, so the batch is
# rerun with twice the room. Reaching the solver's iteration limit is not one (C MuJoCo goes on too).
LOST = int(mjw.OverflowType.ALL) & ~int(mjw.OverflowType.ITERATIONS | mjw.OverflowType.LS_ITERATIONS)
MAX_GROWTH = 6  # doublings of the contact room before a batch is refused (64 x the first guess)
POOLS = 4  # batch sizes whose device buffers are kept (learning, planning, the last cut)
EQ_ACTIVE = int(mujoco.mjtState.mjSTATE_EQ_ACTIVE)


@wp.kernel
def _set_ctrl(step: wp.array(dtype=int), controls: wp.array3d(dtype=float), ctrl: wp.array2d(dtype=float)):
    world, actuator = wp.tid()
    ctrl[world, actuator] = controls[step[0], world, actuator]


MAXVAL = wp.constant(wp.float32(mujoco.mjMAXVAL))


@wp.func
def _bad(value: float) -> int:
    if not wp.isfinite(value) or wp.abs(value) > MAXVAL:
        return 1
    return 0


@wp.kernel
def _record(step: wp.array(dtype=int), state: wp.array2d(dtype=float), qpos: wp.array2d(dtype=float),
            qvel: wp.array2d(dtype=float), qacc: wp.array2d(dtype=float), sensordata: wp.array2d(dtype=float),
            contact: int, trajectory: wp.array3d(dtype=float), touched: wp.array(dtype=int),
            diverged: wp.array(dtype=int)):
    world = wp.tid()
    k = step[0]
    bad = int(0)
    for i in range(state.shape[1]):  # the full physics state: RRT-MP stops a robot at any step
        trajectory[k, world, i] = state[world, i]
    for i in range(qpos.shape[1]):
        bad = bad | _bad(qpos[world, i])
    for i in range(qvel.shape[1]):
        bad = bad | _bad(qvel[world, i]) | _bad(qacc[world, i])
    if bad:
        diverged[world] = 1
    if contact >= 0:
        if sensordata[world, contact] > 0.0:
            touched[world] = 1


@wp.kernel
def _advance(step: wp.array(dtype=int)):
    step[0] = step[0] + 1


def default_device() -> str:
    """The first CUDA device where there is one, Warp's CPU device otherwise."""
    wp.init()
    return "cuda:0" if wp.get_cuda_device_count() > 0 else "cpu"


class _Worlds:
    """Device buffers and the captured step of one batch size: allocating a Data of thousands
    of worlds and capturing its graph costs far more than a step, so they are kept."""

    def __init__(self, sim: "WarpSimulator", nworld: int, nstep: int):
        mjm, self.nworld, self.nstep, self.device = sim.model, nworld, nstep, sim.device
        with wp.ScopedDevice(self.device):
            self.m = copy.copy(sim.device_model)  # shares every array but eq_data, one row per world
            self.m.eq_data = wp.zeros((nworld, mjm.neq), dtype=sim.device_model.eq_data.dtype)
            self.d = mjw.make_data(mjm, nworld=nworld, nconmax=sim.nconmax, njmax=sim.njmax)
            self.start = wp.zeros((nworld, sim.nstate), dtype=float)
            self.eq_active = wp.zeros((nworld, mjm.neq), dtype=float)
            self.controls = wp.zeros((nstep, nworld, mjm.nu), dtype=float)
            self.state = wp.zeros((nworld, sim.nstate), dtype=float)
            self.trajectory = wp.zeros((nstep, nworld, sim.nstate), dtype=float)
            self.touched = wp.zeros(nworld, dtype=int)
            self.diverged = wp.zeros(nworld, dtype=int)
            self.step = wp.zeros(1, dtype=int)
        self.contact = -1 if sim._contact is None else int(sim._contact)
        self.graph = None
        if wp.get_device(self.device).is_cuda:
            with wp.ScopedDevice(self.device), wp.ScopedCapture() as capture:
                self._step()
            self.graph = capture.graph

    def _step(self):
        m, d = self.m, self.d
        wp.launch(_set_ctrl, dim=(self.nworld, m.nu), inputs=[self.step, self.controls], outputs=[d.ctrl])
        mjw.step(m, d)
        mjw.get_state(m, d, self.state, int(STATE))
        wp.launch(_record, dim=self.nworld,
                  inputs=[self.step, self.state, d.qpos, d.qvel, d.qacc, d.sensordata, self.contact],
                  outputs=[self.trajectory, self.touched, self.diverged])
        wp.launch(_advance, dim=1, inputs=[self.step])

    def run(self, states, controls, eq_active, eq_data):
        """(state trajectory without the start, touched, diverged, lost any) of the batch."""
        nstep = controls.shape[1]
        with wp.ScopedDevice(self.device):
            self.start.assign(states.astype(np.float32))
            self.eq_active.assign(eq_active.astype(np.float32))
            self.m.eq_data.assign(eq_data.astype(np.float32))
            padded = np.zeros((self.nstep, self.nworld, self.m.nu), dtype=np.float32)
            padded[:nstep] = controls.transpose(1, 0, 2)
            self.controls.assign(padded)
            mjw.reset_data(self.m, self.d)  # nothing of the last batch (warm start, contacts) carries over
            mjw.set_state(self.m, self.d, self.start, int(STATE))
            mjw.set_state(self.m, self.d, self.eq_active, EQ_ACTIVE)
            for array in (self.touched, self.diverged, self.step, self.d.overflow):
                array.zero_()
            for _ in range(nstep):
                if self.graph is None:
                    self._step()
                else:
                    wp.capture_launch(self.graph)
            trajectory = self.trajectory.numpy()[:nstep].transpose(1, 0, 2)
            lost = bool((self.d.overflow.numpy() & LOST).any())
            return trajectory.astype(float), self.touched.numpy() > 0, self.diverged.numpy() > 0, lost


class WarpSimulator(Backend):
    """The C Simulator's interface on MuJoCo Warp; `nthread` is accepted and unused (the worlds
    are the parallelism). `device`: a Warp device name, default the first GPU, else the CPU."""

    def __init__(self, model: mujoco.MjModel, nthread: int = 1, device: str | None = None):
        super().__init__(model)
        self.device = device or default_device()
        with wp.ScopedDevice(self.device):
            self.device_model = mjw.put_model(model)
        self.device_model.opt.warn_overflow = 0  # overflows are read back and handled, not printed
        self.device_model.opt.deterministic = True  # same inputs, same bytes, on a GPU too
        self._worlds: collections.OrderedDict[int, _Worlds] = collections.OrderedDict()
        # Room per world: a box on a plane makes at most 4 contacts, an elliptic contact of
        # condim 3 three constraint rows; joint limits and locks add one row each. Contacts are
        # pooled over the worlds, so this is an average, and a batch that overflows it reruns.
        robot_geoms = int((model.geom_bodyid > 0).sum())
        self.nconmax = 4 * robot_geoms + 8
        self._growth = 0

    @property
    def njmax(self) -> int:
        return 3 * self.nconmax + self.model.neq + self.model.njnt

    def close(self):
        self._worlds.clear()

    def _worlds_for(self, nworld: int, nstep: int) -> _Worlds:
        worlds = self._worlds.get(nworld)
        if worlds is None or worlds.nstep < nstep:
            worlds = _Worlds(self, nworld, max(nstep, worlds.nstep if worlds else 0))
            self._worlds[nworld] = worlds
        self._worlds.move_to_end(nworld)
        while len(self._worlds) > POOLS:
            self._worlds.popitem(last=False)
        return worlds

    def run(self, states: np.ndarray, controls: np.ndarray, failures) -> Outcome:
        """Roll out a batch. `failures` is one Failure for the whole batch or one per rollout."""
        states, controls, locks, failures = self._inputs(states, controls, failures)
        batch, nstep = controls.shape[0], controls.shape[1]
        eq_data = np.zeros((batch, self.model.neq, self.device_model.eq_data.dtype._length_))
        for k, failure in enumerate(failures):
            eq_data[k, :, :mujoco.mjNEQDATA] = self.model_for(failure).eq_data
        while True:
            trajectory, touched, diverged, lost = self._worlds_for(batch, nstep).run(states, controls, locks[:, 0],
                                                                                    eq_data)
            if not lost:
                break
            if self._growth == MAX_GROWTH:
                raise RuntimeError(f"MuJoCo Warp lost contacts with room for {self.nconmax} per world")
            self._growth += 1
            self.nconmax *= 2  # rerun with twice the room; results do not depend on the room
            self._worlds.clear()
        with np.errstate(invalid="ignore"):
            diverged |= ~(np.abs(states[:, 1:]) <= mujoco.mjMAXVAL).all(axis=1)  # C resets such a start at once
        return self._outcome(np.concatenate([states[:, None], trajectory], axis=1), touched, diverged)
