"""The whole workflow on the smoke config, in a temporary directory, then its report."""

import hashlib
import subprocess
import sys

import mujoco
import pandas as pd
import pytest

from conftest import ROOT, snakemake  # and the smoke_study fixture, shared with test_render.py


def test_models_have_one_servo_per_module(smoke_study):
    assert mujoco.MjModel.from_xml_path(str(smoke_study / "results/models/lizard.xml")).nu == 14
    assert mujoco.MjModel.from_xml_path(str(smoke_study / "results/models/quadropod.xml")).nu == 9
    assert (smoke_study / "results/models/dog.png").stat().st_size > 0


def test_learning_and_evaluation_ran_for_every_strategy(smoke_study):
    results = smoke_study / "results"
    assert (results / "primitives/quadropod/predefined.json").exists()
    for strategy in "ram":
        trials = pd.read_csv(results / f"trials/quadropod/{strategy}/none.csv")
        assert len(trials) == 2 and set(trials.strategy) == {strategy}
    summary = pd.read_csv(results / "tables/summary.csv")
    assert set(summary.strategy) == {"r", "a", "m"} and set(summary.robot) == {"lizard", "quadropod"}


def test_report_holds_every_figure(smoke_study):
    for name in ("fig07", "fig08_quadropod_2-6", "fig09", "fig10", "fig10_budget", "fig11", "fig12", "convergence",
                 "survival", "hull"):
        assert (smoke_study / f"results/figures/{name}.png").stat().st_size > 0
        assert (smoke_study / f"results/figures/{name}.pdf").stat().st_size > 0
    run = snakemake(smoke_study, "--report", "results/report.html")
    assert run.returncode == 0, run.stderr[-3000:]
    html = (smoke_study / "results/report.html").read_text(errors="ignore")
    for name in ("fig07.png", "fig09.png", "fig10.png", "fig10_budget.png", "fig11.png", "fig12.png", "convergence.png",
                 "survival.png", "hull.png", "sratio.csv", "summary.csv", "budget.csv",
                 "fig10.csv", "speed.csv", "trials.csv", "rates.csv", "paired.csv", "survival.csv", "hull.csv"):
        assert name in html


def test_nothing_is_left_to_do_and_a_rerun_is_a_no_op(smoke_study):
    run = snakemake(smoke_study, "-n")
    assert run.returncode == 0 and "Nothing to be done" in run.stdout + run.stderr


@pytest.mark.parametrize("change", ["rrt: {k_max: 9}", "scene: {bounds: {x: [-5.0, 20.0], y: [-9.0, 9.0]}}",
                                    "scene: {goal: {x: 15.0, y: 1.0}}"])
def test_changing_the_planner_reruns_only_the_evaluation_and_what_follows(smoke_study, tmp_path, change):
    overlay = tmp_path / "planner.yaml"
    overlay.write_text(change + "\n")
    run = snakemake(smoke_study, "-n", overlays=[overlay])
    out = run.stdout + run.stderr
    assert run.returncode == 0
    jobs = {line.split()[0] for line in out.split("Job stats:")[1].split("Reasons")[0].splitlines()[3:]
            if line.strip()}
    assert "evaluate" in jobs and "sratio" in jobs
    assert not jobs & {"model", "predefined", "adapted", "taskbased"}


def planned(run) -> dict:
    """Job counts of a dry run's plan."""
    out = run.stdout + run.stderr
    assert run.returncode == 0, out[-3000:]
    if "Job stats:" not in out:
        return {}
    rows = out.split("Job stats:")[1].split("Reasons")[0].split("\ntotal")[0].splitlines()[3:]
    cells = [r.split() for r in rows]
    return {c[0]: int(c[1]) for c in cells if len(c) == 2 and c[1].isdigit() and c[0] != "total"}


def test_a_new_fig08_example_runs_only_its_own_set(smoke_study, tmp_path):
    overlay = tmp_path / "example.yaml"
    overlay.write_text('rrt: {examples: {quadropod: [2-6, "7"]}}\n')
    run = snakemake(smoke_study, "-n", overlays=[overlay])
    jobs = planned(run)
    assert jobs.get("evaluate") == 3 and "evaluate" in run.stdout and "broken=7" in run.stdout
    assert "sratio" not in jobs  # the example stays out of the study's tables


