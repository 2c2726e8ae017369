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
Q = "primitives/quadropod"
VARIANTS = {
    "chained": ("{primitives: {start: chained}}", [f"{Q}/predefined.json", f"{Q}/adapted/2.json", f"{Q}/taskbased/2.json"]),
    "single": ("{primitives: {taskbased_learner: single}}", [f"{Q}/taskbased/2.json"]),
    "keep": ("{rrt: {exhausted: keep}}", ["trials/quadropod/r/2.csv"]),
    "robot": ("{rrt: {turned_over: robot}}", ["trials/quadropod/m/2.csv"]),
}


def stage_bytes(workdir: Path, by_variant: bool = False) -> dict:
    """Per stage, one hash of the bytes of every stored output in the folder (not logs, benchmarks
    or the key's record), keys told apart by their record (written by the views); `by_variant`:
    per scenario whose folder shows the key (a key shared with the default study is not counted)."""
    shown: dict[str, set] = {}
    if by_variant:
        for link in (workdir / "results/comparisons/variants").rglob("*"):
            if link.is_symlink():
                shown.setdefault(study.key_in(os.readlink(link)), set()).add(link.relative_to(workdir).parts[3])
    found: dict = {}
    for record in sorted((workdir / study.STORE).glob(f"*/{study.KEY_RECORD}")):
        parts, folder = json.loads(record.read_text()), record.parent
        for variant in (shown.get(folder.name, ()) if by_variant else ["all"]):
            for file in sorted(folder.rglob("*")):
                if file.is_file() and file.name != study.KEY_RECORD and \
                        file.relative_to(folder).parts[0] not in ("logs", "benchmarks"):
                    found.setdefault(variant, {}).setdefault(parts["stage"], []).append(
                        hashlib.sha256(file.read_bytes()).hexdigest())
    digests = {variant: {stage: hashlib.sha256("".join(sorted(h)).encode()).hexdigest()[:16] for stage, h in stages.items()}
               for variant, stages in found.items()}
    return digests if by_variant else digests.get("all", {})


@pytest.fixture(scope="module")
def measured(smoke_study, tmp_path_factory):
    """The variants as scenarios of one run, in one folder: each key's record names its stage."""
    bytes_of = {"default": stage_bytes(smoke_study)}
    workdir = tmp_path_factory.mktemp("variants")
    scenarios = workdir / "variants.yaml"
    scenarios.write_text("scenarios:\n" + "".join(f"  {name}: {overlay}\n" for name, (overlay, _) in VARIANTS.items()))
    targets = [f"results/comparisons/variants/{name}/{path}" for name, (_, paths) in VARIANTS.items() for path in paths]
    run = snakemake(workdir, *targets, overlays=[scenarios])
    assert run.returncode == 0, run.stderr[-3000:]
    found = stage_bytes(workdir, by_variant=True)
    return bytes_of | {name: found[name] for name in VARIANTS}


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
