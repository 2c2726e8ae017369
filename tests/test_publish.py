"""scripts/publish.py on a fake work dir: all or nothing, the commit recorded, a dirty source
refused. Fast: no Snakemake."""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import publish  # noqa: E402


def source_repo(tmp_path: Path) -> tuple[Path, str]:
    repo = tmp_path / "src"
    repo.mkdir()
    git = ["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run(["git", "init", "-q", str(repo)], check=True)
    (repo / "code.py").write_text("x = 1\n")
    subprocess.run([*git, "add", "code.py"], check=True)
    subprocess.run([*git, "commit", "-qm", "c"], check=True)
    head = subprocess.run([*git, "rev-parse", "HEAD"], capture_output=True, text=True, check=True).stdout.strip()
    return repo, head


def comparison(tmp_path: Path, name="chains", leave_out=None) -> Path:
    work = tmp_path / "work"
    folder = work / "results" / "comparisons" / name
    folder.mkdir(parents=True)
    for file in publish.COMPARISON:
        if file != leave_out:
            (folder / file).write_text(f"{file}\n")
    return work


def test_a_comparison_is_copied_whole(tmp_path):
    source, _ = source_repo(tmp_path)
    work = comparison(tmp_path)
    dest = tmp_path / "docs" / "chains"
    assert publish.main(["comparison/chains", str(work), str(dest), "--source", str(source)]) == 0
    assert sorted(p.name for p in dest.iterdir()) == sorted(publish.COMPARISON)
    assert (dest / "paired.csv").read_text() == "paired.csv\n"


def test_a_missing_file_copies_nothing(tmp_path, capsys):
    source, _ = source_repo(tmp_path)
    work = comparison(tmp_path, leave_out="spread.csv")
    dest = tmp_path / "docs" / "chains"
    assert publish.main(["comparison/chains", str(work), str(dest), "--source", str(source)]) == 1
    assert "spread.csv" in capsys.readouterr().err
    assert not dest.exists()


def test_the_study_record_names_the_commit_and_a_dirty_source_is_refused(tmp_path, capsys):
    source, head = source_repo(tmp_path)
    results = tmp_path / "work" / "results"
    (results / "figures").mkdir(parents=True)
    (results / "figures" / "fig08_lizard_3.png").touch()
    for name, path in publish.wanted("study", results).items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(name)
    (results / "study.json").write_text(json.dumps({"config": {"seed": 2015}, "software": {}}))
    dest = tmp_path / "docs" / "full"
    (source / "code.py").write_text("x = 2\n")
    assert publish.main(["study", str(tmp_path / "work"), str(dest), "--source", str(source)]) == 1
    assert "changes no commit holds" in capsys.readouterr().err and not dest.exists()
    subprocess.run(["git", "-C", str(source), "checkout", "-q", "code.py"], check=True)
    assert publish.main(["study", str(tmp_path / "work"), str(dest), "--source", str(source)]) == 0
    record = json.loads((dest / "study.json").read_text())
    assert record["commit"] == head and record["config"] == {"seed": 2015}
    assert (dest / "fig08_lizard_3.png").is_file() and (dest / "sratio.csv").read_text() == "sratio.csv"


def test_an_unknown_kind_is_an_error(tmp_path, capsys):
    source, _ = source_repo(tmp_path)
    assert publish.main(["tables", str(tmp_path), str(tmp_path / "d"), "--source", str(source)]) == 1
    assert "not a kind of output" in capsys.readouterr().err
