"""scripts/gpu_bundle.py: which pins the device image lacks (no network: the packing itself is
tried by hand, docs/scaling.md)."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import gpu_bundle  # noqa: E402


def test_the_pins_the_image_lacks_by_normalised_name_less_what_the_study_never_loads(tmp_path):
    constraints = tmp_path / "constraints.txt"
    constraints.write_text("# a comment naming numpy==1.0\nnumpy==2.4.6\nPyYAML==6.0.5\nmujoco==4.1.0\n"
                           "dm_control==1.0.53\nimageio-ffmpeg==0.8.2\nconnection_pool==0.0.3\n")
    image = tmp_path / "image.txt"
    image.write_text("# the image\nnumpy\npyyaml\nDM-Control\n")
    assert gpu_bundle.missing(constraints, image) == ["mujoco==4.1.0", "connection_pool==0.0.3"]


def test_every_package_the_study_imports_is_carried_or_in_the_image():
    """The project's own pins: MuJoCo, MuJoCo Warp, dm_control and Snakemake are not in the image."""
    carried = {gpu_bundle.name(p) for p in gpu_bundle.missing(ROOT / "constraints.txt", ROOT / "scripts/device_image.txt")}
    assert {"mujoco", "mujoco-core", "mujoco-warp", "warp-lang", "dm-control", "snakemake"} <= carried
    assert not {"numpy", "scipy", "pandas", "imageio-ffmpeg", "snakemake-executor-plugin-slurm"} & carried
