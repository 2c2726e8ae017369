import copy

import numpy as np
import pytest

from modexp import lockstep
from modexp.failure import Failure
from modexp.rrt_mp import grow, plan, replay


def primitives(learner, seed=4):
    lo, hi = learner.bounds()
    x = np.random.default_rng(seed).uniform(lo, hi, size=(4, lo.size))
    x[:, 0::4] = 0.8  # clear motions
    return x


def settings_with(learner, **rrt):
    s = copy.deepcopy(learner.settings)
    s["rrt"].update(rrt)
    return s


@pytest.fixture()
def near_goal(quadropod):
    """A goal a few module sizes away, so short runs reach it."""
    s = settings_with(quadropod, k_max=100, p_random=0.3, goal_bias=0.3)
    s["scene"]["goal"] = {"x": -2.0, "y": 1.5}
    return s


def test_replayed_plan_reproduces_its_end_pose(quadropod, near_goal):
    failure = Failure.at_start([3])
    result = plan(quadropod, primitives(quadropod), failure, np.random.default_rng(0), near_goal)
    assert result.success and len(result.plan_nodes) > 2
    steps = result.plan(["a", "b", "c", "d"])
    end = replay(quadropod, steps, failure)
    assert np.allclose(end, result.tree.pivots[result.goal_node], atol=1e-9)
    assert np.allclose(end, steps[-1]["pivot"], atol=1e-4)


def test_cache_on_and_off_give_identical_plans(quadropod, near_goal):
    runs = {}
    for cache in (True, False):
        s = copy.deepcopy(near_goal)
        s["rrt"]["cache"] = cache
        runs[cache] = plan(quadropod, primitives(quadropod), Failure(), np.random.default_rng(5), s)
    on, off = runs[True], runs[False]
    assert on.plan_nodes == off.plan_nodes and on.iterations == off.iterations
    assert np.array_equal(np.array(on.tree.pivots), np.array(off.tree.pivots))
    assert on.cache_hits > 0 and off.cache_hits == 0
    assert on.simulations + on.cache_hits == off.simulations


def test_start_inside_the_goal_region_gives_a_one_node_plan(quadropod):
    s = copy.deepcopy(quadropod.settings)
    start = quadropod.start_pivot()
    s["scene"]["goal"] = {"x": float(start[0]) + 0.3, "y": float(start[1])}
    result = plan(quadropod, primitives(quadropod), Failure(), np.random.default_rng(0), s)
    assert result.success and result.iterations == 0 and result.plan_nodes == [0]
    assert result.simulations == 0 and result.plan(["a"] * 4) == []


def test_unreachable_goal_fails_after_k_max_iterations(quadropod):
    s = settings_with(quadropod, k_max=6)
    s["scene"]["goal"] = {"x": 500.0, "y": 500.0}
    result = plan(quadropod, primitives(quadropod), Failure(), np.random.default_rng(0), s)
    assert not result.success and result.iterations == 6
    assert len(result.tree.states) <= 7 and result.distance > 400


def test_no_infeasible_expansion_enters_the_tree(quadropod):
    # start right in front of the wall, so many expansions touch it
    s = settings_with(quadropod, k_max=25, p_random=0.3)
    wall = s["scene"]["obstacles"][0]
    s["scene"]["goal"] = {"x": wall["x"] + 3.0, "y": 0.0}
    start = quadropod.start.copy()
    start[1] = (wall["x"] - wall["length"] / 2 - 3.0) * quadropod.size
    seen = []
    original = quadropod.simulate

    def spy(x, failure, states=None, steps=None):
        out = original(x, failure, states, steps)
        seen.append(out)
        return out

    quadropod.simulate = spy
    try:
        result = plan(quadropod, primitives(quadropod), Failure(), np.random.default_rng(1), s, start=start)
    finally:
        del quadropod.simulate
    infeasible = [o.end_state[k] for o in seen for k in np.flatnonzero(~o.feasible)]
    feasible = [o.end_state[k] for o in seen for k in np.flatnonzero(o.feasible)]
    assert infeasible, "the scene should produce infeasible expansions"
    assert len(result.tree.states) > 3 and len(infeasible) > 3
    for state in result.tree.states[1:]:
        assert any(np.array_equal(state, f) for f in feasible)
        assert not any(np.array_equal(state, f) for f in infeasible)


