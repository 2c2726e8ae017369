import importlib
import math
import shutil
import subprocess
import sys

import pytest

from modexp import blocks, findings
from modexp.findings import BARS, CALIBRATION, NO, NOT_SHOWN, YES, Evidence, judge

from conftest import ROOT

EVIDENCE = ROOT / "docs/evidence"
NAN = math.nan


def evidence_study():
    return findings.load(EVIDENCE, ROOT / "docs/scenarios/seeds", ROOT / "docs/morphology")


@pytest.mark.parametrize("study", ["docs/evidence", "docs/full"])
def test_each_published_study_s_findings_are_committed(study):
    if not (ROOT / study / "summary.csv").is_file():
        pytest.skip(f"{study} is not published")
    assert any(args == study for module, args, _ in blocks.committed(ROOT) if module == "modexp.findings")


@pytest.mark.parametrize("module, args, table", blocks.committed(ROOT), ids=lambda v: v if " " not in v else None)
def test_a_committed_table_is_what_its_command_prints(module, args, table, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    assert importlib.import_module(module).main(args.split()) == 0
    assert table == capsys.readouterr().out, f"stale: run python -m modexp.blocks (make docs) for python -m {module} {args}"


def test_an_interval_wholly_on_the_claims_side_is_yes_and_wholly_against_it_no():
    assert judge(Evidence(83.0, 72.0, 93.0), 70.0)[0] == YES
    assert judge(Evidence(85.0, 64.0, 94.8), 95.0)[0] == NO
    assert judge(Evidence(3.0, 2.6, 3.4), 5.0, above=False)[0] == YES  # "falls": below the healthy value
    assert judge(Evidence(5.4, 5.2, 5.6), 5.0, above=False)[0] == NO


def test_an_interval_that_holds_the_bar_is_not_shown_even_at_its_edge():
    assert judge(Evidence(83.0, 66.0, 93.0), 70.0) == (NOT_SHOWN, "the interval holds the bar (70)")
    assert judge(Evidence(-0.4, -1.2, 0.0), 0.0)[0] == NOT_SHOWN  # touching 0 is not beyond it
    assert judge(Evidence(70.0, 70.0, 90.0), 70.0)[0] == NOT_SHOWN  # "more than 70 %": 70 itself is not
    assert judge(Evidence(100.0, NAN, NAN), 95.0) == (NOT_SHOWN, "no interval")


def test_a_comparison_needs_its_sign_test_to_agree():
    agreeing = Evidence(10.0, 4.0, 17.2, wins=10, losses=0, p=0.00195, test="sign test over sets")
    assert judge(agreeing, 0.0)[0] == YES
    few = Evidence(14.4, 1.9, 34.4, wins=4, losses=0, p=0.125, test="sign test over sets")
    verdict, why = judge(few, 0.0)
    assert verdict == NOT_SHOWN and "disagrees" in why and "p = 0.125, 4 sets differ" in why
    assert judge(Evidence(-9.3, -22.9, -0.7, wins=0, losses=9, p=0.0039, test="sign test"), 0.0)[0] == NO
    majority_against = Evidence(2.0, 0.5, 4.0, wins=2, losses=9, p=0.03, test="sign test")  # few large wins
    assert judge(majority_against, 0.0)[0] == NOT_SHOWN


def test_a_comparison_on_one_set_is_decided_by_its_test_over_the_runs():
    assert judge(Evidence(30.0, NAN, NAN, wins=1, losses=0, p=0.02, test="Fisher"), 0.0)[0] == YES
    assert judge(Evidence(30.0, NAN, NAN, wins=1, losses=0, p=0.2, test="Fisher"), 0.0)[0] == NOT_SHOWN
    assert judge(Evidence(0.0, NAN, NAN, wins=0, losses=0, p=1.0, test="Fisher"), 0.0)[0] == NOT_SHOWN


def test_every_word_has_one_bar_with_its_reason():
    assert {"reach the goal", "almost all", "more than 70 %"} <= set(BARS)
    assert all(bar.reason and bar.on for bar in BARS.values())


def test_a_calibration_target_says_so_and_gives_no_verdict():
    rows = findings.findings(evidence_study())
    calibrated = [(r["robot"], r["levels"], r["claim"].split(":")[0]) for r in rows if r["verdict"] == CALIBRATION]
    assert calibrated == [("lizard", "0", "Healthy robots reach the goal with r."),
                          ("quadropod", "0", "Healthy robots reach the goal with r."),
                          ("lizard", "1", "Lizard")]
    assert all("not evidence" in r["why"] for r in rows if r["verdict"] == CALIBRATION)
    pooled_a = next(r for r in rows if r["claim"].startswith("Lizard: a") and r["levels"] == "1-3")
    assert "includes the calibrated level 1 (14 of 30 sets)" in pooled_a["why"]
    other_seed = next(r for r in rows if r["ours"].startswith("seed2017"))
    assert other_seed["verdict"] == NO and "17/20" in other_seed["ours"]  # another learning is evidence


def test_a_difference_within_the_learnings_spread_is_marked():
    rows = findings.findings(evidence_study())
    level1 = next(r for r in rows if r["claim"].startswith("a beats m") and r["robot"] == "lizard" and r["levels"] == "1")
    assert "the seeds' spread between learnings (10.0) exceeds" in level1["why"]
    quadropod = next(r for r in rows if r["claim"].startswith("a beats r") and r["robot"] == "quadropod")
    assert "spread" not in quadropod["why"]  # the seeds scenario has no Quadropod


def test_a_study_folder_of_the_same_tables_elsewhere_prints_the_same(tmp_path):
    full = tmp_path / "docs/full"
    shutil.copytree(EVIDENCE, full)
    shutil.copytree(ROOT / "docs/scenarios/seeds", tmp_path / "docs/scenarios/seeds")
    shutil.copytree(ROOT / "docs/morphology", tmp_path / "docs/morphology")
    run = subprocess.run([sys.executable, "-m", "modexp.findings", str(full)], capture_output=True, text=True)
    assert run.returncode == 0 and run.stdout == findings.markdown(evidence_study())


@pytest.mark.parametrize("args", [["nowhere"], [str(EVIDENCE), "--seeds", "nowhere"]])
def test_a_missing_table_is_one_clear_error(args):
    run = subprocess.run([sys.executable, "-m", "modexp.findings", *args], capture_output=True, text=True)
    assert run.returncode != 0 and run.stderr.startswith("modexp.findings: ") and "nowhere" in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
