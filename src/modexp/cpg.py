"""The sine CPG, a_i(t) = A_i sin(w_i t + phi_i) + O_i, and its parameter vector x^p.

x^p holds one (A_i, O_i, w_i, phi_i) row per joint, joint order = module index order, so
x^p.reshape(m, 4) gives the rows. The CPG is open loop in time: a primitive is a control
array computed up front, which is what lets a whole batch run in one rollout call.
"""

from __future__ import annotations

import numpy as np

PARAMETERS = ("amplitude", "offset", "frequency", "phase")


def bounds(m: int, cpg: dict) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds of x^p for m joints, from the config's cpg section."""
    lo = np.array([cpg[name][0] for name in PARAMETERS], dtype=float)
    hi = np.array([cpg[name][1] for name in PARAMETERS], dtype=float)
    return np.tile(lo, m), np.tile(hi, m)


def steps(cpg: dict, timestep: float) -> int:
    """Physics steps in one primitive of duration tau."""
    return int(round(cpg["tau"] / timestep))


def control(x: np.ndarray, nstep: int, timestep: float, limit: float) -> np.ndarray:
    """Control arrays (batch, steps, m) for a batch of parameter vectors (batch, 4m).

    Step k (k = 1..steps) commands the angle at t = k * timestep, so 0 < t <= tau as in
    Algorithm 1; commands are clipped to the joint range.
    """
    x = np.atleast_2d(np.asarray(x, dtype=float))
    rows = x.reshape(x.shape[0], -1, 4)
    amplitude, offset, frequency, phase = (rows[:, None, :, k] for k in range(4))
    t = (np.arange(1, nstep + 1) * timestep)[None, :, None]
    return np.clip(amplitude * np.sin(frequency * t + phase) + offset, -limit, limit)


def random(rng: np.random.Generator, count: int, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Uniform random CPG settings (the p_r expansions of RRT-MP, the PSO's start)."""
    return rng.uniform(lo, hi, size=(count, lo.size))
