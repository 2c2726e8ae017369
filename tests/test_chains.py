"""The chains evidence's verdicts (modexp.chains) on hand-made comparison tables."""

import pandas as pd
import pytest

from modexp import chains, findings

SHAPES = [f"rand{k:02d}" for k in range(1, 31)]
FAILING = ["rand02", "rand04", "rand05", "rand06", "rand07", "rand10"]


def summary(gain: dict, robots=SHAPES + ["dog"]) -> pd.DataFrame:
    """compare's summary.csv: every robot healthy; rest's s-ratio 0 on the failing shapes, 40 on
    the others; a chained scenario adds gain[strategy](robot) points."""
    rows = []
    for scenario in ("rest", "rest_robot", "chained_r", "chained_m", "chained_r_robot", "chained_m_robot"):
        for strategy in ("r", "m"):
            if scenario.startswith("chained") and f"_{strategy}" not in scenario:
                continue
            for robot in robots:
                base = 0.0 if robot in FAILING else 40.0
                value = base + (gain[strategy](robot) if scenario.startswith("chained") else 0.0)
                rows.append({"scenario": scenario, "robot": robot, "level": 0, "strategy": strategy, "sets": 1,
                             "share_100": 0.0, "mean_sratio": value, "median_speed": 1.0,
                             "edge_start": 4.0, "edge_later": 1.0 if scenario == "rest" else 2.0})
    return pd.DataFrame(rows)


def morphology_summary() -> pd.DataFrame:
    return pd.DataFrame([{"robot": r, "strategy": s, "sratio": 0.0 if r in FAILING else 40.0}
                         for r in SHAPES[:24] + ["dog"] for s in "rm"])


def test_a_scenario_name_says_what_it_changes():
    assert chains.variant("rest") == {"start": "rest", "test": "pivot", "seed": 2015}
    assert chains.variant("chained_r_robot") == {"start": "chained", "test": "robot", "seed": 2015}
    assert chains.variant("chained_m_s2016") == {"start": "chained", "test": "pivot", "seed": 2016}
    assert chains.variant("rest_robot_s2017") == {"start": "rest", "test": "robot", "seed": 2017}


def test_the_failing_shapes_are_those_where_both_strategies_reach_zero():
    table = morphology_summary()
    table.loc[(table.robot == "rand02") & (table.strategy == "m"), "sratio"] = 5.0
    assert chains.failing(table) == [r for r in FAILING if r != "rand02"]  # the Dog is not a random shape


def test_chained_beats_rest_only_when_the_shapes_agree():
    rows = chains.shape_rows(summary({"r": lambda robot: 60.0, "m": lambda robot: 0.0}), FAILING)
    beats = [row for row in rows if row["claim"].startswith("Chained beats rest")]
    r_pivot = next(row for row in beats if row["ours"].startswith("chained_r:r - rest:r"))
    assert r_pivot["verdict"] == findings.YES and "+60.0" in r_pivot["ours"] and "30/0/0 shapes" in r_pivot["ours"]
    m_pivot = next(row for row in beats if row["ours"].startswith("chained_m:m - rest:m"))
    assert m_pivot["verdict"] == findings.NOT_SHOWN  # no shape differs
    held = [row for row in rows if "held-out" in row["claim"]]
    assert held and "6/0/0 shapes" in held[0]["ours"]  # rand25-30
    target = [row for row in rows if row["claim"].startswith("At least")]
    assert [row["verdict"] for row in target] == [findings.YES, findings.NO]  # r lifts all 6 to 60, m none


def test_a_gain_on_few_shapes_is_not_shown():
    rows = chains.shape_rows(summary({"r": lambda robot: 60.0 if robot in ("rand01", "rand03") else 0.0,
                                      "m": lambda robot: 0.0}), FAILING)
    row = next(row for row in rows if row["ours"].startswith("chained_r:r - rest:r"))
    assert row["verdict"] == findings.NOT_SHOWN  # 2 shapes of 30: the sign test gives p = 0.5


def test_the_edge_table_gives_what_the_primitives_keep_once_under_way():
    table = chains.edges(summary({"r": lambda r: 0.0, "m": lambda r: 0.0}), {"random": SHAPES})
    rest = table[(table.scenario == "rest") & (table.strategy == "r")].iloc[0]
    assert (rest.n, rest.edge_start, rest.edge_later, rest.kept) == (30, 4.0, 1.0, 0.25)


def seeds_summary(gains: dict, rest_means: dict) -> pd.DataFrame:
    rows = []
    for seed, suffix in ((2015, ""), (2016, "_s2016"), (2017, "_s2017")):
        for scenario, strategy in (("rest", "r"), ("chained_r", "r")):
            for robot in FAILING:
                value = rest_means[seed] + (gains[seed] if scenario.startswith("chained") else 0.0)
                rows.append({"scenario": scenario + suffix, "robot": robot, "level": 0, "strategy": strategy,
                             "sets": 1, "mean_sratio": value})
    return pd.DataFrame(rows)


