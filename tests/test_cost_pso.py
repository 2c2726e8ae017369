import numpy as np
import pytest

from modexp import cost
from modexp.pso import PSO

SETTINGS = {"particles": 20, "iterations": 100, "inertia": 0.7298, "phi1": 1.49618, "phi2": 1.49618, "vmax": 0.2}


def minimise(objective, lo, hi, settings, rng, start=None):
    """PSO on a batch objective f(X: (n, dim)) -> (n,), driven by ask/tell as the stages do."""
    swarm = PSO(lo, hi, settings, rng, start)
    for _ in range(settings["iterations"]):
        swarm.tell(objective(swarm.ask()))
    return swarm


def test_unit_square_has_hull_area_one():
    assert cost.hull_area([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]]) == pytest.approx(1.0)


@pytest.mark.parametrize("points", [[[0, 0], [1, 1]], [[0, 0], [1, 1], [2, 2]], [[1, 1]] * 4, []])
def test_degenerate_hulls_have_area_zero(points):
    assert cost.hull_area(points) == 0.0


def test_taskbased_cost_is_worst_when_a_primitive_is_infeasible():
    square = np.array([[[0, 0], [2, 0], [2, 2], [0, 2]]] * 2, dtype=float)
    ok = np.array([[True] * 4, [True, True, False, True]])
    assert cost.taskbased(square, ok).tolist() == [4.0, cost.WORST]


def test_progress_is_distance_gained_towards_the_virtual_goal():
    start = np.zeros(3)
    goal = cost.virtual_goal(start, np.pi / 2, "left", 100.0)  # heading +y, left is -x
    assert np.allclose(goal, [-100, 0, 0])
    end = np.array([[-2.0, 0, 0], [2.0, 0, 0], [0, 0, 0]])
    f = cost.progress(start, end, np.repeat(goal[None], 3, axis=0), np.array([True, True, True]))
    assert np.allclose(f, [2.0, -2.0, 0.0])


def sphere(x):
    return ((x - 0.7) ** 2).sum(axis=1)


def rosenbrock(x):
    return ((1 - x[:, :-1]) ** 2 + 100 * (x[:, 1:] - x[:, :-1] ** 2) ** 2).sum(axis=1)


def rastrigin(x):
    return 10 * x.shape[1] + (x ** 2 - 10 * np.cos(2 * np.pi * x)).sum(axis=1)


@pytest.mark.parametrize("f,dim,optimum,tol", [
    (sphere, 10, np.full(10, 0.7), 1e-3),
    (rosenbrock, 2, np.ones(2), 0.05),
    (rastrigin, 2, np.zeros(2), 0.05),
])
def test_pso_finds_known_optima(f, dim, optimum, tol):
    lo, hi = np.full(dim, -5.12), np.full(dim, 5.12)
    settings = dict(SETTINGS, iterations=300 if f is not sphere else 200)
    seen = []

    def recorded(x):
        cost = f(x)
        seen.append((x.copy(), cost))
        return cost

    swarm = minimise(recorded, lo, hi, settings, np.random.default_rng(7))
    assert np.abs(swarm.best - optimum).max() < tol
    assert swarm.best_cost == pytest.approx(f(optimum[None])[0], abs=1e-2)
    assert swarm.evaluations == settings["particles"] * settings["iterations"]
    xs, costs = np.concatenate([x for x, _ in seen]), np.concatenate([c for _, c in seen])
    assert swarm.best_cost == costs.min()  # the best is the best point it ever evaluated
    assert np.array_equal(swarm.best, xs[np.argmin(costs)])


def test_pso_stays_in_bounds_and_is_seeded():
    lo, hi = np.zeros(3), np.ones(3)
    f = lambda x: -x.sum(axis=1)  # optimum on the upper wall  # noqa: E731
    a = minimise(f, lo, hi, SETTINGS, np.random.default_rng(1))
    b = minimise(f, lo, hi, SETTINGS, np.random.default_rng(1))
    assert np.array_equal(a.best, b.best)
    assert (a.x >= lo).all() and (a.x <= hi).all()
    assert np.allclose(a.best, hi, atol=1e-6)


