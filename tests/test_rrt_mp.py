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
            result.cache_hits, result.plan_nodes, result.tree.to_json(), len(result.tree.states),
            result.idle_iterations, result.closest)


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


def test_blocked_tells_a_line_through_the_wall_from_one_round_it():
    from modexp.rrt_mp import blocked

    wall = [{"x": 10.0, "y": 0.0, "length": 1.0, "width": 6.0}]
    assert blocked([(0, 0), (16, 0)], wall)  # the study's goal is behind the wall
    assert not blocked([(0, 0), (10, 4), (16, 0)], wall)  # round it
    assert blocked([(0, 0), (10, 2.5), (16, 0)], wall)  # a corner cut
    assert not blocked([(0, 0)], wall)


def _wall_run(learner, exhausted, cache=True, rng=None):
    """A start in front of the wall: many expansions touch it, nodes get exhausted, iterations idle."""
    s = settings_with(learner, k_max=25, k_extended=40, p_random=0.3, exhausted=exhausted, cache=cache)
    wall = s["scene"]["obstacles"][0]
    s["scene"]["goal"] = {"x": wall["x"] + 3.0, "y": 0.0}
    start = learner.start.copy()
    start[1] = (wall["x"] - wall["length"] / 2 - 3.0) * learner.size
    rng = np.random.default_rng(1) if rng is None else rng
    return plan(learner, primitives(learner), Failure(), rng, s, start=start)


def test_keep_plans_as_the_planner_before_the_exhausted_option(quadropod, near_goal):
    """rrt.exhausted = keep is today's planner: values recorded from it before the option."""
    result = _wall_run(quadropod, "keep")
    assert (result.success, result.iterations, result.simulations, result.cache_hits, result.reached_at,
            result.extension_simulations, result.goal_node) == (False, 25, 55, 45, None, 24, 11)
    assert result.tree.parent == [-1, 0, 0, 1, 0, 2, 0, 5, 2, 7, 8, 7]
    assert result.tree.primitive == [-1, 3, 1, 0, 2, -1, 0, 3, -1, -1, 0, -1]
    assert result.distance == pytest.approx(5.635094, abs=1e-5)
    assert result.idle_iterations == 14 == result.iterations - (len(result.tree.states) - 1)
    s = copy.deepcopy(near_goal)
    s["rrt"]["exhausted"] = "keep"
    result = plan(quadropod, primitives(quadropod), Failure(), np.random.default_rng(5), s)
    assert (result.success, result.iterations, result.simulations, result.cache_hits) == (True, 37, 130, 18)
    assert result.tree.parent == [-1, 0, 1, 2, 0, 3, 0, 5, 7, 6, 9, 8, 11, 12, 10, 13, 15, 16, 17, 7, 18, 14, 21, 17,
                                  22, 24, 5, 18, 25, 18, 18, 30, 31, 32, 33, 22, 5, 25]
    assert result.distance == pytest.approx(0.997413, abs=1e-5) and result.idle_iterations == 0


def test_skip_gives_identical_plans_with_the_cache_on_and_off(quadropod):
    rngs = {}
    runs = {}
    for exhausted, cache in (("skip", True), ("skip", False), ("keep", True)):
        rngs[exhausted, cache] = np.random.default_rng(1)
        runs[exhausted, cache] = _wall_run(quadropod, exhausted, cache, rngs[exhausted, cache])
    on, off, keep = runs["skip", True], runs["skip", False], runs["keep", True]
    assert on.tree.parent != keep.tree.parent, "skip should change this run's tree"
    assert _at_k_max(on)[:4] == _at_k_max(off)[:4] and _at_k_max(on)[6:] == _at_k_max(off)[6:]
    assert np.array_equal(np.array(on.tree.pivots), np.array(off.tree.pivots))
    assert on.reached_at == off.reached_at and on.tree.primitive == off.tree.primitive
    assert on.cache_hits > 0 and off.cache_hits == 0 and on.simulations + on.cache_hits == off.simulations
    assert on.idle_iterations < keep.idle_iterations  # fewer iterations spent on exhausted nodes
    # the random draws do not depend on which node is chosen: both ran to k_extended
    assert on.reached_at is None and keep.reached_at is None
    assert rngs["skip", True].bit_generator.state == rngs["keep", True].bit_generator.state


def _spied(learner, infeasible, seen):
    """learner.simulate, with every rollout of the `infeasible` rows of x turned over; records
    each batch's start states."""
    from modexp.simulation import TURNED_OVER

    original = learner.simulate

    def spy(x, failure, states=None, steps=None):
        out = original(x, failure, states, steps)
        seen.append(np.array(states, copy=True))
        for bad in infeasible:
            out.reason[np.all(x == bad, axis=1)] = TURNED_OVER
        return out

    return spy