def test_the_gain_must_exceed_the_spread_between_seeds():
    high = chains.seed_rows(seeds_summary({2015: 50, 2016: 40, 2017: 45}, {2015: 0, 2016: 10, 2017: 5}))
    assert [row["verdict"] for row in high] == [findings.YES]  # smallest gain 40 > spread 10
    low = chains.seed_rows(seeds_summary({2015: 5, 2016: 30, 2017: 8}, {2015: 0, 2016: 0, 2017: 0}))
    assert low[0]["verdict"] == findings.NOT_SHOWN  # gains 5-30 against chained's spread of 25
    none = chains.seed_rows(seeds_summary({2015: 5, 2016: 10, 2017: 8}, {2015: 0, 2016: 20, 2017: 0}))
    assert none[0]["verdict"] == findings.NO  # gains 5-10 against a spread of 20


def test_no_loss_on_the_paper_robots_is_judged_against_the_seeds_spread():
    paired = pd.DataFrame([
        {"robot": "lizard", "levels": "1", "measure": "success", "pair": "chained_ra:a - rest:a", "sets": 14,
         "difference": -2.0, "low": -5.0, "high": 0.5, "wins": 2, "losses": 5, "ties": 7, "p": 0.45,
         "test": "sign test over sets"},
        {"robot": "lizard", "levels": "1", "measure": "success", "pair": "chained_m:m - rest:m", "sets": 14,
         "difference": -20.0, "low": -30.0, "high": -10.0, "wins": 0, "losses": 12, "ties": 2, "p": 0.0005,
         "test": "sign test over sets"},
        {"robot": "lizard", "levels": "1", "measure": "success", "pair": "rest_robot:r - rest:r", "sets": 14,
         "difference": 0.0, "low": 0.0, "high": 0.0, "wins": 0, "losses": 0, "ties": 14, "p": 1.0,
         "test": "sign test over sets"},
        {"robot": "lizard", "levels": "1", "measure": "success", "pair": "chained_ra:a - rest:r", "sets": 14,
         "difference": 5.0, "low": 1.0, "high": 9.0, "wins": 5, "losses": 0, "ties": 9, "p": 0.06,
         "test": "sign test over sets"}])
    spread = pd.DataFrame([{"robot": "lizard", "levels": "1", "measure": "success", "compared": s, "spread": v}
                           for s, v in (("a", 9.3), ("m", 0.7), ("r", 15.7))])
    rows = {row["ours"].split(":")[0] + ":" + row["ours"].split(":")[1]: row for row in chains.paper_rows(paired, spread)}
    assert len(rows) == 3  # a strategy against another is not a chained-against-rest row
    assert rows["chained_ra:a - rest"]["verdict"] == findings.YES  # [-5, 0.5] lies above -9.3
    assert rows["chained_m:m - rest"]["verdict"] == findings.NO  # [-30, -10] lies below -0.7
    assert rows["rest_robot:r - rest"]["verdict"] == findings.NOT_SHOWN
    assert "same budget" in rows["chained_m:m - rest"]["claim"]
    full = paired.iloc[[1]].assign(pair=f"{chains.FULL}:m - rest:m", difference=-0.5, low=-0.6, high=0.0)
    (row,) = chains.paper_rows(full, spread)
    assert row["verdict"] == findings.YES and "100 iterations" in row["claim"]  # [-0.6, 0] lies above -0.7


