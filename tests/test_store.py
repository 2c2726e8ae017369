"""Results stored by what produced them (issue 34): on a finished smoke `scenarios` run (the
scenario_study fixture of conftest.py: narrow, wide and p3wide), an ordinary edit of the scenario
file (removing, reordering, renaming a scenario, moving its overlay into the base config) plans
no learning or evaluation; comparisons of two scenario files live side by side; forcing a stage
works; --report in either form; a dry run writes nothing."""

import os
import shutil
import subprocess
import sys

import pytest

from conftest import P3, ROOT, SCENARIOS, scenario_file, snakemake  # and the scenario_study fixture
from test_workflow import planned

COMPUTED = {"model", "scene", "predefined", "adapted", "taskbased", "evaluate", "execute", "realitygap"}


def plans_nothing_computed(workdir, *overlays, target="scenarios"):
    jobs = planned(snakemake(workdir, "-n", target, overlays=overlays))
    assert not COMPUTED & set(jobs), jobs
    return jobs


@pytest.mark.parametrize("edit", ["removed", "reordered", "renamed"])
def test_an_edit_of_the_scenario_file_plans_no_learning_or_evaluation(scenario_study, tmp_path, edit):
    # removed and renamed: wide, the first holder of the scenes' key it shares with p3wide
    narrow, wide, p3wide = SCENARIOS.values()
    scenarios = {"removed": {"narrow": narrow, "p3wide": p3wide},
                 "reordered": dict(reversed(list(SCENARIOS.items()))),
                 "renamed": {"narrow": narrow, "widex": wide, "p3wide": p3wide}}[edit]
    plans_nothing_computed(scenario_study, scenario_file(tmp_path / "three.yaml", scenarios))


def test_a_scenario_overlay_moved_into_the_base_config_plans_no_learning_or_evaluation(scenario_study, tmp_path):
    base = tmp_path / "base.yaml"
    base.write_text(P3 + "\n")
    plans_nothing_computed(scenario_study, base, target="learn")


def test_the_study_folder_links_to_the_store(scenario_study):
    results = scenario_study / "results"
    shown = results / "comparisons/three/p3wide/primitives/lizard/predefined.json"
    assert shown.is_symlink() and shown.resolve().is_relative_to((results / "store").resolve())
    plain = (results / "primitives/lizard/predefined.json").resolve()
    assert plain == (results / "comparisons/three/narrow/primitives/lizard/predefined.json").resolve()  # same key, one file
    assert shown.resolve() != plain
    assert (results / "comparisons/three/wide/primitives/lizard/predefined.json").resolve() == plain  # a wall learns nothing
    assert (results / "comparisons/three/wide/trials/lizard/r/none.csv").resolve() != (results / "trials/lizard/r/none.csv").resolve()
    scene = (results / "comparisons/three/wide/scenes/lizard.xml").resolve()
    assert scene == (results / "comparisons/three/p3wide/scenes/lizard.xml").resolve() != (results / "scenes/lizard.xml").resolve()


def test_two_scenario_files_keep_both_comparisons(scenario_study, tmp_path):
    """Each file's scenarios live in its comparison's folder: `other` names p3wide's overlay
    `narrow`, and three's narrow is neither overwritten nor re-rendered."""
    workdir = tmp_path / "study"
    shutil.copytree(scenario_study, workdir, symlinks=True)
    first = workdir / "results/comparisons/three"
    before = {p.relative_to(first): p.read_bytes() for p in first.rglob("*") if p.is_file()}
    assert {"summary.csv", "paired.csv", "spread.csv", "comparison.png"} <= {p.name for p in before}
    other = scenario_file(tmp_path / "other.yaml", {"narrow": SCENARIOS["p3wide"], "wide": SCENARIOS["wide"]})
    run = snakemake(workdir, "scenarios", overlays=[other])
    assert run.returncode == 0, run.stderr[-3000:]
    assert not {"predefined", "adapted", "taskbased", "evaluate"} & set(planned(run))  # three's keys
    compared = workdir / "results/comparisons/other"
    assert (compared / "summary.csv").is_file()
    assert (compared / "narrow/tables/sratio.csv").read_bytes() == (first / "p3wide/tables/sratio.csv").read_bytes()
    assert {p.relative_to(first): p.read_bytes() for p in first.rglob("*") if p.is_file()} == before
    again = snakemake(workdir, "-n", "scenarios", overlays=[scenario_file(tmp_path / "three.yaml", SCENARIOS)])
    assert again.returncode == 0 and not planned(again), planned(again)


