import numpy as np
import pandas as pd
import pytest

from modexp import evidence, failure, sratio


def table(rows, runs=10):
    """Hand-made per-set rows: (robot, strategy, broken, successes out of `runs`); speed = successes / 2."""
    return pd.DataFrame([{"robot": robot, "strategy": strategy, "broken": broken, "level": failure.level(broken),
                          "runs": runs, "successes": successes, "success": 100.0 * successes / runs,
                          "sratio": 100.0 * successes / runs,
                          "speed": successes / 2} for robot, strategy, broken, successes in rows])


ROWS = [("q", "r", "none", 10), ("q", "a", "none", 9), ("q", "m", "none", 2),
        ("q", "r", "0", 5), ("q", "a", "0", 10), ("q", "m", "0", 9),
        ("q", "r", "1", 6), ("q", "a", "1", 9), ("q", "m", "1", 9),
        ("q", "r", "2", 4), ("q", "a", "2", 8), ("q", "m", "2", 10),
        ("q", "r", "0-1", 3), ("q", "a", "0-1", 7), ("q", "m", "0-1", 7)]


def test_paired_difference_is_the_mean_over_sets_with_an_interval_around_it():
    out = evidence.paired(table(ROWS)).set_index(["measure", "levels", "pair"]).loc["success"]
    a_m = out.loc[("1", "a - m")]
    # per set a - m: +10, 0, -20 points -> mean -3.33; a wins one, loses one, ties one
    assert a_m["difference"] == pytest.approx(-10 / 3)
    assert (a_m["wins"], a_m["losses"], a_m["ties"]) == (1, 1, 1)
    assert a_m["low"] <= a_m["difference"] <= a_m["high"]
    assert a_m["low"] >= -20 and a_m["high"] <= 10  # a bootstrap mean lies within the sets' range
    assert a_m["p"] == pytest.approx(1.0) and a_m["test"] == "sign test over sets"
    a_r = out.loc[("1", "a - r")]  # a wins all three sets: +50, +30, +40
    assert a_r["difference"] == pytest.approx(40.0) and a_r["wins"] == 3
    assert a_r["p"] == pytest.approx(0.25)  # two-sided sign test, 3 of 3


def test_a_level_of_one_set_compares_runs_and_pooled_levels_pool_sets():
    out = evidence.paired(table(ROWS)).set_index(["measure", "levels", "pair"]).loc["success"]
    healthy = out.loc[("0", "a - m")]
    assert healthy["sets"] == 1 and np.isnan(healthy["low"]) and healthy["test"].startswith("Fisher")
    assert healthy["difference"] == pytest.approx(70.0) and healthy["p"] < 0.01  # 9/10 against 2/10
    assert out.loc[("1-2", "m - r"), "sets"] == 4


def test_speed_is_compared_on_the_same_sets():
    out = evidence.paired(table(ROWS)).set_index(["measure", "levels", "pair"]).loc["speed"]
    assert out.loc[("1", "a - r"), "difference"] == pytest.approx(2.0)  # speeds are successes / 2
    assert out.loc[("0", "a - m"), "test"] == "one set: none" and np.isnan(out.loc[("0", "a - m"), "p"])


def test_the_bootstrap_is_seeded():
    assert evidence.paired(table(ROWS)).equals(evidence.paired(table(ROWS)))


def test_rates_count_runs_and_give_both_intervals():
    out = evidence.rates(table(ROWS)).set_index(["measure", "levels", "strategy"], drop=False)
    r1 = out.loc[("success", "1", "r")]
    assert (r1["runs"], r1["successes"]) == (30, 15) and r1["mean"] == pytest.approx(50.0)
    assert r1["wilson_low"] < 50 < r1["wilson_high"]
    assert 40 <= r1["low"] <= 50 <= r1["high"] <= 60  # resampled sets: 4-6 of 10 each
    assert out.loc[("speed", "1", "r"), "mean"] == pytest.approx(2.5)
    healthy = out[(out.measure == "success") & (out.levels == "0")]
    assert list(healthy.strategy) == ["r", "a", "m"] and np.isnan(out.loc[("success", "0", "r"), "low"])


def test_per_set_joins_the_primitives_mean_speed():
    speed = pd.DataFrame([{"robot": "q", "level": 1, "broken": "1", "strategy": "r", "speed": v} for v in (1.0, 3.0)])
    sets = evidence.per_set(table([("q", "r", "1", 4)]).drop(columns=["success", "speed", "sratio"]), speed)
    assert sets.loc[0, "speed"] == 2.0 and sets.loc[0, "success"] == 40.0


def test_survival_is_the_share_of_runs_still_searching():
    rows = [{"robot": "q", "strategy": "r", "level": 0, "broken": "none", "reached_at": k}
            for k in (10, 20, 20, 40)] + [{"robot": "q", "strategy": "r", "level": 0, "broken": "none",
                                           "reached_at": None}] * 4
    out = evidence.survival(pd.DataFrame(rows), k_max=30, k_extended=50, step=10).set_index("k")
    # 8 runs: reached at 10, 20, 20, 40, four never (censored at k_extended = 50)
    assert out.loc[0, "percent"] == 100.0
    assert out.loc[10, "percent"] == pytest.approx(87.5)
    assert out.loc[30, "percent"] == pytest.approx(62.5)  # K_max is on the grid
    assert out.loc[50, "percent"] == pytest.approx(50.0)
    assert (out["low"] <= out["percent"]).all() and (out["percent"] <= out["high"]).all()


