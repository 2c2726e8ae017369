"""scripts/evidence_numbers.py's table of the sets that miss s-ratio 100 %, which REPRODUCTION
quotes for why r misses where the paper's r does not."""

import importlib.util

import pandas as pd

from conftest import ROOT

spec = importlib.util.spec_from_file_location("evidence_numbers", ROOT / "scripts/evidence_numbers.py")
evidence_numbers = importlib.util.module_from_spec(spec)
spec.loader.exec_module(evidence_numbers)


def test_misses_sets_apart_the_sets_below_100_and_skips_a_side_with_none():
    sratio = pd.DataFrame({"robot": "lizard", "strategy": ["r"] * 3 + ["m"] * 2, "level": [1, 1, 1, 1, 0],
                           "broken": ["0", "1", "2", "0", "none"], "sratio": [100, 50, 100, 100, 100],
                           "mean_iterations": [40.0, 120.0, 60.0, 30.0, 20.0]})
    speed = pd.DataFrame({"robot": "lizard", "strategy": ["r", "r", "r", "r", "m", "m"],
                          "broken": ["0", "0", "1", "2", "0", "none"], "speed": [3.0, 5.0, 1.0, 2.0, 4.0, 9.0]})
    rows = evidence_numbers.misses(sratio, speed).splitlines()
    assert rows[2] == "| lizard | m | 1 / 0 | - | - | - |"  # the level-0 set is not counted
    assert rows[3].startswith("| lizard | r | 2 / 1 | 3.00 / 1.00 | 50.0 / 120.0 | +0.87 ")


def test_inside_names_a_share_outside_the_sample_s_interval():
    def summary(rows):
        return pd.DataFrame(rows, columns=["robot", "level", "strategy", "sets", "share_100", "share_100_low",
                                           "share_100_high"])
    full = summary([("lizard", 1, "r", 14, 100, 78, 100), ("lizard", 3, "r", 364, 54, 48, 59),
                    ("lizard", 3, "m", 364, 87, 83, 90)])
    sample = summary([("lizard", 1, "r", 14, 100, 78, 100), ("lizard", 3, "r", 8, 50, 22, 78),
                      ("lizard", 3, "m", 8, 100, 68, 100)])
    sample.loc[2, ["share_100_low", "share_100_high"]] = [90, 100]  # m's level 3 put above the full share
    line = evidence_numbers.inside(full, sample)
    assert line.startswith("- 1 of 2 shares at the sampled levels lie inside")  # level 1 is not sampled
    assert "outside: lizard 3 m" in line and "intervals 7-11 points wide against the sample's 10-56" in line
