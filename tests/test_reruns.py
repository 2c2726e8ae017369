"""A study reruns only what a change touches (issues 23 and 27), on the finished smoke study:
dry runs after a change of the scene, of code, of the shard size, of the folder; rule-name
options; the store's keys; nested --config; scenarios that share what they do not change."""

import re
import shutil
import subprocess
import sys

import pandas as pd
import pytest

from conftest import ROOT, SCENARIOS, WIDE, scenario_file, snakemake  # and the scenario_study fixture
from test_workflow import planned

LEARNING = {"model", "predefined", "adapted", "taskbased", "realitygap"}


def checkout_copy(tmp_path):
    """The workflow and package of this checkout, copied, to edit code without touching it."""
    copy = tmp_path / "checkout"
    copy.mkdir()
    for part in ("Snakefile", "workflow", "src", "config", "profiles"):
        (shutil.copytree if (ROOT / part).is_dir() else shutil.copy2)(ROOT / part, copy / part)
    return copy


def dry_run(snakefile_root, workdir, *args, overlays=()):
    cmd = [sys.executable, "-m", "snakemake", "-n", "--snakefile", str(snakefile_root / "Snakefile"), "--directory",
           str(workdir), "--configfile", str(ROOT / "config/smoke.yaml"), *map(str, overlays), "--cores", "2", *args]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)


def test_a_wider_wall_reruns_the_evaluation_and_no_learning(smoke_study, tmp_path):
    overlay = tmp_path / "wide.yaml"
    overlay.write_text(WIDE + "\n")
    jobs = planned(snakemake(smoke_study, "-n", overlays=[overlay]))
    assert jobs.get("evaluate", 0) > 0 and jobs.get("scene") == 2 and not LEARNING & set(jobs)


def test_a_fig8_example_more_reruns_no_evaluation_and_no_fig13(smoke_study, tmp_path):
    overlay = tmp_path / "example.yaml"
    overlay.write_text("rrt: {examples: {quadropod: [2-6, none]}}\n")  # the healthy set: in the study already
    jobs = planned(snakemake(smoke_study, "-n", overlays=[overlay]))
    assert jobs.get("fig08", 0) >= 1 and not (LEARNING | {"evaluate", "execute", "fig13_runs"}) & set(jobs), jobs


def test_fig12s_budget_reruns_fig12_and_no_fig13(smoke_study, tmp_path):
    """Fig. 13 reads only the reality gap's spreads: Fig. 12's trials are not its input."""
    overlay = tmp_path / "trials.yaml"
    overlay.write_text("reality: {trials: 6}\n")
    jobs = planned(snakemake(smoke_study, "-n", overlays=[overlay]))
    assert jobs.get("realitygap") == 1 and "fig13_runs" not in jobs, jobs
    overlay.write_text("reality: {perturbation: {friction: 0.3}}\n")
    jobs = planned(snakemake(smoke_study, "-n", overlays=[overlay]))
    assert jobs.get("realitygap") == 1 and jobs.get("fig13_runs") == 1, jobs


@pytest.mark.parametrize("module", ["cli", "figures"])
def test_an_unused_function_in_the_cli_or_the_figures_reruns_no_learning_or_evaluation(smoke_study, tmp_path, module):
    copy = checkout_copy(tmp_path)
    with open(copy / f"src/modexp/{module}.py", "a") as source:
        source.write("\n\ndef unused(x):\n    return x + 1\n")
    jobs = planned(dry_run(copy, smoke_study))
    assert not (LEARNING | {"evaluate", "execute"}) & set(jobs), jobs


def test_a_change_to_the_planner_code_keeps_every_key(smoke_study, tmp_path):
    """Keys follow the stages' versions, not their source (tests/test_stage_bytes.py guards the bytes)."""
    copy = checkout_copy(tmp_path)
    source = copy / "src/modexp/rrt_mp.py"
    text = source.read_text()
    assert "def k_extended(" in text
    source.write_text(text.replace("def k_extended(rrt: dict) -> int:\n", "def k_extended(rrt: dict) -> int:\n"
                                   "    rrt = dict(rrt)\n", 1))
    assert source.read_text() != text
    jobs = planned(dry_run(copy, smoke_study))
    assert not (LEARNING | {"evaluate", "execute"}) & set(jobs), jobs


