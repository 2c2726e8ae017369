import numpy as np

from modexp import cost
from modexp.failure import Failure
from modexp.simulation import DIVERGED, FEASIBLE, TOUCHED_OBSTACLE, TURNED_OVER

from conftest import build_learner


def random_x(learner, n, seed=0):
    lo, hi = learner.bounds()
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, lo.size))


def test_stuck_joint_holds_its_angle_while_the_others_move(lizard):
    x = random_x(lizard, 6)
    x[:, 0::4], x[:, 2::4] = 1.0, 4.0  # large, fast swings everywhere
    failure = Failure.at_start([3, 7, 12])  # modules whose qpos slots are not their indices
    out = lizard.simulate(x, failure)
    stuck = out.joints[:, :, [3, 7, 12]]
    assert np.abs(stuck).max() < 0.01
    free = [j for j in range(lizard.m) if j not in failure.joints]
    swing = np.ptp(out.joints[:, :, free], axis=1)
    assert swing.min() > 0.1 and swing.mean() > 0.5


def test_stuck_at_a_non_zero_angle(lizard):
    start = lizard.start.copy()
    start[1 + lizard.sim.joint_qpos[8]] = 0.4
    failure = Failure((8,), (0.4,))
    out = lizard.sim.run(start, lizard.controls(random_x(lizard, 3)), failure)
    assert np.abs(out.joints[:, :, 8] - 0.4).max() < 0.01


def test_one_batch_mixes_failure_sets(quadropod):
    x = random_x(quadropod, 2)
    healthy, broken = Failure(), Failure.at_start([1])
    mixed = quadropod.sim.run(quadropod.start, quadropod.controls(x), [healthy, broken])
    alone = [quadropod.simulate(x[k:k + 1], f) for k, f in enumerate((healthy, broken))]
    assert np.array_equal(mixed.end_state[0], alone[0].end_state[0])
    assert np.array_equal(mixed.end_state[1], alone[1].end_state[0])


def test_rollouts_are_bit_identical_at_one_and_two_threads(smoke_config):
    one = build_learner(smoke_config, "quadropod", threads=1)
    two = build_learner(smoke_config, "quadropod", threads=2)
    x = random_x(one, 16, seed=3)
    failures = [Failure.at_start([k % 9]) for k in range(16)]
    a = one.sim.run(one.start, one.controls(x), failures)
    b = two.sim.run(two.start, two.controls(x), failures)
    b2 = two.sim.run(two.start, two.controls(x[::-1]), failures[::-1])  # thread data reused in another order
    assert np.array_equal(a.end_state, b.end_state)
    assert np.array_equal(a.end_state[::-1], b2.end_state)
    one.sim.close(), two.sim.close()


def infeasible_starts(learner) -> np.ndarray:
    """Start states whose rollouts are feasible, turn over, diverge and touch the wall (in that
    order), for the infeasibility flags of every backend."""
    upside_down = learner.start.copy()
    upside_down[4:8] = [0, 1, 0, 0]  # rotated 180 degrees about x
    upside_down[3] += 0.1
    diverging = learner.start.copy()
    diverging[1 + learner.sim.model.nq:] = 1e30  # absurd velocities
    near_wall = learner.start.copy()
    wall = learner.settings["scene"]["obstacles"][0]
    near_wall[1] = (wall["x"] - wall["length"] / 2 - 1.2) * learner.size  # the front leg reaches into the wall
    return np.stack([learner.start, upside_down, diverging, near_wall])


def test_infeasible_rollouts_are_flagged_and_get_the_worst_cost(quadropod):
    x = random_x(quadropod, 1)
    size = quadropod.size
    out = quadropod.sim.run(infeasible_starts(quadropod), quadropod.controls(np.repeat(x, 4, axis=0)), Failure())
    assert out.reason.tolist() == [FEASIBLE, TURNED_OVER, DIVERGED, TOUCHED_OBSTACLE]
    start = quadropod.start_pivot()
    goal = np.repeat(cost.virtual_goal(start, 0.0, "forward", 100.0)[None], 4, axis=0)
    f = cost.progress(start, out.pivot[:, -1] / size, goal, out.feasible)
    assert np.isfinite(f[0]) and (f[1:] == cost.WORST).all()
