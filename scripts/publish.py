"""Copy a finished study's or comparison's outputs from its work directory into docs/ (issues
33 and 35), with the commit it ran from; nothing is copied when any of them is missing.

  .venv/bin/python scripts/publish.py study /work/full docs/full --source /work/full-src --report
  .venv/bin/python scripts/publish.py fig13 /work/full docs/fig13 --source /work/full-src
  .venv/bin/python scripts/publish.py comparison/chains /work/chains docs/scenarios/chains --source /work/full-src

`study`: the tables and figures (PNG; the PDFs stay in the work dir) the paper study writes, and
its `study.json` with `commit` added: the workflow's own record holds no commit (a commit is not
what a result depends on; its code is), so the copy in docs/ names the one it ran from. The
source's worktree must be clean. `--report` builds Snakemake's report with the source's workflow
(pass the study's config files after `--`) and copies it when it is under 5 MB.
`comparison/NAME`: a scenario file's comparison (results/comparisons/NAME/).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

TABLES = ("sratio", "summary", "fig10", "budget", "speed", "rates", "paired", "survival", "hull", "fig12")
FIGURES = ("fig09", "fig10", "fig10_budget", "fig11", "fig12", "convergence", "survival", "hull")
FIG13 = {"fig13.csv": "tables/fig13.csv", "fig13_runs.csv": "tables/fig13_runs.csv", "fig13.png": "figures/fig13.png",
         "fig13.pdf": "figures/fig13.pdf"}  # docs/fig13/README.md; and planning.csv, beside the stored table
COMPARISON = ("summary.csv", "paired.csv", "spread.csv", "comparison.png")
REPORT_LIMIT = 5 * 2**20  # bytes: issue 33 commits the report only under 5 MB


class PublishError(Exception):
    pass


def wanted(kind: str, results: Path) -> dict[str, Path]:
    """The files a kind of output publishes: their name in docs/ -> their place in the work dir."""
    if kind == "study":
        files = {f"{t}.csv": results / "tables" / f"{t}.csv" for t in TABLES}
        files |= {f"{f}.png": results / "figures" / f"{f}.png" for f in FIGURES}
        examples = sorted((results / "figures").glob("fig08_*.png"))
        if not examples:
            raise PublishError(f"{results / 'figures'}: no Fig. 8 (fig08_*.png): is the study done?")
        files |= {path.name: path for path in examples}
        files |= {"fig13.csv": results / "tables" / "fig13.csv", "fig13.png": results / "figures" / "fig13.png"}
        return files
    if kind == "fig13":
        stored = (results / FIG13["fig13.csv"]).resolve().parents[1]  # results/store/{key}/
        return {name: results / path for name, path in FIG13.items()} | {"planning.csv": stored / "benchmarks/fig13_planning.csv"}
    if kind.startswith("comparison/") and kind.count("/") == 1:
        return {f: results / "comparisons" / kind.split("/")[1] / f for f in COMPARISON}
    raise PublishError(f"{kind}: not a kind of output (study, fig13, comparison/NAME)")


def commit_of(source: Path) -> str:
    """The commit a clean worktree is at; a worktree with changes ran code no commit holds."""
    def git(*args):
        done = subprocess.run(["git", "-C", str(source), *args], capture_output=True, text=True)
        if done.returncode:
            raise PublishError(f"{source}: not a git worktree ({done.stderr.strip()})")
        return done.stdout.strip()

    changed = git("status", "--porcelain", "--untracked-files=no")
    if changed:
        raise PublishError(f"{source}: the worktree has changes no commit holds:\n{changed}")
    return git("rev-parse", "HEAD")


def report(source: Path, workdir: Path, into: Path, configfiles: list[str]) -> Path:
    """Snakemake's report of the study, built with the workflow it ran with."""
    out = (into / "report.html").resolve()  # snakemake runs in the work dir
    command = [str(source / ".venv/bin/snakemake"), "-s", str(source / "Snakefile"), "--report", str(out)]
    if configfiles:
        command += ["--configfile", *configfiles]
    done = subprocess.run(command, cwd=workdir, capture_output=True, text=True)
    if done.returncode or not out.is_file():
        raise PublishError(f"snakemake --report failed:\n{done.stderr[-2000:]}")
    return out


def publish(kind: str, workdir: Path, dest: Path, source: Path, with_report=False, configfiles=()) -> list[str]:
    """Check every file first, then copy them (each by a rename, so a file is whole or absent)."""
    results = workdir / "results"
    files = wanted(kind, results)
    missing = sorted(str(path) for path in files.values() if not path.is_file())
    if missing:
        raise PublishError("missing, is the study done?\n  " + "\n  ".join(missing))
    commit = commit_of(source)
    notes = []
    with tempfile.TemporaryDirectory(dir=dest.parent if dest.parent.exists() else None) as tmp:
        staged = Path(tmp)
        for name, path in files.items():
            shutil.copyfile(path, staged / name)
        if kind == "study":
            record = json.loads((results / "study.json").read_text())
            record["commit"] = commit
            (staged / "study.json").write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
            if with_report:
                built = report(source, workdir, staged, list(configfiles))
                size = built.stat().st_size
                if size >= REPORT_LIMIT:
                    built.unlink()
                    notes.append(f"report.html: {size / 2**20:.1f} MB, over 5 MB: not copied")
        dest.mkdir(parents=True, exist_ok=True)
        for path in sorted(staged.iterdir()):
            os.replace(path, dest / path.name)
            notes.append(f"{dest / path.name}")
    return notes


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("kind", help="study, fig13 or comparison/NAME")
    parser.add_argument("workdir", type=Path, help="the study's work directory (holds results/)")
    parser.add_argument("dest", type=Path, help="the folder under docs/ to copy into")
    parser.add_argument("--source", type=Path, required=True, help="the worktree the study ran from")
    parser.add_argument("--report", action="store_true", help="also build and copy the report (study)")
    parser.add_argument("configfiles", nargs="*", help="after --: the study's config files, for --report")
    args = parser.parse_args(argv)
    try:
        for note in publish(args.kind, args.workdir, args.dest, args.source, args.report, args.configfiles):
            print(note)
    except PublishError as error:
        print(f"publish: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
