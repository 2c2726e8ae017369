"""Issue 35: primitives learned from the planner's starts (primitives.start: chained) and the
planner's turned-over test on the whole robot (rrt.turned_over: robot)."""

import copy
import json

import mujoco
import numpy as np
import pytest

from modexp import lockstep, study
from modexp.failure import Failure
from modexp.primitive import Learner, _chained_scores, learn_predefined, learn_taskbased, predefined_costs, seed_for
from modexp.simulation import FEASIBLE, STATE, TURNED_OVER, Outcome, body_rotations, robot_bodies


class Toy(Learner):
    """A robot of pivot alone on a plane: x = (dx, flips[, dy]) moves it dx forward along its
    heading (and dy to the left) and, where `flips`, turns it over unless it starts from the
    rest pose; flips above 1 turn it over from anywhere."""

    def simulate(self, x, failure, states=None, steps=None):
        x = np.atleast_2d(x)
        states = np.array(np.broadcast_to(self.start if states is None else states, (len(x), self.start.size)))
        end = states.copy()
        end[:, 1] += x[:, 0] * self.size
        if x.shape[1] > 2:
            end[:, 2] += x[:, 2] * self.size
        moved = np.abs(states[:, 1:3] - self.start[1:3]).max(axis=1) > 1e-9
        reason = np.where(((x[:, 1] > 0) & moved) | (x[:, 1] > 1), TURNED_OVER, FEASIBLE)
        path = np.stack([states, end], axis=1)
        return Outcome(end_state=end, pivot=path[:, :, 1:4], heading=np.zeros(len(x)), joints=np.zeros((len(x), 2, 0)),
                       reason=reason, touched=np.zeros(len(x), bool), states=path)


def toy() -> Toy:
    start = np.zeros(8)
    start[3:5] = 0.1, 1.0  # pivot at height 1 module size, upright (w = 1)
    return Toy(None, {"module": {"size": 0.1}, "primitives": {"virtual_goal": 100.0}}, start)


def test_a_primitive_that_turns_the_robot_over_when_run_twice_scores_worse_chained():
    learner = toy()
    x = np.array([[3.0, 1.0], [2.0, 0.0]])  # A: 3 forward, turns over from anywhere but rest; B: 2, always
    rest = predefined_costs(learner, ["forward", "forward"], learner.simulate(x, Failure()))
    assert rest == pytest.approx([3.0, 2.0], abs=0.1)  # from rest A wins (the paper's rule)

    def chained(candidates):
        return lockstep.run(learner, [_chained_scores(learner, Failure(), x, candidates, ["forward"] * len(candidates))])[0]

    alone, _, simulations, _ = chained([(0, [0]), (1, [1])])  # each from rest and from its own end
    assert alone[0] == pytest.approx((3.0 + 0.0) / 2, abs=0.1)  # turned over from its end: no move from there
    assert alone[1] == pytest.approx(2.0, abs=0.1) and alone[1] > alone[0]  # B keeps its progress: chained, B wins
    assert simulations == 2 + 2
    in_set, _, _, _ = chained([(0, [0, 1]), (1, [0, 1])])  # ... and from the other primitive's end
    assert in_set[0] == pytest.approx(3.0 / 3, abs=0.1) and in_set[1] == pytest.approx(2.0, abs=0.1)
    x[0, 1] = 2.0  # A turns over from rest too: its own run from rest scores the paper's worst
    assert chained([(0, [0]), (1, [1])])[0][0] == -np.inf