def test_changing_the_taskbased_learner_reruns_only_strategy_m(smoke_study, tmp_path):
    overlay = tmp_path / "learner.yaml"
    overlay.write_text("primitives: {taskbased_learner: single}\n")
    run = snakemake(smoke_study, "-n", overlays=[overlay])
    jobs = planned(run)
    assert jobs["taskbased"] == 6 and "predefined" not in jobs and "adapted" not in jobs  # 2 robots x 3 sets
    assert "evaluate" in jobs and "strategy=r" not in run.stdout and "strategy=a" not in run.stdout


def test_lint_is_clean_but_for_the_environment_lint_kept_on_purpose():
    """Every rule but lacks a conda environment or container (explained in workflow/rules/common.smk)."""
    run = subprocess.run([sys.executable, "-m", "snakemake", "--lint", "--snakefile", str(ROOT / "Snakefile")],
                         capture_output=True, text=True, cwd=ROOT)
    lints = [line.strip() for line in (run.stdout + run.stderr).splitlines() if line.startswith("    * ")]
    assert lints and set(lints) == {"* Specify a conda environment or container for each rule.:"}


def test_every_result_file_is_byte_identical_at_any_thread_count(smoke_study, tmp_path):
    """Results are pure functions of config, code and seed: no timings, no dependence on the
    threads (2 in the smoke study, 1 here) or the order jobs run in (one job per failure set)."""
    run = snakemake(tmp_path, "--config", "threads=1")
    assert run.returncode == 0, run.stderr[-3000:]

    def digests(root):
        files = [p for d in ("primitives", "trials", "tables", "figures") for p in (root / "results" / d).rglob("*")
                 if p.is_file()]
        files += list((root / "results/models").glob("*.xml")) + list((root / "results/scenes").glob("*.xml"))
        return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest() for p in files}

    one, two = digests(tmp_path), digests(smoke_study)
    assert len(two) > 50 and any(name.endswith(".pdf") for name in two) and one == two


