import pandas as pd
import pytest

from modexp import failure, sratio


def trials(rows):
    """Hand-made trial rows: (robot, strategy, broken, successes out of 4 runs)."""
    out = []
    for robot, strategy, broken, successes in rows:
        level = failure.level(broken)
        for run in range(4):
            # closest approach: run + 10 in set 3, so the pooled median differs from the sets' medians'
            out.append({"robot": robot, "strategy": strategy, "broken": broken, "level": level, "run": run,
                        "success": run < successes, "iterations": 10 + run,
                        "closest": 0.5 if run < successes else run + 10.0 * (broken == "3")})
    return pd.DataFrame(out)


ROWS = [("q", "r", "none", 4), ("q", "r", "1", 4), ("q", "r", "2", 2), ("q", "r", "3", 0), ("q", "r", "4", 1),
        ("q", "a", "1", 4), ("q", "a", "2", 3), ("q", "a", "3", 4), ("q", "a", "4", 4)]


def test_sratio_is_the_percentage_of_successful_runs():
    table = sratio.sratio(trials(ROWS)).set_index(["strategy", "broken"])
    assert table.loc[("r", "none"), "sratio"] == 100.0
    assert table.loc[("r", "2"), "sratio"] == 50.0
    assert table.loc[("r", "3"), "sratio"] == 0.0
    assert table.loc[("r", "4"), "sratio"] == 25.0
    assert table.loc[("a", "2"), "sratio"] == 75.0
    assert table.loc[("r", "2"), "mean_iterations"] == pytest.approx(11.5)


def test_fig10_curve_matches_a_hand_count():
    curve = sratio.curve(sratio.sratio(trials(ROWS)), thresholds=[0, 25, 50, 75, 100])
    r1 = curve[(curve.strategy == "r") & (curve.level == 1)].set_index("threshold")["percent"]
    # level-1 s-ratios of r: 100, 50, 0, 25 -> at least 0: 4/4, 25: 3/4, 50: 2/4, 75: 1/4, 100: 1/4
    assert r1.to_dict() == {0: 100.0, 25: 75.0, 50: 50.0, 75: 25.0, 100: 25.0}
    a1 = curve[(curve.strategy == "a") & (curve.level == 1)].set_index("threshold")["percent"]
    # a: 100, 75, 100, 100
    assert a1.to_dict() == {0: 100.0, 25: 100.0, 50: 100.0, 75: 100.0, 100: 75.0}
    assert set(curve[curve.level == 1]["sets"]) == {4}


def test_summary_shares_and_median_speed():
    table = sratio.sratio(trials(ROWS))
    speed = pd.DataFrame([{"robot": "q", "strategy": "r", "level": 1, "speed": v} for v in (1.0, 2.0, 4.0)]
                         + [{"robot": "q", "strategy": "a", "level": 1, "speed": 3.0}])
    summary = sratio.summary(table, speed).set_index(["level", "strategy"])
    assert summary.loc[(1, "r"), "share_100"] == 25.0
    assert summary.loc[(1, "r"), "share_50"] == 50.0
    assert summary.loc[(1, "r"), "mean_sratio"] == pytest.approx(43.75)
    assert summary.loc[(1, "r"), "median_speed"] == 2.0
    assert summary.loc[(1, "a"), "share_100"] == 75.0
    # Wilson interval of 3 of 4 sets: (0.75 + z^2/8 -+ z sqrt(0.75 * 0.25 / 4 + z^2/64)) / (1 + z^2/4)
    assert summary.loc[(1, "a"), ["share_100_low", "share_100_high"]].tolist() == pytest.approx([30.06, 95.44], abs=0.01)
    assert list(summary.loc[1].index) == ["r", "a"]  # the paper's order, not the alphabet's


