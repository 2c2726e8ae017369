import subprocess
import sys
from pathlib import Path

import pytest

from modexp.config import SCHEMA as SCHEMA_PATH, load, robot_path
from modexp.primitive import Learner
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / SCHEMA_PATH


def load_config(*overlays) -> dict:
    """config/config.yaml with overlays (names in config/, or dicts) merged as Snakemake merges
    --configfile, validated."""
    return load(ROOT, *[o if isinstance(o, dict) else ROOT / "config" / o for o in overlays])


@pytest.fixture(scope="session")
def paper_config():
    return load_config()


@pytest.fixture(scope="session")
def smoke_config():
    return load_config("smoke.yaml")


def build_learner(config: dict, robot: str, threads: int = 1):
    return Learner.build(load_robot(robot_path(config, robot)), config, threads)


@pytest.fixture(scope="session")
def lizard(smoke_config):
    """The Lizard's joints are not in MuJoCo's depth-first order: catches qpos mix-ups."""
    learner = build_learner(smoke_config, "lizard")
    yield learner
    learner.sim.close()


@pytest.fixture(scope="session")
def quadropod(smoke_config):
    learner = build_learner(smoke_config, "quadropod")
    yield learner
    learner.sim.close()


def snakemake(workdir, *args, overlays=()):
    """Snakemake on this checkout's workflow in `workdir`, with the smoke config and overlays."""
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(workdir),
           "--configfile", str(ROOT / "config/smoke.yaml"), *map(str, overlays), "--cores", "2", *args]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)


@pytest.fixture(scope="session")
def smoke_study(tmp_path_factory):
    """The whole smoke study, run once for the workflow's and the videos' tests."""
    workdir = tmp_path_factory.mktemp("smoke")
    run = snakemake(workdir)
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir


# Scenarios on the finished smoke study, run once for the store's tests (tests/test_store.py) and
# the reruns' (tests/test_reruns.py): narrow is the study's own config (every key the plain study's),
# wide a wider wall (the study's learning, its own scenes and evaluation), p3wide 3 PSO iterations
# and the wider wall (its own learning and evaluation, wide's scenes). A key whose first holder is
# a scenario is shared with a later one (wide's scenes, with p3wide).
P3 = "pso: {iterations: 3}"
WIDE = "scene: {obstacles: [{x: 10.0, y: 0.0, length: 1.0, width: 4.0, height: 2.0}]}"
SCENARIOS = {"narrow": "{}", "wide": f"{{{WIDE}}}", "p3wide": f"{{{P3}, {WIDE}}}"}


def scenario_file(path, scenarios: dict):
    path.write_text("scenarios:\n" + "".join(f"  {name}: {overlay}\n" for name, overlay in scenarios.items()))
    return path


@pytest.fixture(scope="session")
def scenario_study(smoke_study, tmp_path_factory):
    """A copy of the smoke study with SCENARIOS run beside it (scenario file `three`)."""
    import shutil

    workdir = tmp_path_factory.mktemp("scenarios") / "study"
    shutil.copytree(smoke_study, workdir, symlinks=True)
    run = snakemake(workdir, "scenarios", overlays=[scenario_file(workdir.parent / "three.yaml", SCENARIOS)])
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir
