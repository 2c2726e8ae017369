import shutil
import subprocess
import sys

from modexp import blocks, findings

from conftest import ROOT

BEGIN, END = "<!-- begin: python -m modexp.findings docs/evidence -->\n", "<!-- end: python -m modexp.findings docs/evidence -->"


def a_root(tmp_path, table: str):
    """A workflow root with the evidence study's tables and one page holding `table` in its block."""
    for folder in ("docs/evidence", "docs/scenarios/seeds", "docs/morphology"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    page = tmp_path / "docs/page.md"
    page.write_text(f"# Findings\n\n{BEGIN}{table}{END}\n\nAfter.\n")
    return page


def fresh_table() -> str:
    return findings.markdown(findings.load(ROOT / "docs/evidence", ROOT / "docs/scenarios/seeds", ROOT / "docs/morphology"))


def test_a_stale_or_empty_block_is_rewritten_with_what_its_command_prints(tmp_path):
    fresh = fresh_table()
    for table in ("| an old table |\n", ""):
        page = a_root(tmp_path / str(len(table)), table)
        assert blocks.refresh(page.parents[1]) == ["docs/page.md: python -m modexp.findings docs/evidence"]
        assert page.read_text() == f"# Findings\n\n{BEGIN}{fresh}{END}\n\nAfter.\n"
    assert blocks.refresh(page.parents[1]) == []  # a second refresh finds nothing stale


def test_check_mode_names_the_stale_block_and_changes_nothing(tmp_path):
    page = a_root(tmp_path, "| an old table |\n")
    run = subprocess.run([sys.executable, "-m", "modexp.blocks", "--check", "--root", str(tmp_path)],
                         capture_output=True, text=True)
    assert run.returncode == 1 and "stale: docs/page.md: python -m modexp.findings docs/evidence" in run.stdout
    assert "an old table" in page.read_text()


def test_a_failing_command_is_one_error_and_leaves_the_page_as_it_was(tmp_path):
    page = a_root(tmp_path, "| an old table |\n")
    shutil.rmtree(tmp_path / "docs/evidence")
    before = page.read_text()
    run = subprocess.run([sys.executable, "-m", "modexp.blocks", "--root", str(tmp_path)], capture_output=True, text=True)
    assert run.returncode != 0 and run.stderr.startswith("modexp.blocks: python -m modexp.findings docs/evidence: ")
    assert len(run.stderr.strip().splitlines()) == 1 and page.read_text() == before