def test_a_folder_without_the_tables_is_one_clear_error(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_:
        chains.main([str(tmp_path / "docs" / "scenarios" / "chains")])
    assert "modexp.chains" in str(exit_.value) and "summary.csv" in str(exit_.value)


def test_it_prints_both_tables(tmp_path, capsys):
    folder = tmp_path / "docs" / "scenarios" / "chains"
    folder.mkdir(parents=True)
    summary({"r": lambda r: 60.0, "m": lambda r: 10.0}).to_csv(folder / "summary.csv", index=False)
    (tmp_path / "docs" / "morphology").mkdir()
    morphology_summary().to_csv(tmp_path / "docs" / "morphology" / "summary.csv", index=False)
    assert chains.main([str(folder)]) == 0
    out = capsys.readouterr().out
    assert "| rest | r | random | 30 | 4.00 | 1.00 | 25% |" in out and "Chained beats rest" in out
    assert chains.FULL not in out  # no full/ folder: no 100-iteration rows
    (folder / "full").mkdir()
    full = summary({"r": lambda r: 0.0, "m": lambda r: 0.0}, robots=FAILING + ["dog"])
    full = full[full.scenario == "rest"]
    arms = [full, full.assign(scenario="chained"), full.assign(scenario=chains.FULL, mean_sratio=60.0, edge_later=3.0)]
    pd.concat(arms).to_csv(folder / "full" / "summary.csv", index=False)
    pd.DataFrame([{"robot": "dog", "levels": "0", "measure": "success", "pair": f"{chains.FULL}:r - rest:r",
                   "sets": 1, "difference": 20.0, "low": None, "high": None, "wins": 1, "losses": 0, "ties": 0,
                   "p": 1e-5, "test": "Fisher's exact test over runs"}]).to_csv(folder / "full" / "paired.csv", index=False)
    assert chains.main([str(folder)]) == 0
    out = capsys.readouterr().out
    assert f"| {chains.FULL} | r | failing | 6 | 4.00 | 3.00 | 75% |" in out
    assert f"| {chains.FULL} | m | dog | 1 | 4.00 | 3.00 | 75% |" in out
    assert "100 iterations lifts a robot" in out and "6 of 6 shapes" in out
    # paper_full/ holds paper/'s rest and chained arms too (by key): they are judged once, from paper/
    (tmp_path / "docs" / "scenarios" / "seeds").mkdir()
    pd.DataFrame([{"robot": "lizard", "levels": "1", "measure": "success", "compared": "m", "spread": 0.7}]).to_csv(
        tmp_path / "docs" / "scenarios" / "seeds" / "spread.csv", index=False)
    lizard = {"robot": "lizard", "levels": "1", "measure": "success", "sets": 14, "difference": -20.0, "low": -30.0,
              "high": -10.0, "wins": 0, "losses": 8, "ties": 6, "p": 0.008, "test": "sign test over sets"}
    chained, full = {**lizard, "pair": "chained:m - rest:m"}, {**lizard, "pair": f"{chains.FULL}:m - rest:m"}
    for paper, rows in (("paper", [chained]), ("paper_full", [chained, full])):
        (folder / paper).mkdir()
        pd.DataFrame(rows).to_csv(folder / paper / "paired.csv", index=False)
    assert chains.main([str(folder)]) == 0
    out = capsys.readouterr().out
    assert out.count("| lizard level 1 | chained:m - rest:m") == 1
    assert out.count(f"| lizard level 1 | {chains.FULL}:m - rest:m") == 1


def test_one_healthy_set_can_show_a_loss_but_never_its_absence():
    def row(difference, p):
        return {"robot": "lizard", "levels": "0", "measure": "success", "pair": "chained_ra:a - rest:a", "sets": 1,
                "difference": difference, "low": float("nan"), "high": float("nan"), "wins": 0, "losses": 0,
                "ties": 1, "p": p, "test": "Fisher's exact test over runs"}
    spread = pd.DataFrame([{"robot": "lizard", "levels": "0", "measure": "success", "compared": "a", "spread": 35.0}])
    same, lost = (chains.paper_rows(pd.DataFrame([row(d, p)]), spread)[0] for d, p in ((0.0, 1.0), (-60.0, 0.0001)))
    assert same["verdict"] == findings.NOT_SHOWN and "never its absence" in same["why"]
    assert lost["verdict"] == findings.NO


def test_one_robot_is_judged_by_its_runs():
    def row(robot, strategy, difference, p):
        return {"robot": robot, "levels": "0", "measure": "success", "pair": f"chained:{strategy} - rest:{strategy}",
                "sets": 1, "difference": difference, "low": float("nan"), "high": float("nan"),
                "wins": int(difference > 0), "losses": int(difference < 0), "ties": int(difference == 0), "p": p,
                "test": "Fisher's exact test over runs"}
    paired = pd.DataFrame([row("dog", "r", 85.0, 2.6e-8), row("dog", "m", -10.0, 0.72), row("rand23", "r", -50.0, 4e-4),
                           row("rand01", "r", 90.0, 1e-9)])  # not one of the explained robots
    rows = chains.robot_rows(paired)
    assert [(r["robots"], r["verdict"]) for r in rows] == [("dog", findings.YES), ("dog", findings.NOT_SHOWN),
                                                           ("rand23", findings.NO)]
    full = paired.assign(pair=paired.pair.str.replace("chained:", f"{chains.FULL}:"))
    assert chains.robot_rows(paired, ["dog"], chains.FULL) == []  # no FULL pair in the table
    rows = chains.robot_rows(full, ["dog"], chains.FULL)
    assert [r["verdict"] for r in rows] == [findings.YES, findings.NOT_SHOWN] and "100 iterations" in rows[0]["claim"]


def test_the_full_budget_is_compared_with_rest_and_with_the_paper_budget():
    table = summary({"r": lambda robot: 0.0, "m": lambda robot: 0.0}, robots=FAILING)
    table = table[table.scenario == "rest"]
    for scenario, value in (("chained", 10.0), (chains.FULL, 70.0)):
        table = pd.concat([table, table[table.scenario == "rest"].assign(scenario=scenario, mean_sratio=value)])
    rows = chains.full_rows(table, FAILING)
    assert [r["claim"].split(" ")[0] for r in rows] == ["Chained", "100", "At"] * 2
    assert all(r["verdict"] == findings.YES for r in rows)  # +70 and +60 on all 6 shapes, 6 of 6 reach 50 %
    assert "chained_full:r - chained:r: +60.0" in rows[1]["ours"]
    assert chains.full_rows(table[table.scenario != chains.FULL], FAILING) == []


def test_one_robot_s_gain_is_judged_against_its_own_seeds():
    table = seeds_summary({2015: 85, 2016: 70, 2017: 80}, {2015: 0, 2016: 5, 2017: 0})
    rows = chains.seed_rows(table[table.robot == "rand04"], "rand04")
    assert [(r["robots"], r["verdict"]) for r in rows] == [("rand04", findings.YES)]
    assert "(rand04)" in rows[0]["claim"]
