"""Many jobs' rollouts in one batch: the swarms of a shard's failure sets, or its RRT-MP trees.

A job is a generator that yields a `Request` (the rollouts it needs next) and is sent back
their `Outcome`; its return value is its result. `run` advances every live job by one
request per round and rolls out all of a round's requests in one call, so a shard of
failure sets fills the physics' batch as one big job would. Each rollout depends only on
its own start state, controls and failure, and each job keeps its own random generator,
so a job's result does not depend on which jobs share its batches: results are the same
for any shard size.
"""

from __future__ import annotations

from collections.abc import Generator
from dataclasses import dataclass

import numpy as np

from .failure import Failure


@dataclass
class Request:
    """Roll out each row of x (x^p) from `states` (one per row, or None: the start) with `failure`."""

    x: np.ndarray
    failure: Failure
    states: np.ndarray | None = None


Job = Generator[Request, object, object]


def run(learner, jobs: list[Job]) -> list:
    """Drive the jobs to their ends; returns their results in order."""
    results: list = [None] * len(jobs)
    waiting: dict[int, Request] = {}

    def advance(i: int, outcome) -> None:
        try:
            waiting[i] = jobs[i].send(outcome)
        except StopIteration as stop:
            waiting.pop(i, None)
            results[i] = stop.value

    for i in range(len(jobs)):
        advance(i, None)
    while waiting:
        live = sorted(waiting)
        requests = [waiting[i] for i in live]
        sizes = [len(r.x) for r in requests]
        starts = [np.broadcast_to(learner.start if r.states is None else r.states, (n, learner.start.size))
                  for r, n in zip(requests, sizes)]
        failures = [r.failure for r, n in zip(requests, sizes) for _ in range(n)]
        outcome = learner.simulate(np.concatenate([r.x for r in requests]), failures, np.concatenate(starts))
        ends = np.cumsum(sizes)
        for i, end, n in zip(live, ends, sizes):
            advance(i, outcome.rows(slice(end - n, end)))
    return results
