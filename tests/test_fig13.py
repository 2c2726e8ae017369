"""Fig. 13: plans executed on the physical robots, open loop and with replanning (modexp.fig13)."""

import copy
import json
import math
import subprocess
import sys

import numpy as np
import pytest
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from conftest import ROOT, SCHEMA, build_learner, snakemake
from modexp import fig13, realitygap
from modexp.config import ConfigError
from modexp.io import write_json
from modexp.model import model_xml
from modexp.robot import load_robot
from modexp.config import robot_path
from modexp.failure import Failure
from modexp.primitive import learn_predefined
from modexp.simulation import yaw

EXACT = {k: 0.0 for k in ("mass", "friction", "kp", "force_limit", "delay", "control_noise", "measurement_noise")}


@pytest.fixture(scope="module")
def tiny(smoke_config, tmp_path_factory):
    """The smoke config with a tiny Fig. 13, the Quadropod's scene and open floor as model files,
    and its predefined primitives of the smoke budget (the planner needs no good ones)."""
    settings = copy.deepcopy(smoke_config)
    settings["fig13"].update(gaps=[1, 4], runs=2, robots=2, max_primitives=2,
                             cases=[{"robot": "quadropod", "strategy": "r", "broken": "none"}])
    settings["rrt"]["k_max"] = 6
    folder = tmp_path_factory.mktemp("fig13")
    robot = load_robot(robot_path(settings, "quadropod"))
    floor = copy.deepcopy(settings)
    floor["scene"]["obstacles"] = []
    (folder / "scene.xml").write_text(model_xml(robot, settings))
    (folder / "model.xml").write_text(model_xml(robot, floor))
    learner = build_learner(settings, "quadropod")
    primitives = dict(learn_predefined(learner, Failure(), np.random.SeedSequence(3)), robot="quadropod")
    learner.sim.close()
    write_json(folder / "predefined.json", primitives)
    return settings, folder, primitives


def inputs(settings, folder, primitives):
    return [(case, str(folder / ("model.xml" if case.scene == fig13.TASK else "scene.xml")), primitives)
            for case in fig13.cases(settings)]


def test_a_measured_pose_moves_the_predicted_state_in_the_plane(quadropod):
    outcome = quadropod.simulate(np.random.default_rng(0).uniform(*quadropod.bounds(), size=(1, 4 * quadropod.m)),
                                 Failure())
    state = outcome.states[0, 20]  # mid-primitive: the robot moves
    nq = quadropod.sim.model.nq
    pose = np.array([3.0, -2.0, 1.0])
    moved = fig13.at_pose(quadropod, state, pose)
    assert np.allclose(moved[1:3] / quadropod.size, pose[:2]) and math.isclose(float(yaw(moved[4:8])), 1.0)
    assert moved[3] == state[3] and np.isclose(np.linalg.norm(moved[4:8]), 1.0)  # height kept, a unit quaternion
    assert np.array_equal(moved[8:1 + nq], state[8:1 + nq])  # every joint angle kept
    v, w = slice(1 + nq, 4 + nq), slice(4 + nq, 7 + nq)
    assert np.isclose(np.linalg.norm(moved[v]), np.linalg.norm(state[v])) and moved[v][2] == state[v][2]
    assert np.array_equal(moved[w], state[w]) and np.array_equal(moved[7 + nq:], state[7 + nq:])
    here = np.r_[state[1:3] / quadropod.size, yaw(state[4:8])]
    assert np.allclose(fig13.at_pose(quadropod, state, here), state)  # measured where predicted: unchanged


def test_commands_left_in_the_delay_line_reach_the_next_primitive(quadropod):
    """A primitive sent in two parts acts as the whole sent at once; at the start the servos hold 0."""
    delay = dict(EXACT, delay=0.05)
    sent = quadropod.controls(np.random.default_rng(1).uniform(*quadropod.bounds(), size=(1, 4 * quadropod.m)))
    whole, _ = realitygap.servo_commands(quadropod, sent, delay, np.random.default_rng(0))
    first, pending = realitygap.servo_commands(quadropod, sent[:, :30], delay, np.random.default_rng(0))
    second, _ = realitygap.servo_commands(quadropod, sent[:, 30:], delay, np.random.default_rng(0), pending)
    assert np.array_equal(np.concatenate([first, second], axis=1), whole)
    assert (whole[:, :5] == 0).all() and np.array_equal(whole[:, 5:], sent[:, :-5])


def test_without_a_gap_the_physical_robot_ends_where_the_plan_does(tiny):
    settings, folder, primitives = tiny
    exact = copy.deepcopy(settings)
    exact["reality"]["perturbation"] = EXACT
    exact["fig13"].update(heading_noise=0.0, gaps=[1], modes=["open_loop"])
    runs, table, paths, _ = fig13.experiment(inputs(exact, folder, primitives), exact)
    assert len(runs) == 2 * len(fig13.cases(exact)) and (runs.end_offset < 1e-9).all()
    assert (runs.primitives > 0).all() and set(table["mode"]) == {"open_loop"}


