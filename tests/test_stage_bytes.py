"""Keys move with a stage's version, not its source text (modexp.study): this test is what makes
that safe. It computes each stored stage's bytes on the smoke study and under every setting that
changes a stage's results (each primitives.start, the task-based learner, rrt.exhausted,
rrt.turned_over) and compares them with tests/data/stage_bytes.json. Bytes that moved under an
unchanged version fail, naming the stage: bump its version in modexp.study.STAGES (its results
are new; every study recomputes it) or find what changed them. After a bump, rewrite the record
with `MODEXP_STAGE_BYTES=update pytest tests/test_stage_bytes.py`. The Warp backend is not in it:
its bytes are float32 GPU arithmetic, keyed by the mujoco-warp and warp-lang versions as well."""

import hashlib
import json
import os
from pathlib import Path

import pytest

from conftest import ROOT, snakemake  # and the smoke_study fixture

from modexp import study

RECORD = ROOT / "tests/data/stage_bytes.json"
# Each variant's overlay and the files it asks for: the stages its setting reads, on the Quadropod.
Q = "results/primitives/quadropod"
VARIANTS = {
    "chained": ("primitives: {start: chained}", [f"{Q}/predefined.json", f"{Q}/adapted/2.json", f"{Q}/taskbased/2.json"]),
    "single": ("primitives: {taskbased_learner: single}", [f"{Q}/taskbased/2.json"]),
    "keep": ("rrt: {exhausted: keep}", ["results/trials/quadropod/r/2.csv"]),
    "robot": ("rrt: {turned_over: robot}", ["results/trials/quadropod/m/2.csv"]),
}


def stage_bytes(workdir: Path) -> dict[str, str]:
    """Per stage, one hash of the bytes of every stored output in the folder (not logs, benchmarks
    or the key's record), keys told apart by their record (written by the views)."""
    found: dict[str, list] = {}
    for record in sorted((workdir / study.STORE).glob(f"*/{study.KEY_RECORD}")):
        stage, folder = json.loads(record.read_text())["stage"], record.parent
        for file in sorted(folder.rglob("*")):
            if file.is_file() and file.name != study.KEY_RECORD and file.relative_to(folder).parts[0] not in ("logs", "benchmarks"):
                found.setdefault(stage, []).append(hashlib.sha256(file.read_bytes()).hexdigest())
    return {stage: hashlib.sha256("".join(sorted(hashes)).encode()).hexdigest()[:16] for stage, hashes in found.items()}


@pytest.fixture(scope="module")
def measured(smoke_study, tmp_path_factory):
    bytes_of = {"default": stage_bytes(smoke_study)}
    for name, (overlay, targets) in VARIANTS.items():
        workdir = tmp_path_factory.mktemp(name)
        (workdir / "overlay.yaml").write_text(overlay + "\n")
        run = snakemake(workdir, *targets, overlays=[workdir / "overlay.yaml"])
        assert run.returncode == 0, run.stderr[-3000:]
        bytes_of[name] = stage_bytes(workdir)
    return bytes_of


def test_no_stage_s_bytes_move_under_an_unchanged_version(measured):
    if os.environ.get("MODEXP_STAGE_BYTES") == "update":
        RECORD.write_text(json.dumps({"versions": study.VERSIONS, "bytes": measured}, indent=1, sort_keys=True) + "\n")
    recorded = json.loads(RECORD.read_text())
    moved = [f"{stage} ({variant})" for variant, stages in measured.items() for stage, digest in stages.items()
             if recorded["bytes"].get(variant, {}).get(stage) not in (None, digest)
             and recorded["versions"][stage] == study.VERSIONS[stage]]
    assert not moved, (f"the bytes of {', '.join(moved)} moved and the stage's version did not: bump it in"
                       " modexp.study.STAGES, then MODEXP_STAGE_BYTES=update pytest tests/test_stage_bytes.py")
    bumped = [stage for stage, version in study.VERSIONS.items() if recorded["versions"].get(stage) != version]
    assert not bumped, f"{bumped}: versions bumped, record not rewritten (MODEXP_STAGE_BYTES=update)"
    assert {variant: set(stages) for variant, stages in measured.items()} == \
        {variant: set(stages) for variant, stages in recorded["bytes"].items()}


def test_a_refactor_keeps_every_key_and_a_version_bump_moves_its_stage_and_what_follows():
    from modexp.config import load

    config = load(ROOT, ROOT / "config/smoke.yaml")
    now = study.Studies({study.PLAIN: config})
    bumped = study.Studies({study.PLAIN: config}, {**study.VERSIONS, "adapted": study.VERSIONS["adapted"] + 1})
    same = ("predefined", None), ("taskbased", None), ("evaluate", "r"), ("evaluate", "m")
    assert all(now.key(study.PLAIN, s, "lizard", r) == bumped.key(study.PLAIN, s, "lizard", r) for s, r in same)
    assert now.key(study.PLAIN, "adapted", "lizard") != bumped.key(study.PLAIN, "adapted", "lizard")
    assert now.key(study.PLAIN, "evaluate", "lizard", "a") != bumped.key(study.PLAIN, "evaluate", "lizard", "a")
