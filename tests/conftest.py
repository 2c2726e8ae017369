from pathlib import Path

import pytest

from modexp.config import SCHEMA as SCHEMA_PATH, load, robot_path
from modexp.primitive import Learner
from modexp.robot import load_robot

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / SCHEMA_PATH


def load_config(*overlays) -> dict:
    """config/config.yaml with overlays merged as Snakemake merges --configfile, validated."""
    return load(ROOT, *overlays)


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
