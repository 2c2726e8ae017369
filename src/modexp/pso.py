"""Particle Swarm Optimisation, the paper's rule (1) with Clerc-Kennedy constriction.

Rule (1) alone, v <- v + phi1 r1 (pbest - x) + phi2 r2 (gbest - x), lets velocities grow
without bound; the constriction form of Clerc & Kennedy (2002, IEEE TEC 6(1):58-73),
v <- chi v + chi c1 r1 (...) + chi c2 r2 (...) with chi = 0.7298, c1 = c2 = 2.05, is the
standard convergent version (here `inertia` = chi, `phi1` = chi c1, `phi2` = chi c2). A
velocity limit of a share of each parameter's range (Eberhart & Shi 2000) and absorbing
bounds (a particle leaving the box stops on its wall) keep particles in the search space.

The swarm is driven by ask/tell so the caller evaluates a whole swarm, or several swarms,
in one batch of rollouts. Costs are minimised; +inf marks an infeasible particle.
"""

from __future__ import annotations

import numpy as np


class PSO:
    def __init__(self, lo, hi, settings: dict, rng: np.random.Generator, start=None):
        self.lo, self.hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        self.rng = rng
        self.inertia, self.phi1, self.phi2 = settings["inertia"], settings["phi1"], settings["phi2"]
        n = settings["particles"]
        span = self.hi - self.lo
        self.vmax = settings["vmax"] * span
        self.x = rng.uniform(self.lo, self.hi, size=(n, self.lo.size))
        if start is not None:  # seed the swarm with known solutions (adaptation starts from the healthy one)
            start = np.clip(np.atleast_2d(start), self.lo, self.hi)[:n]
            self.x[: len(start)] = start
        self.v = rng.uniform(-self.vmax, self.vmax, size=self.x.shape)
        self.pbest = self.x.copy()
        self.pbest_cost = np.full(n, np.inf)
        self.best = self.x[0].copy()
        self.best_cost = np.inf
        self.history: list[float] = []
        self.evaluations = 0

    def ask(self) -> np.ndarray:
        return self.x.copy()

    def rescore(self, pbest_cost, best_cost: float) -> None:
        """Replace the remembered costs, for a cost that changed since they were measured (a
        cooperative swarm's context moved); positions and velocities stay."""
        self.pbest_cost = np.asarray(pbest_cost, dtype=float)
        self.best_cost = float(best_cost)

    def tell(self, cost) -> np.ndarray:
        """Record the swarm's costs, then move it by rule (1) with constriction; returns which
        particles improved their personal best."""
        cost = np.where(np.isnan(cost), np.inf, np.asarray(cost, dtype=float))
        self.evaluations += cost.size
        better = cost < self.pbest_cost
        self.pbest[better] = self.x[better]
        self.pbest_cost[better] = cost[better]
        k = int(np.argmin(self.pbest_cost))
        if self.pbest_cost[k] < self.best_cost or not np.isfinite(self.best_cost):
            self.best, self.best_cost = self.pbest[k].copy(), float(self.pbest_cost[k])
        self.history.append(self.best_cost)
        r1 = self.rng.random(self.x.shape)
        r2 = self.rng.random(self.x.shape)
        self.v = (self.inertia * self.v + self.phi1 * r1 * (self.pbest - self.x)
                  + self.phi2 * r2 * (self.best - self.x))
        self.v = np.clip(self.v, -self.vmax, self.vmax)
        moved = self.x + self.v
        outside = (moved < self.lo) | (moved > self.hi)
        self.x = np.clip(moved, self.lo, self.hi)
        self.v[outside] = 0.0
        return better


class CooperativePSO:
    """K swarms that optimise the K parts of one solution together under a joint cost
    (CPSO-S_K, van den Bergh & Engelbrecht 2004, IEEE TEC 8(3):225-239).

    One swarm of `particles` per part: a particle is scored by the joint cost of the context
    (every part's best so far) with its own part swapped in, so each swarm searches the
    dimension of one part instead of all K at once. The swarms are visited in order and a
    swarm's new best enters the context before the next swarm is scored. Each particle's
    outcome (what the joint cost needs of it, e.g. an end point; None when infeasible) is
    kept, so scoring in a changed context, personal bests included, needs no new simulation.
    """

    def __init__(self, lo, hi, parts: int, settings: dict, rngs, joint_cost):
        if len(rngs) != parts:
            raise ValueError(f"a cooperative swarm of {parts} parts needs {parts} random generators, not {len(rngs)}")
        self.swarms = [PSO(lo, hi, settings, rng) for rng in rngs]
        self.joint_cost = joint_cost  # list of K outcomes, None where a part has none -> cost
        self.n = settings["particles"]
        self.context: list = [None] * parts
        self.pbest_outcome = [[None] * self.n for _ in range(parts)]
        self.history: list[float] = []

    def _score(self, k: int, outcome) -> float:
        if outcome is None:
            return np.inf
        context = list(self.context)
        context[k] = outcome
        return float(self.joint_cost(context))

    def ask(self) -> np.ndarray:
        """Every swarm's particles, part 1's first: (K * particles, dim)."""
        return np.concatenate([s.ask() for s in self.swarms])

    def tell(self, outcomes) -> None:
        """Take the outcomes of ask()'s particles (not costs: the swarm scores them in context)."""
        for k, swarm in enumerate(self.swarms):
            mine = outcomes[k * self.n:(k + 1) * self.n]
            before = self._score(k, self.context[k])
            swarm.rescore([self._score(k, o) for o in self.pbest_outcome[k]], before)
            better = swarm.tell(np.array([self._score(k, o) for o in mine]))
            for j in np.flatnonzero(better):
                self.pbest_outcome[k][j] = mine[j]
            if swarm.best_cost < before:
                self.context[k] = self.pbest_outcome[k][int(np.argmin(swarm.pbest_cost))]
        # a part with no feasible outcome yet leaves the solution infeasible (the worst cost)
        complete = all(c is not None for c in self.context)
        self.history.append(float(self.joint_cost(self.context)) if complete else np.inf)

    @property
    def best(self) -> np.ndarray:
        return np.array([s.best for s in self.swarms])

    @property
    def best_cost(self) -> float:
        return self.history[-1] if self.history else np.inf

    @property
    def evaluations(self) -> int:
        return sum(s.evaluations for s in self.swarms)