def test_experiment_is_seeded_at_any_thread_count_and_records_both_modes(tiny):
    settings, folder, primitives = tiny
    runs, table, paths, timing = fig13.experiment(inputs(settings, folder, primitives), settings)
    again, table2, paths2, _ = fig13.experiment(inputs(settings, folder, primitives), settings, threads=2)
    assert runs.to_csv() == again.to_csv() and table.to_csv() == table2.to_csv()
    assert json.dumps(paths) == json.dumps(paths2)
    assert len(table) == 2 * 2 * 2 and set(table["mode"]) == set(fig13.MODES) and set(table.gap) == {1, 4}
    assert (table.runs == 2).all() and set(runs.physical) == {0, 1}
    replanned = runs[runs["mode"] == "replanning"]
    # replanning: one plan per primitive executed until it stops; a plan from the start is shared with open loop
    assert (replanned.primitives <= settings["fig13"]["max_primitives"]).all()
    assert (replanned.replans <= replanned.primitives).all() and replanned.end_offset.isna().all()
    assert (runs.robot_seconds <= runs.primitives * settings["cpg"]["tau"] + 1e-9).all()
    for case, group in runs.groupby("case"):
        first = group.groupby("run").plan_rollouts.agg(lambda plans: {p.split()[0] for p in plans})
        assert (first.map(len) == 1).all()  # each run's first plan is the same in every gap and mode
    assert set(timing.plans) <= {"first", "check", "replan"} and (timing.seconds_per_plan > 0).all()
    assert set(replanned.stop) <= {"in_goal", "max_primitives", "no_plan", "turned_over", "diverged"}
    assert (replanned.kept + replanned.replans <= replanned.primitives).all()
    assert set(runs[runs["mode"] == "open_loop"].stop) <= {"plan_end", "turned_over", "diverged"}


def test_the_gap_scales_the_spreads_and_the_heading_noise(smoke_config):
    two = fig13.scaled(smoke_config, 2)
    spread = smoke_config["reality"]["perturbation"]
    assert all(math.isclose(two[k], 2 * spread[k]) for k in spread)
    assert math.isclose(two["heading_noise"], 2 * math.radians(smoke_config["fig13"]["heading_noise"]))


@pytest.mark.parametrize("change,problem", [
    ({"modes": ["open_loop", "closed_loop"]}, "fig13.modes: 'closed_loop' is not a mode"),
    ({"gaps": [1, 0]}, "fig13.gaps: 0 is not a size of the gap"),
    ({"cases": [{"robot": "snake", "strategy": "r", "broken": "none"}]}, r"fig13.cases\[0\].robot: 'snake' is not a robot"),
    ({"cases": [{"robot": "quadropod", "strategy": "a", "broken": "2-60"}]}, r"fig13.cases\[0\]: failure set '2-60'"),
])
def test_bad_cases_modes_and_gaps_are_named(smoke_config, change, problem):
    config = copy.deepcopy(smoke_config)
    config["fig13"].update(change)
    with pytest.raises(ConfigError, match=problem):
        fig13.check(config)


@pytest.mark.parametrize("key,value", [("modes", ["closed"]), ("gaps", [0]), ("runs", 0), ("robots", 0),
                                       ("cases", [{"robot": "quadropod", "strategy": "x", "broken": "none"}])])
def test_schema_refuses_bad_fig13_keys_naming_them(paper_config, key, value):
    config = copy.deepcopy(paper_config)
    config["fig13"][key] = value
    with pytest.raises(WorkflowError, match=key):
        validate(config, str(SCHEMA))


def test_cli_names_a_bad_mode_and_primitives_of_another_case(tiny, tmp_path):
    settings, folder, primitives = tiny

    def run(settings, primitives_file):
        outs = [f"--{name} {tmp_path / name}" for name in ("out", "runs", "paths", "planning")]
        cmd = [sys.executable, "-m", "modexp", "fig13", "--settings", json.dumps(settings),
               "--models", str(folder / "scene.xml"), str(folder / "model.xml"),
               "--primitives", str(primitives_file), str(primitives_file), *" ".join(outs).split()]
        return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)

    bad = copy.deepcopy(settings)
    bad["fig13"]["modes"] = ["open_loop", "dead_reckoning"]
    done = run(bad, folder / "predefined.json")
    assert done.returncode == 2 and "fig13.modes: 'dead_reckoning' is not a mode" in done.stderr
    other = tmp_path / "adapted.json"
    write_json(other, dict(primitives, kind="adapted", failure="3"))
    done = run(settings, other)
    assert done.returncode == 2 and "case quadropod/r/none plans with predefined" in done.stderr
    assert not any((tmp_path / name).exists() for name in ("out", "runs", "paths", "planning"))


def test_workflow_target_writes_both_modes_and_the_same_bytes_again(tmp_path):
    """The acceptance run: `snakemake fig13` with the smoke config; the stage run again at one
    thread gives the same bytes."""
    done = snakemake(tmp_path, "fig13")
    assert done.returncode == 0, done.stderr[-3000:]
    tables = tmp_path / "results/tables"
    assert (tmp_path / "results/figures/fig13.png").stat().st_size > 0
    text = (tables / "fig13.csv").read_text()
    assert "open_loop" in text and "replanning" in text
    first = {name: (tables / name).read_bytes() for name in ("fig13.csv", "fig13_runs.csv", "fig13_paths.json")}
    done = snakemake(tmp_path, "fig13", "-p", "--forcerun", "fig13_runs", "--set-threads", "fig13_runs=1")
    assert done.returncode == 0, done.stderr[-3000:]
    assert "--threads 1" in done.stdout + done.stderr
    assert {name: (tables / name).read_bytes() for name in first} == first
