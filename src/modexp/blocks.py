"""The tables docs/*.md holds as a command printed them, between markers that name the command.

A findings table is computed from a study's committed CSVs by one rule (modexp.findings,
modexp.chains); docs/ keeps the printed table so that it can be read, and
tests/test_findings.py fails when it is stale. This refreshes every such block in place, so
that publishing a study is one command, not a paste by hand:

    <!-- begin: python -m modexp.findings docs/full -->
    ...what `python -m modexp.findings docs/full` prints, run from the workflow's root...
    <!-- end: python -m modexp.findings docs/full -->

    python -m modexp.blocks            # rewrites each stale block (make docs)
    python -m modexp.blocks --check    # exits 1 naming each stale block
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from pathlib import Path

MODULES = ("modexp.findings", "modexp.chains")  # the commands a block may name
BLOCK = re.compile(rf"<!-- begin: python -m (?P<module>{'|'.join(map(re.escape, MODULES))}) (?P<args>[^>]*?) -->\n"
                   r"(?P<table>.*?)<!-- end: python -m (?P=module) (?P=args) -->", re.S)


def pages(root: Path) -> list[Path]:
    return sorted((root / "docs").glob("*.md"))


def committed(root: Path) -> list[tuple[str, str, str]]:
    """Every (module, arguments, table) that docs/*.md holds between a command's markers."""
    return [(m["module"], m["args"], m["table"]) for page in pages(root) for m in BLOCK.finditer(page.read_text())]


def printed(root: Path, module: str, args: str) -> str:
    """What the block's command prints now; its own error message when it fails."""
    run = subprocess.run([sys.executable, "-m", module, *args.split()], cwd=root, capture_output=True, text=True)
    if run.returncode:
        raise RuntimeError(f"python -m {module} {args}: {run.stderr.strip() or f'exit {run.returncode}'}")
    return run.stdout


def refresh(root: Path, write: bool = True) -> list[str]:
    """The blocks whose table differs from what their command prints, as 'page: command'; with
    `write`, each page is rewritten once, after every one of its commands has succeeded."""
    stale = []
    for page in pages(root):
        text = page.read_text()

        def fresh(m: re.Match) -> str:
            table = printed(root, m["module"], m["args"])
            if table != m["table"]:
                stale.append(f"{page.relative_to(root)}: python -m {m['module']} {m['args']}")
            start, end = m.span("table")
            return text[m.start():start] + table + text[end:m.end()]

        new = BLOCK.sub(fresh, text)
        if write and new != text:
            page.write_text(new)
    return stale


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m modexp.blocks", description=__doc__.splitlines()[0])
    p.add_argument("--root", type=Path, default=Path.cwd(), help="the workflow's root (default: here)")
    p.add_argument("--check", action="store_true", help="change nothing; exit 1 when a block is stale")
    args = p.parse_args(argv)
    if not (args.root / "docs").is_dir():
        sys.exit(f"modexp.blocks: {args.root}: no docs/ folder (run it from the workflow's root or give --root)")
    try:
        stale = refresh(args.root, write=not args.check)
    except RuntimeError as err:
        sys.exit(f"modexp.blocks: {err}")
    for block in stale:
        print(f"{'stale' if args.check else 'refreshed'}: {block}")
    return 1 if args.check and stale else 0


if __name__ == "__main__":
    raise SystemExit(main())
