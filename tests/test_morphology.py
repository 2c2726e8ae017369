"""Random module trees (modexp.morphology) and the morphology study (target `morphology`)."""

import subprocess
import sys

import mujoco
import numpy as np
import pandas as pd
import pytest

from conftest import ROOT, load_config, snakemake
from modexp import morphology, study
from modexp.config import ConfigError
from modexp.model import compile_model, model_xml
from modexp.robot import load_robot

# The acceptance overlay, healthy: the study's default levels, which the smoke config's
# [0, 1] would override; its summary and comparison read the healthy sets alone (the level-1
# sets were 15 of its 60 jobs, half its task-based learning and evaluation, and no test read them).
SMALL = "morphology: {count: 3, modules: [4, 6], seed: 7}\nfailures: {levels: [0]}\n"


def settings(**changes) -> dict:
    return {**load_config()["morphology"], **changes}


def written(tmp_path, **changes) -> dict:
    folder = tmp_path / "robots"
    return {name: load_robot(folder / f"{name}.yaml") for name in morphology.write(settings(**changes), folder)}


def test_the_same_settings_give_the_same_bytes_and_another_seed_other_robots():
    texts = morphology.generate(settings())
    assert list(texts) == [f"rand{k:02d}" for k in range(1, 21)] and texts == morphology.generate(settings())
    other = morphology.generate(settings(seed=2016))
    assert all(other[name] != texts[name] for name in texts)
    more = morphology.generate(settings(count=24))  # robot k is drawn from (seed, k): the first 20 stay
    assert len(more) == 24 and all(more[name] == texts[name] for name in texts)


def test_every_robot_passes_the_loader_and_no_two_modules_touch_at_rest(tmp_path):
    robots = written(tmp_path)
    config = load_config("smoke.yaml")
    for name, robot in robots.items():
        assert 5 <= robot.m <= 14 and morphology.touching(robot) is None
        model = compile_model(model_xml(robot, config))
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        ground = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "ground")
        between_modules = [c for c in data.contact[:data.ncon] if ground not in (c.geom1, c.geom2)]
        assert not between_modules, name
    sizes = [robot.m for robot in robots.values()]
    assert len(set(sizes)) > 5  # the sizes spread over the range


def test_the_settings_shape_the_trees(tmp_path):
    chains = written(tmp_path / "chains", branching=0.0, pitch_share=1.0, faces=["front", "left", "right"])
    for robot in chains.values():
        assert all(mod.parent in (None, mod.index - 1) for mod in robot.modules)  # each joins the last one
        assert all(mod.hinge == "pitch" for mod in robot.modules)
        assert all(abs(pos[2]) < 1e-9 for pos, _ in robot.frames().values())  # one layer
        assert morphology.shape(robot)["off_layer"] == 0
    bushes = written(tmp_path / "bushes", branching=1.0)
    assert sum(morphology.shape(r)["branch_points"] for r in bushes.values()) > \
        sum(morphology.shape(r)["branch_points"] for r in chains.values())
    assert sum(morphology.shape(r)["off_layer"] for r in bushes.values()) > 0  # all six faces: some go up or down


def test_a_file_is_rewritten_only_when_its_bytes_change(tmp_path):
    folder = tmp_path / "robots"
    morphology.write(settings(count=4), folder)
    before = {p.name: p.stat().st_mtime_ns for p in folder.glob("*.yaml")}
    morphology.write(settings(count=3), folder)  # a smaller count: rand04 goes, the rest stay untouched
    after = {p.name: p.stat().st_mtime_ns for p in folder.glob("*.yaml")}
    assert set(after) == {"rand01.yaml", "rand02.yaml", "rand03.yaml"}
    assert all(after[name] == before[name] for name in after)


@pytest.mark.parametrize("overlay,message", [
    ({"morphology": {"modules": [6, 4]}}, "morphology.modules: the least number of modules 6 is above the most 4"),
    ({"morphology": {"count": 0}}, "morphology.count"),
    ({"morphology": {"faces": ["sideways"]}}, "morphology.faces"),
])
def test_bad_settings_are_named_with_their_key(overlay, message):
    with pytest.raises(ConfigError, match=message.replace(".", r"\.")):
        load_config(overlay)


def test_the_study_runs_the_generated_robots_healthy_with_r_and_m(tmp_path):
    config = load_config()
    names = morphology.write(config["morphology"], tmp_path / morphology.FOLDER)
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(tmp_path)
        mine = study.morphology_config(config, ROOT, {}, names)
        assert mine["robots"] == names + ["dog", "sbot"] and mine["strategies"] == ["r", "m"]
        assert mine["failures"]["levels"] == [0] and mine["gallery"] == []
        asked = study.morphology_config(config, ROOT, {"strategies": ["r", "a", "m"]}, names)
        assert asked["strategies"] == ["r", "a", "m"]  # a when the user's overlays ask for it
        with pytest.raises(ConfigError, match="morphology.beside"):
            study.morphology_config(dict(config, morphology=dict(config["morphology"], beside=["rand02"])), ROOT, {},
                                    names)


# The morphology study on the smoke config, run once for the tests below.
@pytest.fixture(scope="module")
def morphology_study(tmp_path_factory):
    workdir = tmp_path_factory.mktemp("morphology")
    overlay = workdir / "m.yaml"
    overlay.write_text(SMALL)
    run = snakemake(workdir, "morphology", overlays=[overlay])
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir


def robot_files(workdir) -> dict:
    return {p.name: p.read_bytes() for p in sorted((workdir / "results/morphology/robots").glob("*.yaml"))}