def test_a_study_copied_to_another_folder_reruns_nothing(smoke_study, tmp_path):
    copy = tmp_path / "moved"
    shutil.copytree(smoke_study, copy, symlinks=True)
    run = snakemake(copy, "-n")
    assert run.returncode == 0 and "Nothing to be done" in run.stdout + run.stderr, (run.stdout + run.stderr)[-2000:]


def test_the_shard_size_is_an_execution_choice(smoke_study, tmp_path):
    """Sets per cluster job are job groups (profiles/slurm, a cluster run: locally there are
    none); any size plans nothing on a finished study, and a study to run is grouped."""
    slurm = ("--workflow-profile", str(ROOT / "profiles/slurm"))
    for size in ("1", "10"):
        run = snakemake(smoke_study, "-n", *slurm, "--group-components", f"adapted={size}", f"evaluate={size}")
        assert run.returncode == 0 and "Nothing to be done" in run.stdout + run.stderr
    grouped, local = (snakemake(tmp_path, "-n", *extra) for extra in (slurm, ()))
    assert grouped.returncode == 0 and "Group job evaluate" in grouped.stdout + grouped.stderr
    assert local.returncode == 0 and "Group job" not in local.stdout + local.stderr
    run = snakemake(smoke_study, "-n", "--config", "shard=1")
    assert run.returncode != 0 and "shard: failure sets per cluster job are Snakemake job groups" in run.stdout + run.stderr


@pytest.mark.parametrize("threads", [1])
def test_rule_names_reach_every_job_of_a_stage(smoke_study, threads):
    """-R and --set-threads name a stage; Snakemake prints a job's threads only when above 1 (the study's are 2)."""
    run = snakemake(smoke_study, "-n", "-R", "adapted", "--set-threads", f"adapted={threads}")
    jobs = planned(run)
    assert jobs["adapted"] == 6  # every set's job, the figures' example sets included
    after = re.split(r"output: results/store/[0-9a-f]+/primitives/lizard/adapted/none.json", run.stdout)[1]
    block = re.split(r"\n\s*\[|\n\n", after)[0]  # up to the next job (its timestamp) or the job stats
    assert ("threads:" not in block) if threads == 1 else (f"threads: {threads}" in block), block


def test_a_run_with_another_config_writes_another_key_and_keeps_the_stored_one(smoke_study, tmp_path):
    """The store's guarantee, for root too: other PSO settings learn into another key; the
    study's stored primitives keep their bytes, and the folder links to what was asked last."""
    workdir = tmp_path / "study"
    shutil.copytree(smoke_study, workdir, symlinks=True)
    shown = workdir / "results/primitives/lizard/predefined.json"
    stored, before = shown.resolve(), shown.read_bytes()
    overlay = tmp_path / "other.yaml"
    overlay.write_text("pso: {particles: 5, iterations: 2}\nrobots: [lizard]\nfailures: {levels: [0]}\n")
    run = snakemake(workdir, "learn", overlays=[overlay])
    assert run.returncode == 0, run.stderr[-3000:]
    assert stored.read_bytes() == before and shown.resolve() != stored and shown.is_symlink()


def test_a_nested_config_value_reads_as_in_an_overlay_file(smoke_study):
    jobs = planned(snakemake(smoke_study, "-n", "--config", 'rrt={"k_max": 9}'))
    assert jobs.get("evaluate", 0) > 0 and not LEARNING & set(jobs)


