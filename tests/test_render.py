"""The render stage: `snakemake videos` on the smoke study, the videos read back against their
plans and the config, the replay against the plan, and the one-line failure without OpenGL."""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, snakemake

PLAN = "results/trials/quadropod/{strategy}/2-6.json"  # the smoke study's Fig. 8 example (rrt.examples)
ROWS = {"quadropod": "2-6", "lizard": "3-7"}  # its Fig. 11 rows (figures.fig11, study robots only)


@pytest.fixture(scope="module")
def videos(smoke_study):
    run = snakemake(smoke_study, "videos")
    assert run.returncode == 0, run.stderr[-3000:]
    return smoke_study


def frames_and_size(path):
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = reader.__next__()
    count = sum(1 for _ in reader)
    return count, tuple(meta["size"])


def expected_frames(duration, render):
    """One frame every 1/fps s of simulated time from the start, then the hold on the last one."""
    return math.floor(duration * render["fps"] + 1e-9) + 1 + round(render["hold"] * render["fps"])


def test_the_videos_target_writes_every_video_gif_and_report_page(videos):
    out = videos / "results/videos"
    names = [f"plans/quadropod/{s}/2-6" for s in "ram"] + [f"fig11/{r}/{b}" for r, b in ROWS.items()]
    for name in names:
        for ext in ("mp4", "gif", "html"):
            assert (out / f"{name}.{ext}").stat().st_size > 1000, f"{name}.{ext}"
        assert 'src="data:video/mp4;base64,' in (out / f"{name}.html").read_text()
    assert not [p for p in out.rglob(".*")], "temporary files left behind"


@pytest.mark.parametrize("strategy", ["r", "m"])
def test_a_plan_video_has_one_frame_per_frame_time_at_the_configured_size(videos, smoke_config, strategy):
    from PIL import Image

    render = smoke_config["render"]
    plan = json.loads((videos / PLAN.format(strategy=strategy)).read_text())["plans"][0]
    duration = sum(step["tau"] for step in plan["steps"])
    video = videos / f"results/videos/plans/quadropod/{strategy}/2-6.mp4"
    assert frames_and_size(video) == (expected_frames(duration, render), (render["width"], render["height"]))
    gif = Image.open(video.with_suffix(".gif"))
    assert gif.size[0] == render["gif"]["width"]
    kept = math.floor((expected_frames(duration, render) - 1) * render["gif"]["fps"] / render["fps"]) + 1
    assert 1 < gif.n_frames <= kept  # Pillow merges the identical frames of the hold into one


def test_a_fig11_video_plays_each_panes_primitives_in_turn(videos, smoke_config):
    render, tau = smoke_config["render"], smoke_config["cpg"]["tau"]
    per_primitive = math.floor(tau * render["fps"] + 1e-9) + 1
    count, size = frames_and_size(videos / "results/videos/fig11/lizard/3-7.mp4")
    assert size == (render["width"], render["height"])  # four panes of half the size
    assert count == 4 * per_primitive + round(render["hold"] * render["fps"])


def test_the_replayed_plans_end_where_the_plans_recorded_it(smoke_study, smoke_config):
    """The render stage's replay (rrt_mp.replay_states, the planner's physics) ends at each
    run's recorded last pivot, and keeps one state per physics step of the plan."""
    from modexp import failure, render

    from modexp.primitive import Learner

    learner = Learner.open(smoke_study / "results/models/quadropod.xml", smoke_config)
    dt = learner.sim.model.opt.timestep
    checked = 0
    for strategy in "ram":
        details = json.loads((smoke_study / PLAN.format(strategy=strategy)).read_text())
        for plan in details["plans"]:
            steps = plan["steps"]
            states, step_of, end = render.replay_plan(learner, steps, failure.parse(details["broken"], learner.m))
            assert np.allclose(end, steps[-1]["pivot"], atol=1e-4)  # the plan stores pivots to 1e-4
            assert np.allclose(states[-1, 1:3] / learner.size, end)
            assert len(states) == round(sum(s["tau"] for s in steps) / dt) + 1 and step_of[-1] == len(steps) - 1
            checked += 1
    learner.sim.close()
    assert checked == 3 * smoke_config["rrt"]["runs"]


def test_a_config_that_did_not_make_the_plan_is_refused_before_drawing(smoke_study, smoke_config, tmp_path):
    from modexp import render

    details = json.loads((smoke_study / PLAN.format(strategy="a")).read_text())
    other = dict(smoke_config, module=dict(smoke_config["module"], size=0.2))
    with pytest.raises(ValueError, match="the replay ends at"):
        render.plan_video(details, 0, smoke_study / "results/models/quadropod.xml", other, tmp_path / "x.mp4")
    assert not list(tmp_path.iterdir())


def test_a_user_renders_one_run_with_the_model_found_beside_the_plan(videos, smoke_config, tmp_path):
    plan = videos / PLAN.format(strategy="a")
    out = tmp_path / "run1.mp4"
    run = subprocess.run([sys.executable, "-m", "modexp", "render", str(plan), "--run", "1", "--out", str(out),
                          "--configfile", "config/smoke.yaml"], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr[-3000:]
    steps = json.loads(plan.read_text())["plans"][1]["steps"]
    render = smoke_config["render"]
    assert frames_and_size(out)[0] == expected_frames(sum(s["tau"] for s in steps), render)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run1.mp4"]


def test_without_an_opengl_backend_the_render_fails_in_one_line_and_writes_nothing(smoke_study, tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "PYOPENGL_PLATFORM")}
    env["MUJOCO_GL"] = "glfw"  # an on-screen backend without a display: no GL context can start
    out = tmp_path / "plan.mp4"
    run = subprocess.run([sys.executable, "-m", "modexp", "render", str(smoke_study / PLAN.format(strategy="r")),
                          "--out", str(out), "--gif", str(tmp_path / "plan.gif"), "--configfile", "config/smoke.yaml"],
                         capture_output=True, text=True, cwd=ROOT, env=env)
    assert run.returncode != 0
    assert len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert "rendering needs an OpenGL backend: apt-get install" in run.stderr and "Traceback" not in run.stderr
    assert not list(tmp_path.iterdir())


def test_the_study_does_not_depend_on_the_videos(smoke_study):
    run = snakemake(smoke_study, "-n", "--forceall")
    assert run.returncode == 0, run.stderr[-3000:]
    assert "render_" not in run.stdout + run.stderr and "evaluate" in run.stdout + run.stderr
