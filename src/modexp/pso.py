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

    def tell(self, cost) -> None:
        """Record the swarm's costs, then move it by rule (1) with constriction."""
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