def test_hull_is_the_area_of_the_executed_end_points_beside_the_sratio():
    def primitive(x, y, feasible=True):
        return {"end_pose": {"x": x, "y": y}, "feasible": feasible}

    details = [{"robot": "q", "strategy": "m", "broken": "1",
                "primitives": [primitive(0, 0), primitive(2, 0), primitive(2, 3), primitive(9, 9, False)]}]
    out = evidence.hulls(details, table([("q", "m", "1", 7)]))
    assert out.loc[0, "hull"] == pytest.approx(3.0) and out.loc[0, "sratio"] == 70.0


def test_the_tables_run_on_trial_rows():
    trials = pd.DataFrame([{"robot": "q", "strategy": s, "broken": b, "level": failure.level(b), "run": k,
                            "success": k < n, "iterations": 5, "reached_at": 5 if k < n else None}
                           for s, b, n in (("r", "1", 2), ("m", "1", 3), ("r", "2", 1), ("m", "2", 4)) for k in range(4)])
    speed = pd.DataFrame(columns=["robot", "level", "broken", "strategy", "speed"])
    out = evidence.paired(evidence.per_set(sratio.sratio(trials), speed)).set_index(["measure", "pair"])
    assert out.loc[("success", "m - r"), "difference"] == pytest.approx(100 * (1 / 4 + 3 / 4) / 2)


def test_the_hull_figure_of_a_healthy_only_study_draws_its_healthy_sets(tmp_path):
    from modexp import figures

    hull = pd.DataFrame([{"robot": "sbot", "level": 0, "broken": "none", "strategy": s, "hull": h, "sratio": v}
                         for s, h, v in (("r", 5.0, 100.0), ("m", 7.0, 95.0))])
    figures.hull_sratio(hull, tmp_path / "hull.png")
    assert (tmp_path / "hull.png").stat().st_size > 0 and (tmp_path / "hull.pdf").exists()


def test_scenarios_compare_each_strategy_against_the_first_scenario_on_the_same_sets():
    base = table(ROWS)
    better = base.assign(successes=base["successes"].clip(upper=8) + 2)
    better = better.assign(success=100.0 * better.successes / better.runs)
    out = evidence.across({"base": base, "more": better[better.strategy == "m"]}).set_index(["measure", "levels", "pair"])
    assert {"base:a - base:m", "more:m - base:r", "more:m - base:m"} <= set(out.loc["success"].index.get_level_values(1))
    assert "more:a - more:m" not in out.loc["success"].index.get_level_values(1)  # more has m only
    # m at level 1: 9, 9, 10 -> 10, 10, 10 successes of 10: +10, +10, 0 points
    assert out.loc[("success", "1", "more:m - base:m"), "difference"] == pytest.approx(20 / 3)


def test_the_spread_between_seeds_is_the_range_of_each_comparison_over_the_scenarios():
    base = table(ROWS)
    other = base.assign(successes=np.where(base.strategy == "a", (base.successes + 2).clip(upper=10), base.successes))
    other = other.assign(success=100.0 * other.successes / other.runs)
    out = evidence.spread({"s1": base, "s2": other}).set_index(["measure", "levels", "compared"])
    assert list(out.columns[:3]) == ["robot", "s1", "s2"]
    # a at level 1: 10, 9, 8 -> 10, 10, 10 of 10 successes: 90 and 100 %, spread 10 points
    row = out.loc[("success", "1", "a")]
    assert (row.s1, row.s2, row["mean"], row.spread) == pytest.approx((90, 100, 95, 10))
    assert pd.isna(row.consistent)  # a strategy alone has no sign to keep
    # a - m at level 1: +10, 0, -20 -> +10, +10, 0 points: the sign flips with the seed
    row = out.loc[("success", "1", "a - m")]
    assert (row.s1, row.s2, row.spread) == pytest.approx((-10 / 3, 20 / 3, 10)) and not row.consistent
    assert out.loc[("success", "1", "a - r"), "consistent"]  # +50, +30, +40 -> +50, +40, +60


def test_scenarios_on_random_shapes_are_paired_by_shape():
    from modexp import morphology

    shapes = [(f"rand{k:02d}", s, "none", n) for k, n in enumerate([0, 1, 2, 0, 3, 1], start=1) for s in "rm"]
    rest = table(shapes + [("dog", "r", "none", 4)])
    chained = rest.assign(successes=np.where(rest.robot.str.startswith("rand"), rest.successes + 5, rest.successes))
    chained = chained.assign(success=100.0 * chained.successes / chained.runs)
    out = evidence.across({"rest": morphology.pooled(rest), "chained": morphology.pooled(chained[chained.strategy == "r"])})
    row = out.set_index(["robot", "measure", "pair"]).loc[("random", "success", "chained:r - rest:r")]
    # every one of the 6 shapes gains 5 of 10 runs; the Dog is not a random shape
    assert (row.sets, row.difference, row.wins, row.losses) == (6, 50, 6, 0)
    assert row.test == "sign test over sets" and row.p == pytest.approx(2 * 0.5 ** 6)
    assert "dog" in set(out.robot) and len(morphology.pooled(table(ROWS))) == len(ROWS)  # no shapes: unchanged
