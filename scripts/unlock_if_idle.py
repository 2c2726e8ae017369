"""Remove Snakemake's stale lock in a work directory, only when its holder is provably dead.

A Snakemake killed by a signal, the OOM killer or a power loss leaves .snakemake/locks behind,
and the next run stops with a LockException until `snakemake --unlock`. Unlocking is safe only
when the run that took the lock is dead, and over a shared filesystem that run may be live on
another machine, where this one cannot see its processes. So the Makefile's runs record their
holder, and a lock is released only on proof:

    .venv/bin/python scripts/unlock_if_idle.py [--directory DIR] [CONFIGFILE ...]
    .venv/bin/python scripts/unlock_if_idle.py --run .venv/bin/snakemake ARG ...

`--run` starts the command (Snakemake, in this directory) and writes .snakemake/modexp-run.json:
host name, boot id, Snakemake's pid and its process start time, the start time, and, once
Snakemake has taken its lock, the lock files it wrote (name and mtime). The record is removed
when Snakemake ends and its lock is gone; after a SIGKILL or a power loss it stays, beside the
lock. A record whose lock files are still there (another live run's) is never overwritten. When
Snakemake fails, `--run` ends with one line naming the jobs that failed and their logs (with
keep-going, Snakemake names each failure when it happens, maybe hours before the end).

Without `--run` (the Makefile's RECOVER, before each run) the lock is judged:

- no lock files: nothing to do;
- a Snakemake process runs on this host with this directory as its working directory: the lock
  stays (exit 0, as before; Snakemake itself then refuses to start);
- the record describes this very lock (the same lock files, names and mtimes):
  - written on another host: never released here. Exit 1 with one line naming the host, pid
    and start time, and how to unlock by hand if that run really is dead;
  - written on this host, same boot: released when the pid is gone, is a zombie, or is another
    process now (its start time differs); a live holder keeps its lock (exit 0);
  - this host's name but another boot id: released when this host booted after the run started
    (the run died with the reboot); otherwise it is another machine of the same name: exit 1;
- no record for this lock (a run started by hand, not through make): the lock's holder is
  judged from Snakemake's own logs, whose header names the host (`Host: ...`). Every log in
  .snakemake/log written since a minute before the lock was taken (the lock files' mtime) is
  read: the holder's is among them, since a run writes its log right after taking its lock
  ("Using shell", the job table) and every time a job starts or ends, and so is every later
  attempt. The lock is released only when there is at least one such log and every one of them
  names this host (and, as above, no Snakemake runs here): the run that holds it ran here and
  is gone. A log naming another host, a log without a header, or no log at all: exit 1, the
  lock stays (a live run elsewhere looks exactly like that). Errors go to the safe side: an
  attempt from another host after the kill keeps the lock until `snakemake --unlock` by hand.

Released means `snakemake --unlock` with the run's --configfile overlays (Snakemake parses the
workflow), then the record is removed.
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
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RECORD = Path(".snakemake") / "modexp-run.json"
LOCKS = Path(".snakemake") / "locks"
LOGS = Path(".snakemake") / "log"
LOG_MARGIN_S = 60      # logs written up to this long before the lock was taken count as its run's
POLL_S = 0.5           # --run: how often to look for the lock Snakemake takes


# ---------------------------------------------------------------------------------- this host
def hostname() -> str:
    return socket.gethostname()


def boot_id() -> str | None:
    try:
        return Path("/proc/sys/kernel/random/boot_id").read_text().strip()
    except OSError:
        return None


def boot_time() -> float | None:
    try:
        for line in Path("/proc/stat").read_text().splitlines():
            if line.startswith("btime "):
                return float(line.split()[1])
    except OSError:
        pass
    return None


def process_start(pid: int) -> int | None:
    """The process's start time (clock ticks since boot, /proc/PID/stat field 22); None when no
    such process runs (gone, or a zombie)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = stat[stat.rindex(")") + 2:].split()   # the command name may hold spaces and ')'
    if fields[0] in ("Z", "X"):
        return None
    return int(fields[19])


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