def test_forcing_a_stage_reruns_it_and_what_follows(smoke_study):
    jobs = planned(snakemake(smoke_study, "-n", "-R", "adapted"))
    assert jobs["adapted"] == 6 and jobs["evaluate"] >= 5 and not {"predefined", "taskbased", "model"} & set(jobs), jobs


def test_report_in_either_argument_form_describes_the_study_that_ran(smoke_study, tmp_path):
    pages = []
    for form in (["--report", str(tmp_path / "a.html")], [f"--report={tmp_path / 'b.html'}"]):
        run = subprocess.run([sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory",
                              str(smoke_study), "--cores", "1", *form, "--configfile", str(ROOT / "config/smoke.yaml")],
                             capture_output=True, text=True, cwd=ROOT)
        assert run.returncode == 0, run.stderr[-3000:]
        pages.append((tmp_path / form[-1].split("=")[-1].split("/")[-1]).read_text(errors="ignore"))
    for html in pages:
        assert "PSO (4 particles" in html and "PSO (20 particles" not in html


def test_a_dry_run_in_a_fresh_folder_writes_no_file(tmp_path):
    run = snakemake(tmp_path, "-n")
    assert run.returncode == 0, run.stderr[-3000:]
    written = [os.path.relpath(os.path.join(d, f), tmp_path) for d, _, files in os.walk(tmp_path) for f in files]
    assert [f for f in written if not f.startswith(".snakemake")] == [], written


def test_view_links_a_study_folder_to_the_store_and_records_the_key(tmp_path, monkeypatch):
    from modexp import study

    monkeypatch.chdir(tmp_path)
    stored = tmp_path / "results/store/0123456789abcdef/primitives/lizard/predefined.json"
    stored.parent.mkdir(parents=True)
    stored.write_text("learned")
    pairs = [("results/primitives/lizard/predefined.json", str(stored.relative_to(tmp_path)))]
    assert study.current(*pairs[0])  # absent: Snakemake makes it anyway
    study.view(pairs, {"0123456789abcdef": {"stage": "predefined", "version": 1}})
    link = tmp_path / pairs[0][0]
    assert link.is_symlink() and link.read_text() == "learned" and not os.path.isabs(os.readlink(link))
    assert study.current(*pairs[0]) and study.read_record("0123456789abcdef")["stage"] == "predefined"
    link.unlink()
    link.write_text("an edit")
    assert not study.current(*pairs[0])
    study.view(pairs)
    assert link.is_symlink() and link.read_text() == "learned"


def test_a_moved_key_names_what_moved():
    from modexp import study

    old = {"stage": "evaluate", "version": 1, "settings": '{"rrt": {"k_max": 8}}', "software": '{"mujoco": "4.1.0"}',
           "primitives": "a" * 16}
    new = {**old, "version": 2, "settings": '{"rrt": {"k_max": 9}}', "primitives": "b" * 16}
    ups = {"a" * 16: {"settings": '{"pso": {"iterations": 2}}'}, "b" * 16: {"settings": '{"pso": {"iterations": 3}}'}}
    assert study.moved(old, new, ups.get, ups.get) == ["primitives: pso.iterations: 2 -> 3", "rrt.k_max: 8 -> 9",
                                                      "version 1 -> 2"]
    assert study.moved(None, new) == ["the old key has no record of what made it"]


def test_two_robots_of_the_same_bytes_share_a_key_and_each_runs_with_a_study_that_models_it(tmp_path):
    from modexp import config as cfg, study

    shutil.copy(ROOT / "config/robots/quadropod.yaml", tmp_path / "twin.yaml")
    plain = cfg.load(ROOT, ROOT / "config/smoke.yaml")
    twin = cfg.load(ROOT, ROOT / "config/smoke.yaml", {"robots": ["twin"], "robot_dir": [str(tmp_path)]})
    twin_root = study.scenario_root("pair", "twin")
    studies = study.Studies({study.PLAIN: plain, twin_root: twin})
    key = studies.key(study.PLAIN, "predefined", "quadropod")
    assert studies.key(twin_root, "predefined", "twin") == key  # computed once
    assert studies.root_of(key, "quadropod") == study.PLAIN
    assert studies.root_of(key, "twin") == twin_root  # the plain study has no twin.yaml
    with pytest.raises(study.ConfigError, match="no stage of lizard"):
        studies.root_of(key, "lizard")