@pytest.mark.parametrize("overlay,message", [
    ("scenarios: {bad name: {}}", "scenarios.bad name: a scenario's name"),
    ("scenarios: {wide: {rrt: {k_maxx: 3}}}", "scenarios.wide: rrt: Additional properties"),
    ("scenarios: {wide: {scenarios: {}}}", "scenarios.wide.scenarios"),
    ("scenarios: {wide: 3}", "scenarios.wide: an overlay is a mapping"),
])
def test_a_bad_scenario_is_named_with_its_key(tmp_path, overlay, message):
    path = tmp_path / "bad.yaml"
    path.write_text(overlay + "\n")
    run = snakemake(tmp_path, "-n", overlays=[path])
    assert run.returncode != 0 and message in run.stdout + run.stderr, (run.stdout + run.stderr)[-2000:]


def two_scenarios(tmp_path):
    """narrow, the study's own config, and wide, a wider wall: as in conftest's scenario_study."""
    return scenario_file(tmp_path / "two.yaml", {name: SCENARIOS[name] for name in ("narrow", "wide")})


def test_scenarios_learn_once_and_evaluate_each_scene(tmp_path):
    fresh = planned(snakemake(tmp_path / "fresh", "-n"))
    both = planned(snakemake(tmp_path / "fresh", "-n", "scenarios", overlays=[two_scenarios(tmp_path)]))
    for stage in ("predefined", "adapted", "taskbased"):
        assert both[stage] <= fresh[stage]
    assert both["evaluate"] >= 2 * (fresh["evaluate"] - 3)  # the Fig. 8 example's 3 evaluations, each scenario's own
    assert both["sratio"] == 2 and both["compare"] == 1


def test_scenarios_run_side_by_side_and_share_what_they_do_not_change(smoke_study, scenario_study, tmp_path):
    overlay = two_scenarios(tmp_path)
    jobs = planned(snakemake(smoke_study, "-n", "scenarios", overlays=[overlay]))
    assert not LEARNING & set(jobs) and jobs["evaluate"] >= 12  # the wide scene's own runs only
    # that plan ran in the scenario study (narrow and wide beside p3wide): this file adds its comparison
    workdir = tmp_path / "study"
    shutil.copytree(scenario_study, workdir, symlinks=True)
    run = snakemake(workdir, "scenarios", overlays=[overlay])
    assert run.returncode == 0, run.stderr[-3000:]
    assert not (LEARNING | {"scene", "evaluate"}) & set(planned(run))
    results = workdir / "results"
    narrow, wide = results / "comparisons/two/narrow/tables", results / "comparisons/two/wide/tables"
    assert (narrow / "sratio.csv").read_bytes() == (results / "tables/sratio.csv").read_bytes()
    assert (wide / "sratio.csv").is_file()
    assert (results / "comparisons/two/narrow/trials/lizard/m/none.csv").resolve() == (results / "trials/lizard/m/none.csv").resolve()
    compared = results / "comparisons/two"
    summary = pd.read_csv(compared / "summary.csv")
    assert list(summary.columns[:4]) == ["scenario", "robot", "level", "strategy"]
    assert set(summary.scenario) == {"narrow", "wide"} and (compared / "comparison.png").stat().st_size
    assert (results / "comparisons/two/wide/figures/fig10.png").stat().st_size
    paired = pd.read_csv(compared / "paired.csv").set_index(["measure", "pair"])
    assert {"narrow:a - narrow:m", "wide:a - wide:m", "wide:m - narrow:m"} <= set(paired.loc["success"].index)
    spread = pd.read_csv(compared / "spread.csv").set_index(["measure", "compared"])
    assert list(spread.columns[:3]) == ["robot", "levels", "narrow"] and {"a - m", "m"} <= set(spread.loc["success"].index)
    assert (spread.spread == (spread[["narrow", "wide"]].max(axis=1) - spread[["narrow", "wide"]].min(axis=1))).all()
    report = snakemake(workdir, "scenarios", "--report", "results/comparisons/two/report.html", overlays=[overlay])
    assert report.returncode == 0, report.stderr[-3000:]
    html = (results / "comparisons/two/report.html").read_text(errors="ignore")
    assert "comparison.png" in html and "Scenarios" in html