def test_goal_on_the_path_cuts_the_last_primitive_where_it_enters_the_goal(quadropod):
    x = primitives(quadropod)[:1]
    path = quadropod.simulate(x, Failure()).pivot[0, :, :2] / quadropod.size
    middle = quadropod.nstep // 2
    assert np.linalg.norm(path[-1] - path[middle]) > 0.6, "the primitive should move on past the goal"
    s = settings_with(quadropod, k_max=1, goal_bias=1.0, p_random=0.0, d_goal=0.3)
    s["scene"]["goal"] = {"x": float(path[middle, 0]), "y": float(path[middle, 1])}
    result = plan(quadropod, x, Failure(), np.random.default_rng(0), s)
    assert result.success and result.iterations == 1 and result.distance < 0.3
    entry = int(np.flatnonzero(np.linalg.norm(path - path[middle], axis=1) < 0.3)[0])  # first step inside
    assert 0 < entry <= middle
    (step,) = result.plan(["a"])
    assert step["tau"] == pytest.approx(entry * quadropod.sim.model.opt.timestep)
    assert np.array_equal(result.tree.pivots[result.goal_node], path[entry])
    assert np.allclose(replay(quadropod, [step], Failure()), result.tree.pivots[result.goal_node], atol=1e-9)
    s["rrt"]["goal_on_path"] = False  # the paper's check: only where the primitive ends
    assert not plan(quadropod, x, Failure(), np.random.default_rng(0), s).success


def test_trees_grown_in_lockstep_give_the_plans_of_one_tree_at_a_time(quadropod, near_goal):
    """A shard's runs share batches; each run's plan must not depend on which others share them."""
    runs = [(Failure(), 5), (Failure.at_start([3]), 0), (Failure.at_start([1, 6]), 2)]
    alone = [plan(quadropod, primitives(quadropod), f, np.random.default_rng(seed), near_goal) for f, seed in runs]
    together = lockstep.run(quadropod, [grow(quadropod, primitives(quadropod), f, np.random.default_rng(seed), near_goal)
                                        for f, seed in runs])
    assert any(r.success for r in alone) and len({r.iterations for r in alone}) > 1
    for one, shared in zip(alone, together):
        assert (one.success, one.iterations, one.simulations, one.cache_hits) == \
            (shared.success, shared.iterations, shared.simulations, shared.cache_hits)
        assert one.plan_nodes == shared.plan_nodes and one.tree.parent == shared.tree.parent
        assert np.array_equal(np.array(one.tree.pivots), np.array(shared.tree.pivots))


def _at_k_max(result):
    """What a run reports at K_max: everything but reached_at and the extension's cost."""
    return (result.success, result.iterations, result.goal_node, result.distance, result.simulations,
            result.cache_hits, result.plan_nodes, result.tree.to_json(), len(result.tree.states))


def test_the_extension_past_k_max_leaves_every_run_as_it_was_at_k_max(quadropod, near_goal):
    """Runs that reach the goal by K_max and runs that miss it give the same results at K_max
    with and without the extension; the missed ones record where they got there later."""
    k_max = 30
    seen = {"reached": 0, "reached later": 0}
    for seed in range(8):
        runs = {}
        for k_extended in (k_max, 60):
            s = settings_with(quadropod, k_max=k_max, k_extended=k_extended, p_random=0.3, goal_bias=0.3)
            s["scene"] = near_goal["scene"]
            runs[k_extended] = plan(quadropod, primitives(quadropod), Failure(), np.random.default_rng(seed), s)
        plain, extended = runs[k_max], runs[60]
        assert _at_k_max(plain) == _at_k_max(extended)
        assert plain.extension_simulations == 0
        if plain.success:
            seen["reached"] += 1
            assert plain.reached_at == extended.reached_at == plain.iterations <= k_max
            assert extended.extension_simulations == 0
        else:
            assert plain.reached_at is None and plain.iterations == k_max
            if extended.reached_at is not None:
                seen["reached later"] += 1
                assert k_max < extended.reached_at <= 60 and extended.extension_simulations > 0
    assert seen["reached"] and seen["reached later"]  # both kinds of run were checked


def test_k_extended_below_k_max_is_refused_in_one_line():
    from modexp.config import ConfigError

    from conftest import load_config

    with pytest.raises(ConfigError, match="rrt.k_extended: 5 is below rrt.k_max 150"):
        load_config({"rrt": {"k_extended": 5}})
