"""scripts/explain_runs.py: the wall's sides, a move's direction and turn, and the recording of
the planner's rollouts, which must leave the planner's runs as they are. Fast: a few iterations
of the smoke Quadropod."""

import copy
import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from modexp import lockstep
from modexp.failure import Failure
from modexp.rrt_mp import grow

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("explain_runs", ROOT / "scripts" / "explain_runs.py")
explain = importlib.util.module_from_spec(spec)
spec.loader.exec_module(explain)

WALL = {"x": 10.0, "y": 0.0, "length": 1.0, "width": 2.0, "height": 2.0}


def test_wall_side_tells_before_beside_and_behind():
    assert explain.wall_side([9.4, 0.0], WALL) == "before"
    assert explain.wall_side([10.2, 3.0], WALL) == "beside"
    assert explain.wall_side([10.6, -5.0], WALL) == "behind"


def test_a_move_is_measured_against_the_start_heading():
    # heading 90 degrees (+y); a step to -x is to the robot's left, and the robot turned by -100 degrees
    m = explain.move([1.0, 1.0], np.pi / 2, [-1.0, 1.0], np.radians(-10.0))
    assert m["length"] == pytest.approx(2.0)
    assert m["direction"] == pytest.approx(90.0)
    assert m["turn"] == pytest.approx(-100.0)
    assert explain.circular([170.0, -170.0])[0] == pytest.approx(180.0)
    assert explain.circular([0.0, 180.0])[1] == pytest.approx(0.0, abs=1e-12)


def test_recording_leaves_the_runs_as_they_are_and_logs_every_rollout(quadropod):
    lo, hi = quadropod.bounds()
    x = np.random.default_rng(4).uniform(lo, hi, size=(4, lo.size))
    x[:, 0::4] = 0.8
    settings = copy.deepcopy(quadropod.settings)
    settings["rrt"].update(k_max=6, k_extended=6, p_random=0.3)
    jobs = lambda: [grow(quadropod, x, Failure(), np.random.default_rng(seed), settings) for seed in (1, 2)]
    plain = lockstep.run(quadropod, jobs())
    logs = [[], []]
    recorded = lockstep.run(quadropod, [explain.recording(job, log, quadropod, x, "pivot")
                                        for job, log in zip(jobs(), logs)])
    for a, b, log in zip(plain, recorded, logs):
        assert (a.success, a.iterations, a.simulations) == (b.success, b.iterations, b.simulations)
        assert np.array_equal(np.array(a.tree.pivots), np.array(b.tree.pivots))
        log = pd.DataFrame(log)
        assert len(log) == b.simulations
        first = log[log.expansion == 0]  # the start's first expansion: every primitive or random settings
        assert len(first) and first.from_start.all()
        assert set(log.primitive) <= {-1, 0, 1, 2, 3}
        # an edge the tree holds is one recorded rollout's end
        ends = log[["end_x", "end_y"]].to_numpy()
        assert all(np.isclose(ends, p, atol=1e-9).all(axis=1).any() for p in b.tree.pivots[1:])


def test_hulls_are_per_node_of_each_run_and_skip_expansions_with_random_settings():
    square = [(0, 0), (1, 0), (1, 1), (0, 1)]
    rows = []
    for run, scale in ((0, 1.0), (1, 2.0)):  # both runs' expansions are numbered from 0
        rows += [{"run": run, "expansion": 0, "from_start": True, "primitive": k, "reason": 0,
                  "end_x": x, "end_y": y} for k, (x, y) in enumerate(square)]
        rows += [{"run": run, "expansion": 4, "from_start": False, "primitive": k, "reason": 0,
                  "end_x": scale * x, "end_y": scale * y} for k, (x, y) in enumerate(square)]
    # a later node whose expansion had random settings for one primitive: not a hull of the set
    rows += [{"run": 1, "expansion": 8, "from_start": False, "primitive": k, "reason": 0,
              "end_x": 9.0 * x, "end_y": 9.0 * y} for k, (x, y) in zip((0, 1, 2, -1), square)]
    # an infeasible end does not count: a triangle
    rows += [{"run": 1, "expansion": 12, "from_start": False, "primitive": k, "reason": int(k == 3),
              "end_x": x, "end_y": y} for k, (x, y) in enumerate(square)]
    start, later = explain.later_hulls(pd.DataFrame(rows), 4)
    assert start == pytest.approx(1.0)
    assert later == pytest.approx(1.0)  # the median of 1, 4 and 0.5


def test_largest_gap_is_the_widest_sector_without_a_direction():
    assert explain.largest_gap([0.0, 90.0, 180.0, -90.0]) == pytest.approx(90.0)
    assert explain.largest_gap([-11.0, 163.5, -79.2, -155.8]) == pytest.approx(174.5)  # nothing to the left
    assert explain.largest_gap([10.0]) == pytest.approx(360.0)


def test_first_behind_is_the_first_node_past_the_walls_far_face():
    class Run:
        def __init__(self, pivots):
            self.tree = type("Tree", (), {"pivots": [np.array(p) for p in pivots]})()

    runs = [Run([(0, 0), (9.8, 3.0), (10.6, 2.0), (11.0, 0.0)]), Run([(0, 0), (9.0, 0.0)])]
    first = explain.first_behind(runs, WALL)
    assert first[0] == 2 and np.isnan(first[1])


def test_a_scenario_is_explained_with_the_settings_it_ran_with(scenario_study, tmp_path, capsys):
    explain.main([str(scenario_study), "--robots", "quadropod", "--strategies", "r", "--scenario", "three/wide"])
    assert "wall at x 10.0 ± 0.5, y ± 2.0" in capsys.readouterr().out  # wide's wall, not the study's
    old = tmp_path / "results/scenarios/wide"  # a work folder of the layout before comparisons' folders
    old.parent.mkdir(parents=True)
    old.symlink_to(scenario_study / "results/comparisons/three/wide", target_is_directory=True)
    explain.main([str(tmp_path), "--robots", "quadropod", "--strategies", "r", "--scenario", "wide"])
    assert "wall at x 10.0 ± 0.5, y ± 2.0" in capsys.readouterr().out
    with pytest.raises(SystemExit) as exit_:
        explain.main([str(scenario_study), "--robots", "quadropod", "--scenario", "three/none"])
    assert "no scenario 'three/none'" in str(exit_.value)
