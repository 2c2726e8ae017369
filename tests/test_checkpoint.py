"""scripts/checkpoint.py: a long run's finished files saved in parts and restored into a work
folder the machine lost, so that Snakemake recomputes none of them."""

import base64
import os
import shutil
import sys
from pathlib import Path

import pytest

from conftest import ROOT
from test_publish import source_repo
from test_store import plans_nothing_computed

sys.path.insert(0, str(ROOT / "scripts"))
import checkpoint  # noqa: E402


def work(tmp_path: Path) -> Path:
    """A work folder: a finished output, a running job's output (marked incomplete), its log, a temporary file."""
    folder = tmp_path / "work"
    for path, text in {"results/store/k1/primitives/q/a/1.json": "done", "results/store/k1/trials/q/a/2.json": "half",
                       "results/store/k1/logs/a/q/2.log": "started", "results/store/k1/trials/q/a/.2.json.x": "tmp",
                       "logs/resumes.txt": "run1\n"}.items():
        (folder / path).parent.mkdir(parents=True, exist_ok=True)
        (folder / path).write_text(text)
    os.symlink("store/k1/primitives/q/a/1.json", folder / "results/link.json")
    marker = folder / ".snakemake/incomplete" / base64.urlsafe_b64encode(b"results/store/k1/trials/q/a/2.json").decode()
    marker.parent.mkdir(parents=True)
    marker.write_text("")
    return folder


def test_save_keeps_finished_files_and_then_only_what_is_new_or_changed(tmp_path):
    source, head = source_repo(tmp_path)
    folder, saved = work(tmp_path), tmp_path / "checkpoint"
    assert checkpoint.main(["save", str(folder), str(saved), "--source", str(source)]) == 0
    listed = checkpoint.manifest(saved)
    assert sorted(listed) == ["logs/resumes.txt", "results/link.json", "results/store/k1/logs/a/q/2.log",
                              "results/store/k1/primitives/q/a/1.json"]  # not the incomplete output, nor the temporary
    assert (saved / "COMMIT").read_text().strip() == head
    (folder / "results/store/k1/logs/a/q/2.log").write_text("started and finished")
    (folder / ".snakemake/incomplete").rename(tmp_path / "done")
    assert checkpoint.main(["save", str(folder), str(saved), "--source", str(source)]) == 0
    second = {p for p, (_, part) in checkpoint.manifest(saved).items() if part == "part02.tar.xz"}
    assert second == {"results/store/k1/logs/a/q/2.log", "results/store/k1/trials/q/a/2.json"}
    assert checkpoint.save(folder, saved, source) == []  # nothing new


def test_restore_gives_back_the_last_saved_bytes_with_one_modification_time(tmp_path):
    source, _ = source_repo(tmp_path)
    folder, saved = work(tmp_path), tmp_path / "checkpoint"
    checkpoint.save(folder, saved, source)
    (folder / "results/store/k1/logs/a/q/2.log").write_text("finished")
    checkpoint.save(folder, saved, source)
    lost = tmp_path / "lost"
    assert checkpoint.main(["restore", str(saved), str(lost), "--source", str(source)]) == 0
    assert (lost / "results/store/k1/logs/a/q/2.log").read_text() == "finished"
    assert (lost / "results/link.json").is_symlink() and (lost / "results/link.json").read_text() == "done"
    assert not (lost / "results/store/k1/trials/q/a/2.json").exists()
    times = {p.lstat().st_mtime for p in (lost / "results").rglob("*") if not p.is_dir()}
    assert len(times) == 1
    assert "restored 4 files" in (lost / "logs/resumes.txt").read_text().splitlines()[-1]


