import re
import subprocess
import sys

import yaml

from modexp.reference import REFERENCE, markdown, missing_descriptions, type_of

from conftest import ROOT, SCHEMA


def test_every_config_key_has_a_description():
    assert missing_descriptions(yaml.safe_load(SCHEMA.read_text())) == []


def test_the_committed_reference_is_a_fresh_generation():
    assert (ROOT / REFERENCE).read_text() == markdown(ROOT), "stale: run python -m modexp.reference (make docs)"


def test_a_key_without_a_description_is_named():
    schema = {"properties": {"a": {"type": "integer", "description": "one"},
                             "b": {"type": "object", "properties": {"c": {"type": "number"}}, "description": "two"},
                             "d": {"type": "array", "items": {"properties": {"e": {"description": " "}}}}}}
    assert missing_descriptions(schema) == ["b.c", "d", "d[].e"]


def test_types_in_words_with_alternatives_lists_and_bounds():
    sample = {"oneOf": [{"type": ["integer", "null"], "minimum": 1},
                        {"type": "array", "items": {"type": ["integer", "null"], "minimum": 1}}]}
    assert type_of(sample, {}) == "integer or null (>= 1); or list of integer or null (>= 1)"
    assert type_of({"enum": ["a", "b"]}, {}) == "`a` \\| `b`"
    ranged = {"definitions": {"range": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}}}
    assert type_of({"$ref": "#/definitions/range"}, ranged) == "2 x number"


def test_check_mode_exits_1_when_stale(tmp_path):
    for path in (SCHEMA.relative_to(ROOT), "config/config.yaml"):
        (tmp_path / path).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / path).write_text((ROOT / path).read_text())
    (tmp_path / "docs").mkdir()
    (tmp_path / REFERENCE).write_text("old\n")
    check = [sys.executable, "-m", "modexp.reference", "--root", str(tmp_path), "--check"]
    stale = subprocess.run(check, capture_output=True, text=True)
    assert stale.returncode == 1 and "stale" in stale.stderr
    assert subprocess.run(check[:-1]).returncode == 0 and subprocess.run(check).returncode == 0


def test_the_readme_is_short_and_shows_the_pictures():
    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= 150
    assert "](docs/full/fig10.png)" in readme and "](docs/images/plan.gif)" in readme
    assert (ROOT / "docs/full/fig10.png").stat().st_size and (ROOT / "docs/images/plan.gif").stat().st_size


def test_every_link_and_picture_of_the_readme_and_the_docs_leads_to_a_file():
    for page in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        for target in re.findall(r"\[[^\]]*\]\(([^)#\s]+)(?:#[^)]*)?\)", page.read_text()):
            if "://" not in target:
                assert (page.parent / target).exists(), f"{page.relative_to(ROOT)}: {target}"