def test_summary_closest_missed_is_the_median_over_the_missed_runs():
    runs = trials(ROWS)
    table = sratio.sratio(runs)
    speed = pd.DataFrame([{"robot": "q", "strategy": s, "level": 1, "speed": 1.0} for s in ("r", "a")])
    full = sratio.summary(table, speed, runs)
    summary = full.set_index(["level", "strategy"])
    # level 1, r: missed runs 2, 3 of set 2, 0-3 of set 3 (+10) and 1-3 of set 4: 1 2 2 3 3 10 11 12 13
    assert summary.loc[(1, "r"), "closest_missed"] == 3.0  # the sets' medians (2.5, 11.5, 2) would give 2.5
    assert summary.loc[(1, "a"), "closest_missed"] == 3.0  # run 3 of set 2, the only one missed
    assert pd.isna(summary.loc[(0, "r"), "closest_missed"])  # none missed
    without = sratio.summary(table, speed)
    assert without["closest_missed"].isna().all()
    pd.testing.assert_frame_equal(without.drop(columns="closest_missed"), full.drop(columns="closest_missed"))
    assert list(without.columns) == ["robot", "level", "strategy", "sets", "share_100", "share_100_low",
                                     "share_100_high", "share_50", "mean_sratio", "median_speed", "closest_missed",
                                     "edge_start", "edge_later"]


def test_summary_edge_lengths_from_the_start_and_from_later_nodes():
    """A tree's edges from its root and from later nodes, pooled per robot, level and strategy."""
    tree = {"pivot": [[0, 0], [3, 4], [0, 2], [3, 5], [5, 5]], "parent": [-1, 0, 0, 1, 3]}
    details = [{"robot": "q", "strategy": "r", "broken": "none", "tree": tree},
               {"robot": "q", "strategy": "a", "broken": "none", "tree": None}]
    edges = sratio.edge_lengths(details)
    assert sorted(edges[edges.from_start].length) == [2.0, 5.0] and sorted(edges[~edges.from_start].length) == [1.0, 2.0]
    table = pd.DataFrame([{"robot": "q", "strategy": s, "level": 0, "broken": "none", "runs": 1, "successes": 1,
                           "mean_iterations": 1.0, "sratio": 100.0} for s in ("r", "a")])
    speed = pd.DataFrame([{"robot": "q", "strategy": s, "level": 0, "speed": 1.0} for s in ("r", "a")])
    summary = sratio.summary(table, speed, None, edges).set_index("strategy")
    assert summary.loc["r", ["edge_start", "edge_later"]].tolist() == [3.5, 1.5]
    assert summary.loc["a", ["edge_start", "edge_later"]].isna().all()  # no tree saved


def test_speeds_count_infeasible_primitives_as_zero():
    details = [{"robot": "q", "strategy": "m", "broken": "2-5", "primitives": [
        {"name": "task1", "displacement": 2.5, "feasible": True},
        {"name": "task2", "displacement": 9.0, "feasible": False}]}]
    speed = sratio.speeds(details)
    assert speed["speed"].tolist() == [2.5, 0.0] and speed["level"].tolist() == [2, 2]


def test_budget_counts_the_runs_that_reached_the_goal_by_each_k():
    trials = pd.DataFrame({
        "robot": "lizard", "strategy": "m", "broken": "3", "level": 1, "run": range(4),
        "success": [True, True, False, False], "iterations": [30, 140, 150, 150],
        "reached_at": pd.array([30, 140, 260, None], dtype="Int64")})
    table = sratio.budget(trials, 150, 300)
    assert sratio.budgets(150, 300) == [25, 50, 75, 100, 125, 150, 175, 200, 225, 250, 275, 300]
    by_k = table.set_index("k")["sratio"]
    assert by_k[25] == 0 and by_k[50] == 25 and by_k[150] == 50 and by_k[250] == 50 and by_k[275] == 75
    assert by_k[150] == sratio.sratio(trials)["sratio"].iloc[0]  # the paper's s-ratio at K_max
    shares = sratio.budget_share(pd.concat([table, table.assign(broken="4", sratio=100.0)]))
    assert shares.set_index("k").loc[150, "percent"] == 50 and shares.set_index("k").loc[25, "sets"] == 2
