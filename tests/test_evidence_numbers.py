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