# ------------------------------------------------------------------------ the lock and record
def lock_files(directory: Path) -> dict[str, int]:
    """Snakemake's lock files in DIRECTORY, name -> mtime (ns)."""
    found = {}
    try:
        entries = list((directory / LOCKS).iterdir())
    except OSError:
        return found
    for f in entries:
        try:
            st = f.stat()
        except OSError:
            continue
        if f.name.endswith(".lock") and f.is_file():
            found[f.name] = st.st_mtime_ns
    return found


def read_record(directory: Path) -> dict | None:
    try:
        record = json.loads((directory / RECORD).read_text())
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) else None


def write_record(directory: Path, record: dict) -> None:
    path = directory / RECORD
    tmp = path.with_name(f".{path.name}.{os.getpid()}")
    tmp.write_text(json.dumps(record, indent=1) + "\n")
    os.replace(tmp, path)


def remove_record(directory: Path) -> None:
    try:
        (directory / RECORD).unlink()
    except FileNotFoundError:
        pass


def describes(record: dict | None, locks: dict[str, int]) -> bool:
    """Whether RECORD is the record of the run that took exactly these lock files."""
    return bool(record) and bool(locks) and record.get("locks") == locks


def log_host(log: Path) -> str | None:
    """The host a Snakemake log's header names (`Host: ...`), None without a header."""
    try:
        with log.open(errors="replace") as f:
            for _, line in zip(range(200), f):
                if line.strip().startswith("Host:"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


# ----------------------------------------------------------------------------------- judging
@dataclass
class Verdict:
    action: str     # "free" (no lock), "live" (kept, a live run here), "release", "held" (kept: exit 1)
    reason: str


def judge(directory: Path) -> Verdict:
    locks = lock_files(directory)
    if not locks:
        return Verdict("free", "no lock")
    if snakemake_runs_in(directory):
        return Verdict("live", f"a Snakemake runs in {directory}; its lock stays")
    record = read_record(directory)
    if describes(record, locks):
        return judge_record(record)
    return judge_logs(directory, locks)


def holder(record: dict) -> str:
    return f"pid {record.get('pid')}, started {record.get('started')}"


def judge_record(record: dict) -> Verdict:
    host = record.get("host")
    if host != hostname():
        return Verdict("held", f"its run is on host {host} ({holder(record)}) and may still be live there")
    if record.get("boot_id") != boot_id():
        booted = boot_time()
        if booted is not None and booted > float(record.get("started_epoch", float("inf"))):
            return Verdict("release", f"its run ({holder(record)}) died when this host restarted")
        return Verdict("held", f"its run is on a host named {host} with another boot id ({holder(record)}): "
                               "another machine of this name, which may still run it")
    pid = record.get("pid")
    start = process_start(pid) if isinstance(pid, int) else None
    if start is not None and start == record.get("pid_start"):
        return Verdict("live", f"its run ({holder(record)}) is alive on this host; its lock stays")
    return Verdict("release", f"its run ({holder(record)}) is gone from this host")


def judge_logs(directory: Path, locks: dict[str, int]) -> Verdict:
    taken = min(locks.values()) / 1e9
    stamp = datetime.datetime.fromtimestamp(taken).astimezone().isoformat(timespec="seconds")
    logs = []
    for log in (directory / LOGS).glob("*.snakemake.log"):
        try:
            if log.stat().st_mtime >= taken - LOG_MARGIN_S:
                logs.append(log)
        except OSError:
            continue
    if not logs:
        return Verdict("held", f"the lock (taken {stamp}) has no record of its run and no Snakemake log "
                               "since then names its host: it may be live on another host")
    hosts = {log_host(log) for log in logs}
    if hosts == {hostname()}:
        return Verdict("release", f"no record, and every Snakemake log since the lock was taken ({stamp}, "
                                  f"{len(logs)} log(s)) is of this host, where no Snakemake runs")
    named = ", ".join(sorted(h for h in hosts if h)) or "none"
    return Verdict("held", f"the lock (taken {stamp}) has no record of its run, and the Snakemake logs since "
                           f"then name the host(s) {named}" + (" (and one without a header)" if None in hosts else "")
                   + ": it may be live on another host")


def snakemake_command() -> str:
    exe = Path(sys.executable).parent / "snakemake"
    try:
        return str(exe.relative_to(Path.cwd()))
    except ValueError:
        return str(exe)


def unlock(directory: Path, configfiles: list[str]) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "snakemake", "--unlock", "--snakefile", str(ROOT / "Snakefile"),
           "--directory", str(directory)]
    if configfiles:
        cmd += ["--configfile", *configfiles]
    return subprocess.run(cmd, capture_output=True, text=True)