def test_infeasible_particles_never_become_best():
    lo, hi = np.full(2, -1.0), np.full(2, 1.0)
    f = lambda x: np.where(x[:, 0] > 0, np.inf, (x ** 2).sum(axis=1))  # noqa: E731
    swarm = minimise(f, lo, hi, SETTINGS, np.random.default_rng(2))
    assert swarm.best[0] <= 0 and np.isfinite(swarm.best_cost)


def in_corner(p):
    return p[0] < -0.5 and p[1] > 0.5


def square_hull(parts, iterations=60, seed=3, feasible=lambda k, p: not in_corner(p)):
    """K = 4 points in [-1, 1]^2 spread by the hull cost: the optimum is the square's corners (area 4),
    here with the corner region x < -0.5, y > 0.5 infeasible: the best four points then span 3.5."""
    from modexp.pso import CooperativePSO

    lo, hi = np.full(2, -1.0), np.full(2, 1.0)
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(parts)]
    swarm = CooperativePSO(lo, hi, parts, SETTINGS, rngs, lambda ends: -cost.known_hull(ends))
    n = SETTINGS["particles"]
    for _ in range(iterations):
        x = swarm.ask()
        swarm.tell([p if feasible(j // n, p) else None for j, p in enumerate(x)])
    return swarm


def test_cooperative_pso_solves_the_hull_problem_and_is_seeded():
    swarm = square_hull(4)
    # the corner (-1, 1) is infeasible: the best quadrilateral swaps it for (-0.5, 1) or (-1, 0.5)
    assert 3.49 < -swarm.best_cost <= 3.5 + 1e-9
    assert not any(in_corner(p) for p in swarm.best)
    assert -swarm.best_cost == pytest.approx(cost.hull_area(swarm.best))  # best_cost is the context's hull
    assert all(np.diff(swarm.history) <= 0)  # the context only improves
    assert swarm.evaluations == 4 * SETTINGS["particles"] * 60
    again = square_hull(4)
    assert np.array_equal(swarm.best, again.best) and swarm.history == again.history
    assert not np.array_equal(swarm.best, square_hull(4, seed=4).best)


def test_a_part_that_is_never_feasible_leaves_the_solution_infeasible():
    swarm = square_hull(4, iterations=5, feasible=lambda k, p: k != 2)
    assert swarm.history == [np.inf] * 5 and swarm.best_cost == np.inf


def test_cooperative_pso_needs_one_generator_per_part():
    from modexp.pso import CooperativePSO

    with pytest.raises(ValueError, match="4 parts needs 4 random generators"):
        CooperativePSO(np.zeros(2), np.ones(2), 4, SETTINGS, [np.random.default_rng(1)] * 2, cost.known_hull)


def test_cooperative_pso_beats_one_swarm_in_the_joint_space():
    """The two task-based learners on a known problem with the same point evaluations (4 x 20 x 30):
    a part is 28 parameters whose two halves' means are its end point, as 4m CPG parameters make
    one primitive's end point; one swarm in 4 x 28 dimensions spreads the 4 points much less."""
    from modexp.pso import CooperativePSO

    d = 28
    lo, hi = np.full(d, -1.0), np.full(d, 1.0)

    def end(part):
        return part.reshape(2, -1).mean(axis=1)

    single = PSO(np.tile(lo, 4), np.tile(hi, 4), SETTINGS, np.random.default_rng(3))
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(3).spawn(4)]
    split = CooperativePSO(lo, hi, 4, SETTINGS, rngs, lambda ends: -cost.known_hull(ends))
    for _ in range(30):
        single.tell(np.array([-cost.hull_area([end(q) for q in p.reshape(4, d)]) for p in single.ask()]))
        split.tell([end(p) for p in split.ask()])
    assert split.evaluations * 1 == single.evaluations * 4  # the same simulations, one per primitive
    assert -split.best_cost > 2 * -single.best_cost
