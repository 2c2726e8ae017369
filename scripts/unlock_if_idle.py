"""Release the Snakemake lock of a make run that died on this host; never one that may be live elsewhere.

A Snakemake killed by SIGKILL, the OOM killer or a power loss leaves .snakemake/locks behind, and
the next run stops with a LockException whose message names `snakemake --unlock`. That command
checks nothing, and over a shared filesystem the run that holds the lock may be live on another
host (issue 27). The Makefile's runs therefore go through `--run`, which records the holder in
.snakemake/modexp-run.json (host, boot id, pid, the pid's start time and the lock files it took),
and the step before each run releases a lock only on that proof:

    .venv/bin/python scripts/unlock_if_idle.py --run .venv/bin/snakemake ARG ...
    .venv/bin/python scripts/unlock_if_idle.py [--directory DIR] [CONFIGFILE ...]

Released (exit 0): the record names exactly these lock files, this host and this boot, and its
pid is gone or is another process now. Anything else keeps the lock (exit 1, one line: who may
hold it, and the --unlock command for when that run really is dead): a record from another host
or an earlier boot (the same name may be another machine), a live holder, or no record for this
lock (a run started by hand). After a failed run `--run` names the failed jobs in one line:
with keep-going Snakemake reports each one when it happens, maybe hours before its end.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parents[1]
RECORD = Path(".snakemake") / "modexp-run.json"
LOCKS = Path(".snakemake") / "locks"
LOGS = Path(".snakemake") / "log"
POLL_S = 0.5           # --run: how often to look for the lock Snakemake takes


def boot_id() -> str | None:
    try:
        return Path("/proc/sys/kernel/random/boot_id").read_text().strip()
    except OSError:
        return None


def process_start(pid: int) -> int | None:
    """Start time of PID (clock ticks since boot), which tells it from a later process with the
    same pid; None when it is gone or a zombie."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = stat[stat.rindex(")") + 2:].split()   # the command name may hold spaces and ')'
    return None if fields[0] in ("Z", "X") else int(fields[19])


def lock_files(directory: Path) -> dict[str, int]:
    """Snakemake's lock files in DIRECTORY, name -> mtime (ns): what a record is matched against."""
    try:
        return {f.name: f.stat().st_mtime_ns for f in (directory / LOCKS).iterdir() if f.name.endswith(".lock")}
    except OSError:
        return {}


def read_record(directory: Path) -> dict | None:
    try:
        record = json.loads((directory / RECORD).read_text())
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) else None


def write_record(directory: Path, record: dict) -> None:
    tmp = (directory / RECORD).with_name(f".{RECORD.name}.{os.getpid()}")
    tmp.write_text(json.dumps(record, indent=1) + "\n")
    os.replace(tmp, directory / RECORD)


class Verdict(NamedTuple):
    action: str     # "free" (no lock), "release", "held" (kept: exit 1)
    reason: str


def judge(directory: Path) -> Verdict:
    locks = lock_files(directory)
    if not locks:
        return Verdict("free", "no lock")
    record = read_record(directory)
    if not record or record.get("locks") != locks:
        return Verdict("held", "no make run recorded taking it (a run started by hand, maybe on another host)")
    holder = f"pid {record.get('pid')} on {record.get('host')}, started {record.get('started')}"
    if record.get("host") != socket.gethostname() or record.get("boot_id") != boot_id():
        return Verdict("held", f"its run ({holder}) ran on another host, or before this host's last boot, "
                               "and may still be live there")
    pid = record.get("pid")
    start = process_start(pid) if isinstance(pid, int) else None
    if start is not None and start == record.get("pid_start"):
        return Verdict("held", f"its run ({holder}) is alive")
    return Verdict("release", f"its run ({holder}) is gone from this host")


def unlock(directory: Path, configfiles: list[str]) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "snakemake", "--unlock", "--snakefile", str(ROOT / "Snakefile"),
           "--directory", str(directory)] + (["--configfile", *configfiles] if configfiles else [])
    return subprocess.run(cmd, capture_output=True, text=True)


def recover(directory: Path, configfiles: list[str]) -> int:
    verdict = judge(directory)
    if verdict.action == "free":
        return 0
    if verdict.action == "held":
        exe = Path(sys.executable).parent / "snakemake"
        by_hand = [str(exe.relative_to(Path.cwd()) if exe.is_relative_to(Path.cwd()) else exe), "--unlock"]
        if directory != Path.cwd().resolve():
            by_hand += ["--snakefile", str(ROOT / "Snakefile"), "--directory", str(directory)]
        by_hand += ["--configfile", *configfiles] if configfiles else []
        print(f"unlock_if_idle: the Snakemake lock of {directory} stays: {verdict.reason}; "
              f"if that run really is dead, unlock by hand: {' '.join(by_hand)}", file=sys.stderr)
        return 1
    run = unlock(directory, configfiles)
    if run.returncode != 0:
        print(f"unlock_if_idle: snakemake --unlock failed: {run.stderr.strip().splitlines()[-1:]}", file=sys.stderr)
        return run.returncode
    (directory / RECORD).unlink(missing_ok=True)
    print(f"unlock_if_idle: removed the stale Snakemake lock of {directory}: {verdict.reason}", file=sys.stderr)
    return 0