def test_a_run_beside_a_published_study_saves_only_its_own_work_and_restores_over_it(tmp_path, capsys):
    """A long run in a folder the published study was restored into: `save --beside` packs none
    of the published bytes again, and `restore --onto` puts the run's files back over that study."""
    source, _ = source_repo(tmp_path)
    folder, published = work(tmp_path), tmp_path / "published"
    checkpoint.save(folder, published, source)
    (folder / "results/store/k2/trials/q/r/1.csv").parent.mkdir(parents=True)
    (folder / "results/store/k2/trials/q/r/1.csv").write_text("new work")
    run = tmp_path / "run"
    assert checkpoint.main(["save", str(folder), str(run), "--source", str(source), "--beside", str(published)]) == 0
    assert sorted(checkpoint.manifest(run)) == ["results/store/k2/trials/q/r/1.csv"]
    again = tmp_path / "again"
    checkpoint.restore(published, again, source)
    assert checkpoint.main(["restore", str(run), str(again), "--source", str(source)]) == 1  # not a lost folder
    assert checkpoint.main(["restore", str(run), str(again), "--source", str(source), "--onto"]) == 0
    assert (again / "results/store/k2/trials/q/r/1.csv").read_text() == "new work"
    assert (again / "results/store/k1/primitives/q/a/1.json").read_text() == "done"
    (again / "results/store/k2/trials/q/r/1.csv").write_text("other")
    assert checkpoint.main(["restore", str(run), str(again), "--source", str(source), "--onto"]) == 1
    assert "exists with other bytes" in capsys.readouterr().err


def test_restore_refuses_a_folder_that_holds_a_run_another_commit_or_changed_bytes(tmp_path, capsys):
    source, _ = source_repo(tmp_path)
    folder, saved = work(tmp_path), tmp_path / "checkpoint"
    checkpoint.save(folder, saved, source)
    assert checkpoint.main(["restore", str(saved), str(folder), "--source", str(source)]) == 1
    assert "work/results exists" in capsys.readouterr().err
    (saved / "COMMIT").write_text("0" * 40 + "\n")
    assert checkpoint.main(["restore", str(saved), str(tmp_path / "a"), "--source", str(source)]) == 1
    assert "holds a run of 0000" in capsys.readouterr().err
    checkpoint.save(folder, tmp_path / "other", source)
    lines = (tmp_path / "other" / checkpoint.MANIFEST).read_text().splitlines()
    lines[1] = lines[1].split("\t")[0] + "\t" + "f" * 64 + "\t" + lines[1].split("\t")[2]
    (tmp_path / "other" / checkpoint.MANIFEST).write_text("\n".join(lines) + "\n")
    assert checkpoint.main(["restore", str(tmp_path / "other"), str(tmp_path / "b"), "--source", str(source)]) == 1
    assert "nothing was restored" in capsys.readouterr().err and not (tmp_path / "b" / "results").exists()


def test_a_restored_smoke_study_plans_nothing_computed(smoke_study, tmp_path):
    source, _ = source_repo(tmp_path)
    checkpoint.save(smoke_study, tmp_path / "checkpoint", source)
    lost = tmp_path / "lost"
    checkpoint.restore(tmp_path / "checkpoint", lost, source)
    assert not (lost / ".snakemake").exists()
    plans_nothing_computed(lost, target="all")


def test_a_published_smoke_study_is_adopted_under_this_checkout_s_keys(smoke_study, tmp_path):
    """The rule `published` on an archive of the smoke study (packed as published/full is):
    every stored stage adopted; then nothing learned or evaluated. An archive whose stage
    version differs has that stage and what reads it left to compute, named with what moved."""
    import json

    from modexp import published, study
    from modexp.config import load, robot_path

    source, _ = source_repo(tmp_path)
    archive = tmp_path / "published/smoke"
    checkpoint.save(smoke_study, archive, source)
    config = load(ROOT, ROOT / "config/smoke.yaml")
    digests = {robot: study.digest(robot_path(config, robot)) for robot in ("lizard", "quadropod", "dog", "sbot")}
    (archive / published.VERSIONS).write_text(json.dumps({"versions": study.VERSIONS, "robots": digests}))
    done = published.restore(archive, tmp_path / "new", config, "smoke", ROOT / "workflow/schemas/config.schema.yaml")
    assert not done["left"] and {e["stage"] for e in done["adopted"]} == {*study.STAGES, "realitygap", "fig13"}, done
    jobs = plans_nothing_computed(tmp_path / "new", target="all")
    assert not [job for job in jobs if job.startswith("view_")], jobs  # the folder linked as the archive's was
    (archive / published.VERSIONS).write_text(json.dumps({"versions": {**study.VERSIONS, "adapted": 0},
                                                          "robots": digests}))
    again = published.restore(archive, tmp_path / "other", config, "smoke", ROOT / "workflow/schemas/config.schema.yaml")
    left = {(e["stage"], e["strategy"]) for e in again["left"]}
    assert left == {("adapted", None), ("evaluate", "a")}, again["left"]
    assert all(any(m.endswith("version 0 -> 1") for m in e["moved"]) for e in again["left"]), again["left"]
