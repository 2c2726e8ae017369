from pathlib import Path

import pytest

from modexp.config import SCHEMA as SCHEMA_PATH, load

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


def build_learner(config: dict, robot: str, tmp_dir: Path, threads: int = 1):
    from modexp.model import model_xml
    from modexp.primitive import Learner
    from modexp.robot import load_robot

    path = Path(tmp_dir) / f"{robot}.xml"
    path.write_text(model_xml(load_robot(ROOT / "config/robots" / f"{robot}.yaml"), config))
    return Learner.open(path, config, threads)


@pytest.fixture(scope="session")
def lizard(smoke_config, tmp_path_factory):
    """The Lizard's joints are not in MuJoCo's depth-first order: catches qpos mix-ups."""
    learner = build_learner(smoke_config, "lizard", tmp_path_factory.mktemp("models"))
    yield learner
    learner.sim.close()


@pytest.fixture(scope="session")
def quadropod(smoke_config, tmp_path_factory):
    learner = build_learner(smoke_config, "quadropod", tmp_path_factory.mktemp("models"))
    yield learner
    learner.sim.close()