def run_recorded(directory: Path, command: list[str]) -> int:
    """Run COMMAND (Snakemake) in DIRECTORY and record it as the holder of the lock it takes."""
    (directory / ".snakemake").mkdir(exist_ok=True)
    before = lock_files(directory)
    previous = read_record(directory)
    # a record whose lock files are all still there is another run's, maybe live: left as it is
    ours = not (previous and previous.get("locks")
                and all(before.get(n) == m for n, m in previous["locks"].items()))
    started = time.time()
    child = subprocess.Popen(command, cwd=directory)
    # Ctrl-C and a hangup reach Snakemake from the terminal (same process group); a second signal
    # from here would cut its cleanup short. A SIGTERM (make's, on its own interrupt) is passed on.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, lambda *_: child.send_signal(signal.SIGTERM))
    record = {"host": socket.gethostname(), "boot_id": boot_id(), "pid": child.pid,
              "pid_start": process_start(child.pid), "command": command,
              "started": datetime.datetime.fromtimestamp(started).astimezone().isoformat(timespec="seconds")}
    if ours:
        write_record(directory, record)

    def taken() -> dict[str, int]:
        return {n: m for n, m in lock_files(directory).items() if before.get(n) != m}

    locks: dict[str, int] = {}
    seen: dict[str, int] = {}
    while ours and child.poll() is None:
        now = taken()
        if now and now == seen:         # the same new lock files twice in a row: Snakemake's lock
            locks = now
            write_record(directory, record | {"locks": locks})
            break
        seen = now
        time.sleep(POLL_S)
    rc = child.wait()
    if ours:
        if not locks and taken():       # locked and died between two looks
            locks = taken()
            write_record(directory, record | {"locks": locks})
        left = lock_files(directory)
        if not any(left.get(n) == m for n, m in locks.items()) and (read_record(directory) or {}).get("pid") == child.pid:
            (directory / RECORD).unlink()   # ended and its lock is gone: nothing to recover
    if rc != 0:
        for line in failed_jobs(directory, started):
            print(f"unlock_if_idle: {line}", file=sys.stderr)
    return rc if rc >= 0 else 128 - rc


def failed_jobs(directory: Path, started: float) -> list[str]:
    """The jobs that failed in the run started at STARTED, read from its Snakemake log, as one line."""
    first = datetime.datetime.fromtimestamp(started).isoformat().replace(":", "")
    logs = sorted(log for log in (directory / LOGS).glob("*.snakemake.log") if log.name >= first)
    if not logs:
        return []
    failed: dict[str, str] = {}
    rule = job = None
    for line in logs[0].read_text(errors="replace").splitlines():
        if line.startswith("Error in rule "):
            rule, job = line[len("Error in rule "):].rstrip(":"), None
        elif rule and line.startswith("    jobid: "):
            job = line.split(":", 1)[1].strip()
            failed[job] = f"rule {rule} (jobid {job})"
        elif rule and job and line.startswith("    log: "):
            failed[job] = f"rule {rule} (jobid {job}, log {line[9:].split(' (check')[0]})"
        elif line.startswith("Finished jobid: "):   # a retry that succeeded
            failed.pop(line.split()[2], None)
        if not line.startswith(("    ", "Error in rule ")):
            rule = None
    if not failed:
        return []
    return [f"{len(failed)} job(s) failed: " + "; ".join(failed.values()) + f" (Snakemake's log: {logs[0]})"]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("configfiles", nargs="*", help="the run's --configfile overlays (Snakemake parses the workflow)")
    p.add_argument("--directory", default=".", help="the work directory (default: here)")
    p.add_argument("--run", nargs=argparse.REMAINDER, metavar="COMMAND",
                   help="run COMMAND (Snakemake, in the work directory) and record it as its lock's holder")
    args = p.parse_args(argv)
    directory = Path(args.directory).resolve()
    if args.run is not None:
        if not args.run:
            p.error("--run needs a command")
        return run_recorded(directory, args.run)
    return recover(directory, args.configfiles)


if __name__ == "__main__":
    raise SystemExit(main())
