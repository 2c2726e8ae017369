"""The benchmarks' reference: one bare mujoco.rollout call of 80 random CPG settings (a PSO
iteration's batch) on precomputed controls, per model, the calls interleaved so that a
machine's drift hits every model alike. Imported by the benchmark scripts beside it."""

from __future__ import annotations

import time

import mujoco
import numpy as np
from mujoco import rollout

from modexp.simulation import CONTROL

BATCH = 80


def bare_rollouts(learner, models: dict, threads: int, repeats: int) -> tuple[dict, dict]:
    """Physics steps/s (median of `repeats` rounds after a warm-up round) and final states
    (BATCH, nstate) of each model of `models`, on the learner's start and CPG settings."""
    lo, hi = learner.bounds()
    x = np.random.default_rng(0).uniform(lo, hi, size=(BATCH, lo.size))
    controls = np.concatenate([learner.controls(x), np.zeros((BATCH, learner.nstep, learner.sim.model.neq))], axis=2)
    states = np.repeat(learner.start[None], BATCH, axis=0)
    times, ends = {name: [] for name in models}, {}
    with rollout.Rollout(nthread=threads if threads > 1 else 0) as pool:
        for _ in range(repeats + 1):
            for name, model in models.items():
                datas = [mujoco.MjData(model) for _ in range(threads)]
                t0 = time.perf_counter()
                state, _ = pool.rollout(model, datas, states, controls, control_spec=CONTROL)
                times[name].append(time.perf_counter() - t0)
                ends[name] = state[:, -1]
    return {name: BATCH * learner.nstep / np.median(t[1:]) for name, t in times.items()}, ends