def test_the_chained_hull_counts_an_infeasible_member_as_no_move_from_its_start():
    learner = toy()
    x = np.array([[2.0, 0.0, 0.0], [0.0, 0.0, 2.0], [-2.0, 0.0, -2.0]])  # end points from any start: hull 6

    def chained(candidates, whole=False):
        return lockstep.run(learner, [_chained_scores(learner, Failure(), x, candidates, None, whole)])[0][0]

    members = [0, 1, 2]
    assert chained([(k, members) for k in members]) == pytest.approx([6.0] * 3)
    x[2, 1] = 1.0  # the third turns over from every start but rest: there its end is the start's pivot, hull 2
    assert chained([(0, members)]) == pytest.approx([(6.0 + 2.0 + 2.0 + 2.0) / 4])
    x[2, 1], x[1, 1] = 0.0, 2.0  # the second turns over from rest too: no start of its own, no move from rest
    assert chained([(k, members) for k in members]) == pytest.approx([2.0, -np.inf, 2.0])
    assert chained([(0, members)], whole=True) == [-np.inf]  # a single swarm's particle is the whole set


@pytest.mark.parametrize("kind, method", [("predefined", None), ("taskbased", "cooperative"), ("taskbased", "single")])
def test_chained_learning_spends_the_stated_simulations(quadropod, smoke_config, kind, method):
    """The rollouts per PSO iteration that the docstring and the config reference state, with
    the settings a stage's job gets (the stage's own sections, as the CLI reads them)."""
    config = copy.deepcopy(smoke_config)
    config["primitives"]["start"] = "chained"
    if method:
        config["primitives"]["taskbased_learner"] = method
    learner = copy.copy(quadropod)
    learner.settings = json.loads(study.stage_settings(config, kind))
    learn = learn_predefined if kind == "predefined" else learn_taskbased
    result = learn(learner, Failure(), seed_for(1, "quadropod", "none", kind))
    n, iterations = learner.settings["pso"]["particles"], learner.settings["pso"]["iterations"]
    P = len(result["primitives"])
    per_iteration = {None: (P + P * n) * (1 + P), "cooperative": P * n * 2 * P + P + P * P, "single": n * (P + P * P)}
    assert result["simulations"] <= per_iteration[method] * iterations + P + P * P  # runs from an infeasible start are skipped
    assert result["start"] == "chained" and all(np.isfinite(p["chained_cost"]) or p["chained_cost"] == -np.inf
                                                 for p in result["primitives"])
    assert len(result["infeasible"]) == result["iterations"] == 1  # the smoke budget is less than one iteration's
    assert result == learn(learner, Failure(), seed_for(1, "quadropod", "none", kind))  # seeded
    learner.settings["primitives"]["chained_budget"] = "iterations"
    assert len(learn(learner, Failure(), seed_for(1, "quadropod", "none", kind))["infeasible"]) == iterations


@pytest.mark.parametrize("kind", ["predefined", "taskbased"])
def test_chained_learning_stays_within_the_paper_s_simulations(quadropod, smoke_config, kind):
    """chained_budget simulations: iterations while the next at its most and the result fit the
    rest learner's simulations for the set (P n iterations + P), here 4 x 10 x 30 + 4 = 1,204."""
    config = copy.deepcopy(smoke_config)
    config["primitives"]["start"] = "chained"
    config["pso"].update(particles=10, iterations=30)
    learner = copy.copy(quadropod)
    learner.settings = json.loads(study.stage_settings(config, kind))
    learn = learn_predefined if kind == "predefined" else learn_taskbased
    result = learn(learner, Failure(), seed_for(1, "quadropod", "none", kind))
    budget, most = 4 * 10 * 30 + 4, {"predefined": (4 + 40) * 5, "taskbased": 40 * 8 + 4 + 16}[kind]
    assert len(result["infeasible"]) == result["iterations"] and result["simulations"] <= budget
    # each iteration costs at most `most`, so the check lets at least this many run, and fewer than all
    assert (budget - 4 - 16) // most <= result["iterations"] < 30
    if kind == "taskbased":  # the result is one set: a primitive infeasible from rest leaves its chained hull the worst
        feasible = all(p["feasible"] for p in result["primitives"])
        assert np.isfinite(result["chained_hull"]) == feasible == np.isfinite(result["hull_area"])