def test_a_killed_run_leaves_a_lock_that_the_makefile_step_removes(tmp_path):
    """A make run (Snakemake under scripts/unlock_if_idle.py --run) SIGKILLed with its wrapper, as
    by the OOM killer: the next Snakemake stops with a LockException; the Makefile's step before
    each run keeps the lock while that run lives and removes it once it is dead."""
    import os
    import signal
    import time

    script = [sys.executable, str(ROOT / "scripts/unlock_if_idle.py"), "--directory", str(tmp_path)]
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(tmp_path),
           "--configfile", str(ROOT / "config/smoke.yaml"), "--cores", "1"]
    study = subprocess.Popen(script + ["--run"] + cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             start_new_session=True)
    record = tmp_path / ".snakemake/modexp-run.json"
    unlock = script + [str(ROOT / "config/smoke.yaml")]
    try:
        for _ in range(600):
            if record.exists() and "locks" in record.read_text():
                break
            time.sleep(0.1)
        assert "locks" in record.read_text()
        live = subprocess.run(unlock, capture_output=True, text=True, cwd=ROOT)
        assert live.returncode == 1 and "is alive" in live.stderr
    finally:
        os.killpg(study.pid, signal.SIGKILL)
        study.wait()
    target = ["models"]         # a rule name: the robot models and scenes, seconds
    assert "LockException" in (subprocess.run(cmd[:3] + target + cmd[3:], capture_output=True, text=True, cwd=ROOT).stderr)
    run = subprocess.run(unlock, capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0 and "removed the stale Snakemake lock" in run.stderr, run.stderr
    assert subprocess.run(cmd[:3] + target + cmd[3:], capture_output=True, text=True, cwd=ROOT).returncode == 0


def test_the_budget_extension_changes_nothing_defined_at_k_max(smoke_study, tmp_path):
    """With the goal near enough that some runs reach it by K_max and some only later, the
    study with the extension (k_extended: 2 x K_max) and without it (k_extended: K_max) has the
    same s-ratio tables, plans and trees; only reached_at tells them apart."""
    import shutil

    tables = {}
    for k_extended in (16, 8):
        workdir = tmp_path / f"k{k_extended}"
        shutil.copytree(smoke_study / "results", workdir / "results",
                        ignore=shutil.ignore_patterns("trials", "tables", "figures", "videos"))
        overlay = tmp_path / f"budget{k_extended}.yaml"
        overlay.write_text(f"scene: {{goal: {{x: 3.0, y: 1.0}}}}\nrrt: {{k_extended: {k_extended}}}\n")
        run = snakemake(workdir, "tables", overlays=[overlay])
        assert run.returncode == 0, run.stderr[-3000:]
        tables[k_extended] = workdir / "results"
    long, short = tables[16], tables[8]
    for name in ("tables/sratio.csv", "tables/summary.csv", "tables/fig10.csv", "tables/speed.csv"):
        assert (long / name).read_bytes() == (short / name).read_bytes(), name
    for path in (long / "trials").rglob("*.json"):
        assert path.read_bytes() == (short / path.relative_to(long)).read_bytes(), path
    trials = pd.read_csv(long / "tables/trials.csv")
    assert trials.success.any() and (trials.reached_at > 8).any()  # both kinds of run are in the study
    budget = pd.read_csv(long / "tables/budget.csv")
    assert sorted(budget.k.unique()) == [8, 16]
    at_k_max = budget[budget.k == 8].set_index(["robot", "strategy", "broken"]).sratio.sort_index()
    sratio = pd.read_csv(long / "tables/sratio.csv").set_index(["robot", "strategy", "broken"]).sratio.sort_index()
    assert at_k_max.equals(sratio)


# The smoke study's primitives and s-ratios at 97e8c10, the commit before issue 35's options
# (primitives.start, rrt.turned_over): with both defaults they must not change. Sets learned
# only since (Fig. 11's and Fig. 13's 3-7 and 2-6) are not here. A deliberate change of learning
# or planning changes them: say so in the commit and write the new digests here. Three changed
# with cost.distance (the Quadropod's adapted/6, taskbased/none, executed/r/2-6): in each only
# the last bit of a primitive's `displacement`, which BLAS's AVX-512 dot product had computed.
BEFORE_ISSUE_35 = {
    "results/primitives/lizard/adapted/3.json": "efbd75276d55dbe4ecadf53e45f0562daf1bbf4065ca42b823dcea75e15973f3",
    "results/primitives/lizard/adapted/none.json": "8e5faea80e256ebc8f8756937c637b706becdefb05fbaf7a73d4fbf46e3ae143",
    "results/primitives/lizard/executed/r/3-7.json": "6941f9d3e9ccce62ef7e62bf66a5975f449d1d15cdcf3a0369b8ef4ece4c4c34",
    "results/primitives/lizard/predefined.json": "3bbcc456ad05f35a5528cc997d651d98fe873af29ad8ece9f9c7bdd196983428",
    "results/primitives/lizard/taskbased/3.json": "c2e54c08bfeef6ef70241813729e59019a63c54a815a091728f0bd8cd99b8d67",
    "results/primitives/lizard/taskbased/none.json": "434615d03fa8d9578776e109f94f56e75750366e0946363b0d2c491acfe0ee04",
    "results/primitives/quadropod/adapted/6.json": "7049213c0f6dc9baa2c153c22192a2989c0a589e78df987b0341308dbd4ebc9b",
    "results/primitives/quadropod/adapted/none.json": "b772d97257d96308d38a54719ab0c1c0f7b5e4973119a153637f91fb91893bfe",
    "results/primitives/quadropod/executed/r/2-6.json": "59f56821b7fce9656f47e507498aec8700b2fa4194ffd47a8a010dfc5c2555a8",
    "results/primitives/quadropod/predefined.json": "21c31bd10903d64847ffd7dcc5e50b987caa47a26190c15931680273a6717198",
    "results/primitives/quadropod/taskbased/6.json": "93e2970eb563ff4275c1a779ac461343576d9124b0110eff4ceb5ca50dcf348b",
    "results/primitives/quadropod/taskbased/none.json": "d484bd5f6b50505f92633558407fc74df4b93eee3c132452879d78723aca99b6",
    "results/tables/sratio.csv": "59eb9018cc0b807dee25843c28da800aeb416747432f98f278ac62937e3363f2",
}


def test_with_both_defaults_the_primitives_and_sratios_are_those_before_issue_35(smoke_study):
    digests = {name: hashlib.sha256((smoke_study / name).read_bytes()).hexdigest() for name in BEFORE_ISSUE_35}
    assert digests == BEFORE_ISSUE_35
