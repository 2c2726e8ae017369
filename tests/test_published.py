"""The studies committed under docs/ hold what their config asks for: every failure set of the
config (the evidence study's seeded sample; the full study's every combination, issue 33) with
r, a and m at the config's runs, and a set both hold has the same s-ratio in both (the same
keys compute the same result)."""

import pandas as pd
import pytest

from conftest import ROOT, load_config
from modexp.config import study_sets

# docs folder -> its config's overlays; the full study's is present once its run has ended
PUBLISHED = {"evidence": ("evidence.yaml",), "full": ()}
STUDIES = [name for name in PUBLISHED if (ROOT / "docs" / name / "sratio.csv").is_file()]


def sratio(name: str) -> pd.DataFrame:
    return pd.read_csv(ROOT / "docs" / name / "sratio.csv", dtype={"broken": str})


@pytest.mark.parametrize("name", STUDIES)
def test_every_set_of_the_config_with_each_strategy_at_its_runs(name):
    config = load_config(*PUBLISHED[name])
    table = sratio(name)
    for robot in config["robots"]:
        mine = table[table.robot == robot]
        for strategy in config["strategies"]:
            sets = mine[mine.strategy == strategy]
            assert sorted(sets.broken) == sorted(study_sets(config, robot)), (name, robot, strategy)
        assert set(mine.strategy) == set(config["strategies"])
    assert (table.runs == config["rrt"]["runs"]).all()


def test_the_full_study_has_every_combination_of_the_paper():
    """The paper's 600 sets: Lizard 1 + 14 + 91 + 364, Quadropod 1 + 9 + 36 + 84."""
    if "full" not in STUDIES:
        pytest.skip("docs/full is published when the full study's run ends (issue 33)")
    counts = sratio("full").query("strategy == 'r'").groupby(["robot", "level"]).size()
    assert counts["lizard"].tolist() == [1, 14, 91, 364] and counts["quadropod"].tolist() == [1, 9, 36, 84]


def test_a_set_both_studies_hold_has_the_same_result():
    if "full" not in STUDIES:
        pytest.skip("docs/full is published when the full study's run ends (issue 33)")
    keys = ["robot", "strategy", "broken"]
    both = sratio("evidence").merge(sratio("full"), on=keys, suffixes=("_evidence", "_full"))
    assert len(both) == len(sratio("evidence"))
    assert (both.successes_evidence == both.successes_full).all()
