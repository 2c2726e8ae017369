"""The MuJoCo Warp backend against the C backend, on Warp's CPU device: small batches, short
horizons (a CPU-device step costs ~10 ms whatever the batch, docs/scaling.md, "Running on a GPU").

Agreement: float32 against float64 in contact-rich motion is not bit for bit. Over the smoke
config's tau (100 steps of 0.01 s) the end points of seeded healthy and broken rollouts agree within
AGREEMENT module sizes and the infeasibility flags are equal; a stuck joint stays within 0.01 rad
of its angle, as on the C backend.
"""

import json

import numpy as np
import pytest

from modexp import primitive
from modexp.config import ConfigError, check, robot_path
from modexp.failure import Failure
from modexp.primitive import Learner
from modexp.robot import load_robot
from modexp.backends import simulator
from modexp.simulation import DIVERGED, FEASIBLE, TOUCHED_OBSTACLE, TURNED_OVER

from test_simulation import infeasible_starts, random_x

# Module sizes: a quarter of the goal radius d_goal (1 module size), so a plan that reaches the
# goal on one backend ends within the goal region's margin on the other.
AGREEMENT = 0.25


def _warp():
    """The backend's module; the test is skipped only where MuJoCo Warp cannot be imported."""
    pytest.importorskip("mujoco_warp", reason="MuJoCo Warp is not installed: pip install -e '.[warp]'")
    from modexp import simulation_warp

    return simulation_warp


@pytest.fixture(scope="module")
def warp_lizard(lizard):
    sim = _warp().WarpSimulator(lizard.sim.model, device="cpu")
    yield sim
    sim.close()


@pytest.fixture(scope="module")
def warp_quadropod(quadropod):
    sim = _warp().WarpSimulator(quadropod.sim.model, device="cpu")
    yield sim
    sim.close()


@pytest.mark.parametrize("robot", ["lizard", "quadropod"])
def test_end_points_and_flags_agree_with_the_c_backend(robot, request):
    learner, sim = request.getfixturevalue(robot), request.getfixturevalue(f"warp_{robot}")
    x = random_x(learner, 6, seed=4)
    failures = [Failure(), Failure(), Failure(), Failure.at_start([1]), Failure.at_start([2, 5]), Failure.at_start([0])]
    controls = learner.controls(x)
    c, w = learner.sim.run(learner.start, controls, failures), sim.run(learner.start, controls, failures)
    assert w.pivot.shape == c.pivot.shape and w.joints.shape == c.joints.shape and w.end_state.shape == c.end_state.shape
    gap = np.linalg.norm(w.pivot[:, -1, :2] - c.pivot[:, -1, :2], axis=1) / learner.size
    assert gap.max() < AGREEMENT
    assert w.reason.tolist() == c.reason.tolist()
    moved = np.linalg.norm(c.pivot[:, -1, :2] - c.pivot[:, 0, :2], axis=1) / learner.size
    assert moved.max() > 4 * gap.max()  # the rollouts went somewhere: agreement is not both standing still


def test_stuck_joints_hold_their_angles(lizard, warp_lizard):
    x = random_x(lizard, 3)
    x[:, 0::4], x[:, 2::4] = 1.0, 4.0  # large, fast swings everywhere
    start = lizard.start.copy()
    start[1 + lizard.sim.joint_qpos[8]] = 0.4
    failures = [Failure.at_start([3, 7, 12]), Failure((8,), (0.4,)), Failure()]
    out = warp_lizard.run(start, lizard.controls(x, 40), failures)
    assert np.abs(out.joints[0, :, [3, 7, 12]]).max() < 0.01
    assert np.abs(out.joints[1, :, 8] - 0.4).max() < 0.01
    assert np.ptp(out.joints[2, :, 8]) > 0.1  # the same joint moves where it is not stuck


def test_infeasible_rollouts_are_flagged_like_the_c_backend(quadropod, warp_quadropod):
    states = infeasible_starts(quadropod)
    controls = quadropod.controls(np.repeat(random_x(quadropod, 1), 4, axis=0), 60)
    c = quadropod.sim.run(states, controls, Failure())
    with np.errstate(all="ignore"):
        w = warp_quadropod.run(states, controls, Failure())
    assert w.reason.tolist() == c.reason.tolist() == [FEASIBLE, TURNED_OVER, DIVERGED, TOUCHED_OBSTACLE]


def test_same_inputs_same_bytes_whatever_the_batch_and_the_contact_room(quadropod, warp_quadropod):
    x = random_x(quadropod, 4, seed=3)
    failures = [Failure.at_start([k]) for k in range(4)]
    controls = quadropod.controls(x, 30)
    a, b = warp_quadropod.run(quadropod.start, controls, failures), warp_quadropod.run(quadropod.start, controls, failures)
    assert np.array_equal(a.end_state, b.end_state) and np.array_equal(a.pivot, b.pivot)
    alone = warp_quadropod.run(quadropod.start, controls[2:3], failures[2])
    assert np.array_equal(alone.end_state[0], a.end_state[2])
    cramped = _warp().WarpSimulator(quadropod.sim.model, device="cpu")
    cramped.nconmax = 12  # contacts lost: the batch reruns with more room, to the same result
    again = cramped.run(quadropod.start, controls, failures)
    assert cramped.nconmax > 12 and np.array_equal(again.end_state, a.end_state)


def test_learning_runs_on_the_warp_backend(smoke_config):
    _warp()
    settings = dict(smoke_config, pso=dict(smoke_config["pso"], iterations=1),
                    physics=dict(smoke_config["physics"], backend="warp"))
    learner = Learner.build(load_robot(robot_path(settings, "quadropod")), settings)
    assert type(learner.sim).__name__ == "WarpSimulator"
    result = primitive.learn_predefined(learner, Failure(), primitive.seed_for(0, "warp"))
    again = primitive.learn_predefined(learner, Failure(), primitive.seed_for(0, "warp"))
    assert result["simulations"] == 4 * 4 + 4
    assert json.dumps(result) == json.dumps(again)  # same seed, same bytes
    learner.sim.close()


def test_warp_backend_without_the_extra_is_one_clear_error(monkeypatch, quadropod, smoke_config):
    import modexp.backends as backends

    monkeypatch.setattr(backends, "warp_installed", lambda: False)
    with pytest.raises(ValueError, match=r"pip install -e '\.\[warp\]'"):
        simulator(quadropod.sim.model, "warp")
    with pytest.raises(ConfigError, match=r"pip install -e '\.\[warp\]'"):
        check(dict(smoke_config, physics=dict(smoke_config["physics"], backend="warp")))
    with pytest.raises(ValueError, match="physics.backend: 'bullet' is not one of mujoco, warp"):
        simulator(quadropod.sim.model, "bullet")


def test_the_gpu_overlay_runs_the_paper_study_on_the_warp_backend():
    _warp()
    from conftest import load_config

    config = load_config("gpu.yaml")
    assert config["physics"]["backend"] == "warp" and config["pso"] == load_config()["pso"]