def tipped(model: mujoco.MjModel, angle: float) -> np.ndarray:
    """The rest pose with the pivot's body turned by `angle` about its own hinge and the hinge
    turned back by as much: the pivot tips, what hangs on its rotor keeps its rest pose."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    root = robot_bodies(model)[0]
    hinge = next(j for j in range(model.njnt) if model.jnt_bodyid[j] == root + 1)
    turn = np.zeros(4)
    mujoco.mju_axisAngle2Quat(turn, data.xaxis[hinge], angle)
    free = model.jnt_qposadr[model.body_jntadr[root]]
    mujoco.mju_mulQuat(data.qpos[free + 3:free + 7], turn, data.qpos[free + 3:free + 7].copy())
    data.qpos[model.jnt_qposadr[hinge]] -= angle
    state = np.empty(mujoco.mj_stateSize(model, STATE))
    mujoco.mj_getState(model, data, state, STATE)
    return state


def test_the_whole_robot_test_tells_a_tipped_pivot_from_a_robot_upside_down(quadropod):
    sim, rest = quadropod.sim, quadropod.start
    tip = tipped(sim.model, np.radians(150))
    flip = rest.copy()
    flip[4:8] = 0.0, 1.0, 0.0, 0.0  # the whole robot turned 180 degrees about x, joints as at rest
    data = mujoco.MjData(sim.model)
    mujoco.mj_setState(sim.model, data, tip, STATE)
    mujoco.mj_kinematics(sim.model, data)  # the vectorised kinematics are MuJoCo's
    assert body_rotations(sim.model, tip[None])[0] == pytest.approx(
        data.xmat[robot_bodies(sim.model)].reshape(-1, 3, 3), abs=1e-9)
    assert sim.upright(rest, rest)[0] == pytest.approx(1.0)
    assert 0 < sim.upright(tip, rest)[0] < 1 and sim.upright(flip, rest)[0] == pytest.approx(-1.0)
    trajectory = np.stack([np.stack([rest, tip]), np.stack([rest, flip])])
    outcome = sim._outcome(trajectory, np.zeros(2, bool), np.zeros(2, bool))
    assert outcome.reason.tolist() == [TURNED_OVER, TURNED_OVER]  # the pivot test: both turned over
    assert sim.judged(outcome, rest, "pivot") is outcome
    assert sim.judged(outcome, rest, "robot").reason.tolist() == [FEASIBLE, TURNED_OVER]


def test_the_planner_judges_edges_by_the_chosen_test(quadropod, monkeypatch):
    """rrt.turned_over reaches the planner's edges: its tree holds only states the chosen test
    passes; with pivot the planner is as before the option."""
    from modexp.rrt_mp import plan

    settings = copy.deepcopy(quadropod.settings)
    x = np.array([np.ravel(np.c_[np.full(quadropod.m, 0.8), np.zeros(quadropod.m), np.full(quadropod.m, 3.0),
                                 np.linspace(0, 6, quadropod.m)])])
    tests = []
    judged = quadropod.sim.judged
    monkeypatch.setattr(quadropod.sim, "judged", lambda outcome, rest, test: tests.append(test) or judged(outcome, rest, test))
    runs = {}
    for test in ("pivot", "robot"):
        settings["rrt"]["turned_over"] = test
        runs[test] = plan(quadropod, x, Failure(), np.random.default_rng(3), settings)
        assert set(tests) == {test}
        tests.clear()
    settings["rrt"].pop("turned_over")
    before = plan(quadropod, x, Failure(), np.random.default_rng(3), settings)
    assert np.array(before.tree.pivots) == pytest.approx(np.array(runs["pivot"].tree.pivots))
    states = np.array(runs["robot"].tree.states)
    assert (quadropod.sim.upright(states, quadropod.start) >= 0).all()


def test_the_convergence_figure_draws_a_chained_history_as_the_chained_cost_over_its_swarms(monkeypatch):
    from modexp import figures

    drawn = []
    monkeypatch.setattr(figures, "save", lambda fig, png: drawn.append(fig))
    swarms = [[1.0, 2.0], [1.0, 4.0], [2.0, 2.0], [0.0, 4.0]]  # one history per cooperative swarm
    chained = {"robot": "lizard", "failure": "none", "kind": "taskbased", "start": "chained", "learner": "cooperative",
               "history": swarms,
               "infeasible": [0.5, 0.25], "primitives": []}
    rest = {"robot": "quadropod", "failure": "none", "kind": "taskbased", "history": [[1.0, 2.0]], "primitives": []}
    figures.convergence([chained, rest], "unused.png")
    (lizard, _, _), (quadropod, _, _) = np.reshape(drawn[0].axes, (2, 3))
    assert "chained hull" in lizard.get_ylabel() and "chained" not in quadropod.get_ylabel()
    assert [t.get_text() for t in lizard.get_legend().get_texts()] == ["none (cooperative)"]
    assert [t.get_text() for t in quadropod.get_legend().get_texts()] == ["none (single)"]  # a file without learner
    assert list(lizard.lines[0].get_ydata()) == [1.0, 3.0]  # the swarms' mean


def test_fig13_checks_a_plan_s_rest_with_the_planner_s_test(quadropod, monkeypatch):
    """A replanning run keeps the rest of its plan only where the planner would have: with
    rrt.turned_over its edges are judged by the same test."""
    from modexp.fig13 import rest_of_plan

    step = {"params": np.ravel(np.c_[np.full(quadropod.m, 0.8), np.zeros(quadropod.m), np.full(quadropod.m, 3.0),
                                     np.linspace(0, 6, quadropod.m)]).tolist(), "tau": quadropod.settings["cpg"]["tau"]}
    tests = []
    judged = quadropod.sim.judged
    monkeypatch.setattr(quadropod.sim, "judged", lambda outcome, rest, test: tests.append(test) or judged(outcome, rest, test))
    rrt = dict(quadropod.settings["rrt"], turned_over="robot", d_goal=0.01)
    kept, rollouts = rest_of_plan(quadropod, [step, step], Failure(), quadropod.start, np.array([100.0, 0.0]), rrt)
    assert kept is None and tests == ["robot"] * rollouts  # far from the goal: dropped, every step judged
    tests.clear()
    rrt.pop("turned_over")
    rest_of_plan(quadropod, [step], Failure(), quadropod.start, np.array([100.0, 0.0]), rrt)
    assert tests == ["pivot"]


@pytest.mark.parametrize("kind", ["predefined", "taskbased"])
def test_each_swarm_s_best_is_rescored_in_the_iteration_s_context(quadropod, smoke_config, monkeypatch, kind):
    """One swarm per primitive: a chained cost changes with the other swarms' bests, so every
    iteration each best takes its score in the new context (the context's own rows)."""
    from modexp import primitive
    from modexp.pso import PSO

    config = copy.deepcopy(smoke_config)
    config["primitives"].update(start="chained", chained_budget="iterations")
    config["pso"].update(particles=3, iterations=3)
    learner = copy.copy(quadropod)
    learner.settings = json.loads(study.stage_settings(config, kind))
    scored, rescored = [], []
    original, rescore = primitive._chained_scores, PSO.rescore

    def spy(*args, **kwargs):
        result = yield from original(*args, **kwargs)
        scored.append(result[0])
        return result

    monkeypatch.setattr(primitive, "_chained_scores", spy)
    monkeypatch.setattr(PSO, "rescore", lambda self, pbest, best: rescored.append(best) or rescore(self, pbest, best))
    (learn_predefined if kind == "predefined" else learn_taskbased)(learner, Failure(), seed_for(1, "quadropod", "none", kind))
    P, n = 4, 3
    assert len(scored) == 3 + 1 and len(rescored) == 3 * P  # three iterations, then the result
    for t, scores in enumerate(scored[:3]):
        assert rescored[t * P:(t + 1) * P] == pytest.approx(list(-scores[P * n:P * n + P]))
