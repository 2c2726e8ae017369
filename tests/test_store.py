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
    assert "results/comparisons/three/p3wide/primitives/lizard/predefined.json" in \
        (results / "comparisons/three/p3wide/stored/predefined.csv").read_text()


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
                              str(smoke_study), "--cores", "1", *form], capture_output=True, text=True, cwd=ROOT)
        assert run.returncode == 0, run.stderr[-3000:]
        pages.append((tmp_path / form[-1].split("=")[-1].split("/")[-1]).read_text(errors="ignore"))
    for html in pages:
        assert "PSO (4 particles" in html and "PSO (20 particles" not in html


def test_a_dry_run_in_a_fresh_folder_writes_no_file(tmp_path):
    run = snakemake(tmp_path, "-n")
    assert run.returncode == 0, run.stderr[-3000:]
    written = [os.path.relpath(os.path.join(d, f), tmp_path) for d, _, files in os.walk(tmp_path) for f in files]
    assert [f for f in written if not f.startswith(".snakemake")] == [], written


def test_view_links_a_study_folder_to_the_store_and_keeps_a_result_it_would_lose(tmp_path, monkeypatch):
    from modexp import study

    monkeypatch.chdir(tmp_path)
    stored = tmp_path / "results/store/0123456789abcdef/primitives/lizard/predefined.json"
    stored.parent.mkdir(parents=True)
    stored.write_text("learned")
    pairs = [("results/primitives/lizard/predefined.json", str(stored.relative_to(tmp_path)))]
    study.view(pairs, "results/stored/predefined.csv")
    link = tmp_path / pairs[0][0]
    assert link.is_symlink() and link.read_text() == "learned" and not os.path.isabs(os.readlink(link))
    assert (tmp_path / "results/stored/predefined.csv").read_text().splitlines()[1] == ",".join(pairs[0])
    link.unlink()
    link.write_text("another result")  # a file of the layout before the store: not overwritten
    with pytest.raises(OSError, match="snakemake migrate"):
        study.view(pairs, "results/stored/predefined.csv")
    assert link.read_text() == "another result"


def test_migrate_moves_only_what_was_made_with_the_same_params(tmp_path):
    from modexp import study
    from modexp.config import ConfigError

    old, new = tmp_path / "results/primitives/lizard/predefined.json", tmp_path / "results/store/k/primitives/x.json"
    old.parent.mkdir(parents=True)
    old.write_text("learned")
    os.utime(old, (1000, 1000))
    records = {str(old): [repr(p) for p in ("settings", "code", "software", "robots")]}  # as Snakemake records them
    with pytest.raises(ConfigError, match="nothing was moved"):
        study.migrate([(old, new, ["settings", "other code"])], records.get)
    assert old.is_file() and not new.exists()
    assert study.migrate([(old, new, ["settings", "code"])], records.get) == [f"{old} -> {new}"]
    assert new.read_text() == "learned" and new.stat().st_mtime == 1000 and not old.exists()


def test_a_study_of_the_layout_before_the_store_migrates_recomputing_nothing(smoke_study, tmp_path):
    """The smoke study put back in the layout before the store (each file where the study shows
    it, with Snakemake's record of it as that layout wrote it: software mujoco and numpy only),
    then `snakemake migrate`: it moves them into the store, and nothing is computed again."""
    import json

    from modexp import study
    from modexp.config import load

    workdir = tmp_path / "study"
    shutil.copytree(smoke_study, workdir, symlinks=True)
    config = load(ROOT, ROOT / "config/smoke.yaml")
    new, legacy = (repr(study.software(config, names)) for names in (study.SOFTWARE, study.LEGACY_SOFTWARE))
    metadata = str(workdir / ".snakemake/metadata")
    for table in (workdir / "results/stored").glob("*.csv"):
        for line in table.read_text().splitlines()[1:]:
            shown, stored = line.split(",")
            (workdir / shown).unlink()
            (workdir / stored).rename(workdir / shown)
            record = json.loads(study.record_path(stored, metadata).read_text())
            record["params"] = [legacy if p == new else p for p in record["params"]]
            study.record_path(shown, metadata).write_text(json.dumps(record))
        table.unlink()
    moved = snakemake(workdir, "migrate")
    assert moved.returncode == 0 and "migrate: moved" in moved.stdout + moved.stderr, moved.stderr[-3000:]
    plans_nothing_computed(workdir, target="all")


def test_two_robots_of_the_same_bytes_share_a_key_and_each_runs_with_a_study_that_models_it(tmp_path):
    from modexp import config as cfg, study
    from modexp.provenance import code_hash

    shutil.copy(ROOT / "config/robots/quadropod.yaml", tmp_path / "twin.yaml")
    plain = cfg.load(ROOT, ROOT / "config/smoke.yaml")
    twin = cfg.load(ROOT, ROOT / "config/smoke.yaml", {"robots": ["twin"], "robot_dir": [str(tmp_path)]})
    twin_root = study.scenario_root("pair", "twin")
    studies = study.Studies({study.PLAIN: plain, twin_root: twin},
                            {stage.command: code_hash(stage.command) for stage in study.STAGES.values()})
    key = studies.key(study.PLAIN, "predefined", "quadropod")
    assert studies.key(twin_root, "predefined", "twin") == key  # computed once
    assert studies.root_of(key, "quadropod") == study.PLAIN
    assert studies.root_of(key, "twin") == twin_root  # the plain study has no twin.yaml
    with pytest.raises(study.ConfigError, match="no stage of lizard"):
        studies.root_of(key, "lizard")


def test_migrate_finds_a_scenario_s_old_files_where_the_layout_before_kept_them():
    """Before scenarios moved into their comparison's folder, a scenario's study was
    results/scenarios/{name}/: `migrate` looks for its files there."""
    from modexp import config as cfg, study
    from modexp.provenance import code_hash

    plain = cfg.load(ROOT, ROOT / "config/smoke.yaml")
    p3 = cfg.load(ROOT, ROOT / "config/smoke.yaml", {"pso": {"iterations": 3}})
    root = study.scenario_root("three", "p3")
    studies = study.Studies({study.PLAIN: plain, root: p3},
                            {stage.command: code_hash(stage.command) for stage in study.STAGES.values()})
    assert root == "results/comparisons/three/p3/"
    assert studies.legacy_path(root, "predefined", "quadropod") == "results/scenarios/p3/primitives/quadropod/predefined.json"
    assert studies.legacy_path(root, "scene", "quadropod") == "results/scenes/quadropod.xml"  # the plain study's key