def test_an_exhausted_node_nearest_the_goal_is_passed_by_for_the_next_nearest(quadropod):
    """Primitive 0 moves away from the goal, primitive 1 is infeasible: after iteration 1 the
    start, nearest the goal, has nothing left, and skip expands the next-nearest node."""
    x = primitives(quadropod)[:2]
    path = quadropod.simulate(x[:1], Failure()).pivot[0, :, :2] / quadropod.size
    away = (path[-1] - path[0]) / np.linalg.norm(path[-1] - path[0])
    goal = path[0] - 3.0 * away
    results = {}
    for exhausted in ("skip", "keep"):
        s = settings_with(quadropod, k_max=3, k_extended=3, goal_bias=1.0, p_random=0.0, exhausted=exhausted)
        s["scene"]["goal"] = {"x": float(goal[0]), "y": float(goal[1])}
        seen = []
        quadropod.simulate = _spied(quadropod, [x[1]], seen)
        try:
            result = plan(quadropod, x, Failure(), np.random.default_rng(0), s)
        finally:
            del quadropod.simulate
        tree = result.tree
        distance = np.linalg.norm(np.array(tree.pivots) - goal, axis=1)
        assert tree.parent[:2] == [-1, 0] and distance[0] < distance[1]  # the start is nearest the goal
        results[exhausted] = (result, seen)
    (skip, seen), (keep, seen_keep) = results["skip"], results["keep"]
    assert skip.tree.parent == [-1, 0, 1, 2] and skip.idle_iterations == 0
    assert np.array_equal(seen[1][0], skip.tree.states[1])  # iteration 2 expanded node 1
    assert keep.tree.parent == [-1, 0] and keep.idle_iterations == 2  # keep: the start, again and again
    assert all(np.array_equal(starts[0], keep.tree.states[0]) for starts in seen_keep)


def test_when_every_node_is_exhausted_the_iteration_goes_on_as_keep(quadropod):
    x = primitives(quadropod)[:2]
    runs = {}
    for exhausted in ("skip", "keep"):
        s = settings_with(quadropod, k_max=4, k_extended=4, p_random=0.0, exhausted=exhausted)
        quadropod.simulate = _spied(quadropod, list(x), [])
        try:
            runs[exhausted] = plan(quadropod, x, Failure(), np.random.default_rng(0), s)
        finally:
            del quadropod.simulate
    skip, keep = runs["skip"], runs["keep"]
    assert len(skip.tree.states) == 1 and skip.idle_iterations == skip.iterations == 4
    assert _at_k_max(skip) == _at_k_max(keep)


def test_closest_is_the_trees_closest_approach_where_the_goal_test_looks(quadropod):
    """A goal beside the primitive's path, just outside d_goal: the run misses it, and with
    goal_on_path its closest approach is along the edge, nearer than either node."""
    x = primitives(quadropod)[:1]
    path = quadropod.simulate(x, Failure()).pivot[0, :, :2] / quadropod.size
    middle = quadropod.nstep // 2
    along = path[middle + 1] - path[middle - 1]
    side = np.array([-along[1], along[0]]) / np.linalg.norm(along)
    goal = path[middle] + 0.5 * side
    gap = np.linalg.norm(path - goal, axis=1)
    assert gap.min() > 0.3 and gap.min() < min(gap[0], gap[-1]) - 0.1
    for on_path in (True, False):
        s = settings_with(quadropod, k_max=1, k_extended=1, goal_bias=1.0, p_random=0.0, d_goal=0.3,
                          goal_on_path=on_path)
        s["scene"]["goal"] = {"x": float(goal[0]), "y": float(goal[1])}
        result = plan(quadropod, x, Failure(), np.random.default_rng(0), s)
        assert not result.success and len(result.tree.states) == 2 and result.idle_iterations == 0
        assert result.distance == pytest.approx(min(gap[0], gap[-1]))
        assert result.closest == pytest.approx(gap.min() if on_path else result.distance)
    s["rrt"].update(d_goal=0.6, goal_on_path=True)  # now the path enters the goal: success, closest below d_goal
    result = plan(quadropod, x, Failure(), np.random.default_rng(0), s)
    assert result.success and result.closest < 0.6 and result.closest <= result.distance


def test_the_trial_table_has_idle_iterations_and_closest(quadropod):
    from modexp.evaluation import TRIAL_COLUMNS, evaluate

    x = primitives(quadropod)
    primitives_json = {"kind": "predefined", "robot": "quadropod",
                       "primitives": [{"name": f"p{k}", "params": row.reshape(-1, 4).tolist()} for k, row in enumerate(x)]}
    ((table, plans, tree),) = evaluate(quadropod, "quadropod", "r", [(Failure.at_start([3]), primitives_json)])
    assert list(table.columns) == TRIAL_COLUMNS and len(table) == quadropod.settings["rrt"]["runs"]
    assert (table.idle_iterations == table.iterations - (table.tree_size - 1)).all()
    assert (table.closest <= table.distance + 1e-12).all()
    assert ((table.closest < quadropod.settings["rrt"]["d_goal"]) == table.success).all()


def test_an_unknown_exhausted_choice_is_refused_naming_the_key():
    from modexp.config import ConfigError

    from conftest import load_config

    assert load_config()["rrt"]["exhausted"] == "skip"
    with pytest.raises(ConfigError, match="rrt.exhausted"):
        load_config({"rrt": {"exhausted": "never"}})
