"""The physics backends by name (config `physics.backend`), chosen here and nowhere else.

Each backend is a module with a `simulation.Backend` subclass; no backend imports this module,
so there is no import circle, and adding a backend is one module plus one branch below.
"""

from __future__ import annotations

import importlib.util

import mujoco

from .simulation import Simulator

BACKENDS = ("mujoco", "warp")
WARP_MISSING = "physics.backend warp needs MuJoCo Warp, which is not installed: pip install -e '.[warp]'"


def warp_installed() -> bool:
    """Whether the `warp` extra is installed (checked before a study starts, without importing it)."""
    return all(importlib.util.find_spec(name) is not None for name in ("warp", "mujoco_warp"))


def simulator(model: mujoco.MjModel, backend: str = "mujoco", nthread: int = 1):
    """The `physics.backend` simulator of a compiled model: MuJoCo's C rollout (default, float64,
    many threads) or MuJoCo Warp (float32, thousands of worlds on a GPU; the `warp` extra)."""
    if backend == "mujoco":
        return Simulator(model, nthread)
    if backend == "warp":
        if not warp_installed():
            raise ValueError(WARP_MISSING)
        from .simulation_warp import WarpSimulator  # imports Warp, which only this backend needs

        return WarpSimulator(model, nthread)
    raise ValueError(f"physics.backend: {backend!r} is not one of {', '.join(BACKENDS)}")
