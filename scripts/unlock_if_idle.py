"""Remove Snakemake's stale lock in a work directory, when no Snakemake runs there.

A Snakemake killed by a signal or a power loss leaves .snakemake/locks behind, and the next
run stops with a LockException until `snakemake --unlock`. Unlocking is safe only when no
other Snakemake works in the same directory, so this looks for one first (a process whose
command is snakemake and whose working directory is this one) and leaves a live lock alone.

    .venv/bin/python scripts/unlock_if_idle.py [--directory DIR] [CONFIGFILE ...]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def snakemake_runs_in(directory: Path) -> bool:
    ours = {os.getpid(), os.getppid()}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit() or int(entry.name) in ours:
            continue
        try:
            argv = (entry / "cmdline").read_bytes().split(b"\0")[:3]
            cwd = Path(os.readlink(entry / "cwd")).resolve()
        except OSError:  # gone, or not ours to read
            continue
        if cwd == directory and any(Path(a.decode(errors="ignore")).name == "snakemake" for a in argv):
            return True
    return False


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("configfiles", nargs="*", help="the run's --configfile overlays (Snakemake parses the workflow)")
    p.add_argument("--directory", default=".", help="the work directory (default: here)")
    args = p.parse_args(argv)
    directory = Path(args.directory).resolve()
    locks = directory / ".snakemake" / "locks"
    if not locks.is_dir() or not any(locks.iterdir()):
        return 0
    if snakemake_runs_in(directory):
        print(f"unlock_if_idle: a Snakemake runs in {directory}; its lock stays", file=sys.stderr)
        return 0
    cmd = [sys.executable, "-m", "snakemake", "--unlock", "--snakefile", str(ROOT / "Snakefile"),
           "--directory", str(directory)]
    if args.configfiles:
        cmd += ["--configfile", *args.configfiles]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        print(f"unlock_if_idle: snakemake --unlock failed: {run.stderr.strip().splitlines()[-1:]}", file=sys.stderr)
        return run.returncode
    print(f"unlock_if_idle: removed the stale Snakemake lock of {directory} (a killed run's)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