def test_it_writes_three_robot_files_that_modexp_config_accepts(morphology_study, tmp_path):
    files = robot_files(morphology_study)
    assert list(files) == ["rand01.yaml", "rand02.yaml", "rand03.yaml"]
    overlay = tmp_path / "mine.yaml"
    overlay.write_text(f"robot_dir: {morphology_study / 'results/morphology/robots'}\nrobots: [rand01, rand02, rand03]\n")
    run = subprocess.run([sys.executable, "-m", "modexp", "config", str(overlay)], capture_output=True, text=True,
                         cwd=ROOT)
    assert run.returncode == 0 and "robots ['rand01', 'rand02', 'rand03']" in run.stdout, run.stderr


def test_it_writes_the_summary_with_r_and_m_per_robot_a_figure_and_the_report(morphology_study):
    results = morphology_study / "results/morphology"
    summary = pd.read_csv(results / "summary.csv")
    robots = ["rand01", "rand02", "rand03", "dog", "sbot"]
    assert list(summary.robot) == [robot for robot in robots for _ in "rm"] and list(summary.strategy) == ["r", "m"] * 5
    assert list(summary.columns[:7]) == ["robot", "modules", "strategy", "sratio", "mean_iterations", "median_speed",
                                         "hull"]
    r, m = summary[summary.strategy == "r"], summary[summary.strategy == "m"]
    assert r[["dd_left", "dd_forward", "dd_right", "dd_back"]].notna().any(axis=1).all()
    assert m[["dd_left", "dd_forward", "dd_right", "dd_back"]].isna().all().all() and (summary.hull >= 0).all()
    assert set(summary.modules[summary.robot.str.startswith("rand")]) <= {4, 5, 6}
    for name in ("morphology.png", "morphology.pdf", "gallery.png", "paired.csv"):
        assert (results / name).stat().st_size > 0
    overlay = morphology_study / "m.yaml"
    report = snakemake(morphology_study, "morphology", "--report", "results/morphology/report.html", overlays=[overlay])
    assert report.returncode == 0, report.stderr[-3000:]
    html = (results / "report.html").read_text(errors="ignore")
    assert "morphology.png" in html and "gallery.png" in html and "Morphology" in html


def test_paired_compares_m_with_r_robot_by_robot_and_pools_the_random_ones(morphology_study):
    results = morphology_study / "results/morphology"
    summary = pd.read_csv(results / "summary.csv").pivot(index="robot", columns="strategy", values="sratio")
    paired = pd.read_csv(results / "paired.csv")
    success = paired[paired.measure == "success"].set_index("robot")
    assert list(success.index) == ["random", "rand01", "rand02", "rand03", "dog", "sbot"]
    assert (success.pair == "m - r").all() and list(success.sets) == [3, 1, 1, 1, 1, 1]
    alone = success.drop("random")
    assert np.allclose(alone.difference, (summary.m - summary.r).loc[alone.index])
    assert (alone.test == "Fisher's exact test over runs").all() and alone.share_wins.isna().all()
    pooled = success.loc["random"]
    gain = (summary.m - summary.r).loc[["rand01", "rand02", "rand03"]]
    assert np.isclose(pooled.difference, gain.mean()) and pooled.wins == (gain > 0).sum()
    assert np.isclose(pooled.share_wins, 100 * pooled.wins / 3) and pooled.share_low <= pooled.share_wins <= pooled.share_high
    beats = ((alone.difference > 0) & (alone.p < 0.05)).loc[["rand01", "rand02", "rand03"]].sum()
    assert pooled.beats == beats and pooled.test == "sign test over sets"


def test_the_same_config_in_another_folder_writes_the_same_robots_and_seed_8_other_robots(morphology_study, tmp_path):
    """The robot files only: that learning and evaluation give the same bytes in another folder
    is test_workflow.py's thread-count test, on every result file of the smoke study."""
    overlay = tmp_path / "m.yaml"
    overlay.write_text(SMALL)
    names = list(robot_files(morphology_study))
    run = snakemake(tmp_path / "again", *[f"results/morphology/robots/{name}" for name in names], overlays=[overlay])
    assert run.returncode == 0, run.stderr[-3000:]
    assert robot_files(tmp_path / "again") == robot_files(morphology_study)
    overlay.write_text(SMALL.replace("seed: 7", "seed: 8"))
    assert snakemake(tmp_path / "other", "morphology", "-n", overlays=[overlay]).returncode == 0
    assert not robot_files(tmp_path / "other")  # a dry run writes no file
    other = morphology.generate(settings(count=3, modules=[4, 6], seed=8))
    assert len(other) == 3 and all(other[name[:-5]].encode() != text for name, text in robot_files(morphology_study).items())


def test_one_more_robot_runs_only_its_own_stages_and_fewer_run_nothing(morphology_study, tmp_path):
    from test_workflow import planned

    overlay = tmp_path / "m.yaml"
    overlay.write_text(SMALL.replace("count: 3", "count: 4"))
    jobs = planned(snakemake(morphology_study, "morphology", "-n", overlays=[overlay]))
    assert jobs["model"] == 1 and jobs["predefined"] == 1 and jobs["morphology_summary"] == 1
    assert "rand04.yaml" not in robot_files(morphology_study)  # a dry run writes no file: rule morphology_robot will
    overlay.write_text(SMALL)
    run = snakemake(morphology_study, "morphology", "-n", overlays=[overlay])
    assert "Nothing to be done" in run.stdout + run.stderr
    assert list(robot_files(morphology_study)) == ["rand01.yaml", "rand02.yaml", "rand03.yaml"]


def test_a_bad_setting_stops_snakemake_with_its_key(tmp_path):
    overlay = tmp_path / "bad.yaml"
    overlay.write_text("morphology: {count: 3, modules: [6, 4]}\n")
    run = snakemake(tmp_path, "morphology", "-n", overlays=[overlay])
    assert run.returncode != 0 and "config: morphology.modules: the least number" in run.stdout + run.stderr