def recover(directory: Path, configfiles: list[str]) -> int:
    verdict = judge(directory)
    if verdict.action == "free":
        return 0
    if verdict.action == "live":
        print(f"unlock_if_idle: {verdict.reason}", file=sys.stderr)
        return 0
    if verdict.action == "held":
        by_hand = [snakemake_command(), "--unlock"]
        if directory != Path.cwd().resolve():
            by_hand += ["--snakefile", str(ROOT / "Snakefile"), "--directory", str(directory)]
        by_hand = " ".join(by_hand + (["--configfile", *configfiles] if configfiles else []))
        print(f"unlock_if_idle: the Snakemake lock of {directory} stays: {verdict.reason}; "
              f"if that run really is dead, unlock by hand: {by_hand}", file=sys.stderr)
        return 1
    run = unlock(directory, configfiles)
    if run.returncode != 0:
        print(f"unlock_if_idle: snakemake --unlock failed: {run.stderr.strip().splitlines()[-1:]}", file=sys.stderr)
        return run.returncode
    remove_record(directory)
    print(f"unlock_if_idle: removed the stale Snakemake lock of {directory}: {verdict.reason}", file=sys.stderr)
    return 0


# ------------------------------------------------------------------------------- recording
def run_recorded(directory: Path, command: list[str]) -> int:
    """Run COMMAND (Snakemake) in DIRECTORY and record it as the holder of the lock it takes."""
    (directory / ".snakemake").mkdir(exist_ok=True)
    before = lock_files(directory)
    previous = read_record(directory)
    # another run's record whose lock is still there: leave it, that run may be live
    ours = not (previous and previous.get("locks")
                and all(before.get(n) == m for n, m in previous["locks"].items()))
    started = time.time()
    child = subprocess.Popen(command, cwd=directory)
    # Ctrl-C and a hangup reach Snakemake from the terminal itself (same process group): a second
    # signal from here would cut its cleanup short. A SIGTERM (make's, on its own interrupt) is passed on.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, lambda *_: child.send_signal(signal.SIGTERM))
    record = {
        "host": hostname(), "boot_id": boot_id(), "pid": child.pid, "pid_start": process_start(child.pid),
        "started": datetime.datetime.fromtimestamp(started).astimezone().isoformat(timespec="seconds"),
        "started_epoch": started, "directory": str(directory), "command": command,
    }
    if ours:
        write_record(directory, record)

    def taken() -> dict[str, int]:
        return {n: m for n, m in lock_files(directory).items() if before.get(n) != m}

    seen: dict[str, int] = {}
    while ours and "locks" not in record:
        try:
            child.wait(timeout=POLL_S)
            break
        except subprocess.TimeoutExpired:
            pass
        now = taken()
        if now and now == seen:         # the same new lock files twice in a row: Snakemake's lock
            record["locks"] = now
            write_record(directory, record)
        seen = now
    rc = child.wait()
    if ours:
        if "locks" not in record and taken():   # locked and died between two looks
            record["locks"] = taken()
            write_record(directory, record)
        current = read_record(directory)
        left = lock_files(directory)
        if (current or {}).get("pid") == child.pid and not any(
                left.get(n) == m for n, m in record.get("locks", {}).items()):
            remove_record(directory)    # ended and its lock is gone: nothing to recover
    if rc != 0:
        for line in failed_jobs(directory, started):
            print(f"unlock_if_idle: {line}", file=sys.stderr)
    return rc if rc >= 0 else 128 - rc


def failed_jobs(directory: Path, started: float) -> list[str]:
    """The jobs that failed in the run started at STARTED, from its Snakemake log, one line: with
    keep-going, Snakemake names each failure when it happens, possibly hours before its end."""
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
        if not line.startswith("    "):
            rule = rule if line.startswith("Error in rule ") else None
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
