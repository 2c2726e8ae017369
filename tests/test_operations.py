"""Operations a workflow author expects: keep-going in both profiles, `make clean` that asks before
deleting a study, and the self-unlock (scripts/unlock_if_idle.py) that never releases the lock of
a run it cannot prove dead. Fast, no network, nothing of the real study touched."""

import importlib.util
import json
import os
import pty
import shutil
import signal
import socket
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
import yaml
import yte

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "unlock_if_idle.py"
spec = importlib.util.spec_from_file_location("unlock_if_idle", SCRIPT)
unlock_if_idle = sys.modules.setdefault("unlock_if_idle", importlib.util.module_from_spec(spec))
spec.loader.exec_module(unlock_if_idle)


# ------------------------------------------------------------------------------- keep-going
def test_default_profile_keeps_going():
    profile = yaml.safe_load((ROOT / "profiles/default/config.yaml").read_text())
    assert profile["keep-going"] is True


def test_slurm_profile_keeps_going():
    """A YTE template: rendered as Snakemake renders it, and keep-going is no template branch."""
    with open(ROOT / "profiles/slurm/config.yaml") as f:
        profile = yte.process_yaml(f, require_use_yte=True)
    assert profile["keep-going"] is True
    text = (ROOT / "profiles/slurm/config.yaml").read_text().splitlines()
    assert [line.split("#")[0].strip() for line in text if line.startswith("keep-going:")] == ["keep-going: true"]


# ---------------------------------------------------------------------------------- the lock
def test_lock_pins_every_dependency_within_pyproject_ranges():
    """constraints.txt, which the Makefile's install uses, pins each of pyproject's dependencies
    (the warp extra's too) to one version inside its range, and the install is remade when it changes."""
    import tomllib
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    pins = {}
    for line in (ROOT / "constraints.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, version = line.split("==")
            pins[canonicalize_name(name)] = version.strip()
    for spec in project["dependencies"] + project["optional-dependencies"]["warp"]:
        req = Requirement(spec)
        assert canonicalize_name(req.name) in pins, req.name
        assert req.specifier.contains(pins[canonicalize_name(req.name)]), (spec, pins[canonicalize_name(req.name)])
    makefile = (ROOT / "Makefile").read_text()
    assert "LOCK := constraints.txt" in makefile and "$(STAMP): pyproject.toml $(LOCK)" in makefile
    assert makefile.count("-c $(LOCK)") == 2     # pip itself, then modexp


# ------------------------------------------------------------------------------- make clean
needs_make = pytest.mark.skipif(shutil.which("make") is None, reason="no make")


def a_study(tmp_path: Path) -> Path:
    (tmp_path / "results/tables").mkdir(parents=True)
    (tmp_path / "results/tables/sratio.csv").write_text("robot,sratio\nlizard,1.0\n")
    (tmp_path / "results/figures").mkdir()
    (tmp_path / "results/figures/fig10.png").write_bytes(b"\0" * 5000)
    (tmp_path / ".snakemake/metadata").mkdir(parents=True)
    (tmp_path / ".snakemake/metadata/x").write_text("{}")
    return tmp_path


def make_clean(directory: Path, *args, stdin=subprocess.DEVNULL) -> subprocess.CompletedProcess:
    return subprocess.run(["make", "--no-print-directory", "-f", str(ROOT / "Makefile"), "-C", str(directory),
                           "clean", *args], stdin=stdin, capture_output=True, text=True, timeout=30)


@needs_make
def test_clean_without_a_terminal_refuses_and_deletes_nothing(tmp_path):
    study = a_study(tmp_path)
    run = make_clean(study)
    assert run.returncode != 0
    assert "results/ (2 files" in run.stdout and ".snakemake/ (1 files" in run.stdout
    assert "FORCE=1" in run.stderr
    assert (study / "results/tables/sratio.csv").exists() and (study / ".snakemake/metadata/x").exists()
    run = make_clean(study, "FORCE=0")
    assert run.returncode != 0 and (study / "results").exists()


@needs_make
def test_clean_with_force_deletes(tmp_path):
    study = a_study(tmp_path)
    run = make_clean(study, "FORCE=1")
    assert run.returncode == 0, run.stderr
    assert not (study / "results").exists() and not (study / ".snakemake").exists()
    assert make_clean(study).returncode == 0   # nothing left: nothing to ask


@needs_make
@pytest.mark.parametrize("answer, deleted", [(b"n\n", False), (b"\n", False), (b"y\n", True)])
def test_clean_on_a_terminal_asks(tmp_path, answer, deleted):
    study = a_study(tmp_path)
    master, slave = pty.openpty()
    try:
        os.write(master, answer)    # typed ahead: the terminal keeps it until `read`
        run = make_clean(study, stdin=slave)
    finally:
        os.close(master)
        os.close(slave)
    assert "Delete them? [y/N]" in run.stdout
    assert (run.returncode == 0) == deleted
    assert (study / "results").exists() != deleted


@needs_make
def test_long_studies_poll_the_scheduler_once_a_minute_and_the_smoke_study_at_snakemakes_default():
    """At Snakemake's 100/1s a long run spends a share of a core looking at its ready jobs; a long
    timespan makes every run wait up to that long to exit (benchmarks/scheduler_poll.py)."""
    def snakemake_line(target):
        run = subprocess.run(["make", "-n", "--no-print-directory", "-C", str(ROOT), target],
                             capture_output=True, text=True, timeout=30)
        return next(line for line in run.stdout.splitlines() if "bin/snakemake" in line)
    assert "--max-jobs-per-timespan 6000/1m" in snakemake_line("study")
    assert "--max-jobs-per-timespan 6000/1m" in snakemake_line("quick")
    assert "--max-jobs-per-timespan" not in snakemake_line("smoke")
    assert "--max-jobs-per-timespan 6000/1m" in (ROOT / "scripts/long_run.sh").read_text()


# -------------------------------------------------------------------------------- self-unlock
def lock(directory: Path) -> dict:
    locks = directory / ".snakemake/locks"
    locks.mkdir(parents=True, exist_ok=True)
    (locks / "0.input.lock").write_text(f"{directory}/results/models/lizard.xml\n")
    (locks / "0.output.lock").write_text(f"{directory}/results/tables/sratio.csv\n")
    return unlock_if_idle.lock_files(directory)


def record(directory: Path, pid: int, **fields) -> dict:
    rec = {"host": socket.gethostname(), "boot_id": unlock_if_idle.boot_id(), "pid": pid,
           "pid_start": unlock_if_idle.process_start(pid), "started": "2026-01-01T00:00:00+00:00",
           "command": ["snakemake"], "locks": unlock_if_idle.lock_files(directory)} | fields
    (directory / ".snakemake/modexp-run.json").write_text(json.dumps(rec))
    return rec


def snakemake_log(directory: Path, host: str | None, name="2026-01-01T000000.000000") -> Path:
    logs = directory / ".snakemake/log"
    logs.mkdir(parents=True, exist_ok=True)
    header = f"SNAKEMAKE\n=========\n  Date: 2026-01-01 00:00:00\n  Host: {host}\n" if host else ""
    log = logs / f"{name}.snakemake.log"
    log.write_text(f"Assuming unrestricted shared filesystem usage.\n{header}Building DAG of jobs...\n")
    return log


def dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", ""])
    child.wait()
    return child.pid


@pytest.fixture
def unlocks(monkeypatch):
    """Replaces `snakemake --unlock` (seconds of workflow parsing) by its effect; the calls."""
    calls = []

    def fake(directory, configfiles):
        calls.append((directory, configfiles))
        shutil.rmtree(directory / ".snakemake/locks")
        return subprocess.CompletedProcess([], 0, "", "")

    monkeypatch.setattr(unlock_if_idle, "unlock", fake)
    return calls


def test_lock_of_another_host_is_kept(tmp_path, unlocks, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)     # as the Makefile runs it: in the work directory
    locks = lock(tmp_path)
    record(tmp_path, 4242, host="node17.cluster.example", pid_start=123, started="2026-05-04T03:02:01+02:00")
    assert unlock_if_idle.main(["--directory", str(tmp_path), "config/quick.yaml"]) == 1
    message = capsys.readouterr().err.strip()
    assert len(message.splitlines()) == 1
    for part in ("node17.cluster.example", "pid 4242", "2026-05-04T03:02:01+02:00",
                 "bin/snakemake --unlock --configfile config/quick.yaml"):
        assert part in message
    assert not unlocks and unlock_if_idle.lock_files(tmp_path) == locks
    assert (tmp_path / ".snakemake/modexp-run.json").exists()


def test_dead_pid_on_this_host_is_released(tmp_path, unlocks, capsys):
    lock(tmp_path)
    record(tmp_path, dead_pid())
    assert unlock_if_idle.main(["--directory", str(tmp_path), "config/smoke.yaml"]) == 0
    assert unlocks == [(tmp_path, ["config/smoke.yaml"])]
    assert not unlock_if_idle.lock_files(tmp_path)
    assert not (tmp_path / ".snakemake/modexp-run.json").exists()
    assert "is gone from this host" in capsys.readouterr().err


def test_live_pid_is_kept(tmp_path, unlocks, capsys):
    locks = lock(tmp_path)
    holder = subprocess.Popen(["sleep", "30"])
    try:
        record(tmp_path, holder.pid)
        assert unlock_if_idle.main(["--directory", str(tmp_path)]) == 1
    finally:
        holder.kill()
        holder.wait()
    assert f"pid {holder.pid} on {socket.gethostname()}" in capsys.readouterr().err
    assert not unlocks and unlock_if_idle.lock_files(tmp_path) == locks


def test_a_reused_pid_is_not_the_holder(tmp_path):
    lock(tmp_path)
    record(tmp_path, os.getpid(), pid_start=unlock_if_idle.process_start(os.getpid()) - 1)
    assert unlock_if_idle.judge(tmp_path).action == "release"


def test_a_record_of_another_boot_is_kept(tmp_path):
    """Another boot id under this host's name: a restart of this host, or another machine of the
    same name over a shared filesystem, which may still run it. Only a person can tell."""
    lock(tmp_path)
    record(tmp_path, dead_pid(), boot_id="another-boot")
    assert unlock_if_idle.judge(tmp_path).action == "held"


def test_a_lock_without_a_record_is_kept(tmp_path, unlocks, capsys):
    """A run started by hand records nothing: its lock is left to Snakemake and the user."""
    locks = lock(tmp_path)
    assert unlock_if_idle.main(["--directory", str(tmp_path)]) == 1
    assert "started by hand" in capsys.readouterr().err
    assert not unlocks and unlock_if_idle.lock_files(tmp_path) == locks


def test_a_record_of_an_older_lock_proves_nothing(tmp_path):
    """A killed make run's record stays; a later run by hand, maybe on another host, took a new lock."""
    lock(tmp_path)
    record(tmp_path, dead_pid(), locks={"0.input.lock": 1, "0.output.lock": 2})
    assert unlock_if_idle.judge(tmp_path).action == "held"


FAKE_SNAKEMAKE = textwrap.dedent("""
    import json, os, signal, sys, time
    from pathlib import Path
    locks = Path(".snakemake/locks")
    locks.mkdir(parents=True, exist_ok=True)
    (locks / "0.input.lock").write_text("a\\n")
    (locks / "0.output.lock").write_text("b\\n")
    record, deadline = Path(".snakemake/modexp-run.json"), time.time() + 20
    while "locks" not in json.loads(record.read_text()):
        assert time.time() < deadline
        time.sleep(0.05)
    print(json.dumps({"pid": os.getpid(), "record": json.loads(record.read_text())}), flush=True)
    if sys.argv[1] == "kill":
        os.kill(os.getpid(), signal.SIGKILL)
    for f in locks.iterdir():
        f.unlink()
    locks.rmdir()
    sys.exit(int(sys.argv[2]))
""")


def run_recorded(directory: Path, *args) -> subprocess.CompletedProcess:
    (directory / "fake_snakemake.py").write_text(FAKE_SNAKEMAKE)
    return subprocess.run([sys.executable, str(SCRIPT), "--directory", str(directory), "--run", sys.executable,
                           "fake_snakemake.py", *args], cwd=directory, capture_output=True, text=True, timeout=60)


def test_run_records_its_holder_and_removes_the_record_at_the_end(tmp_path):
    run = run_recorded(tmp_path, "end", "3")
    assert run.returncode == 3, run.stderr
    seen = json.loads(run.stdout)
    rec = seen["record"]
    assert rec["pid"] == seen["pid"] and rec["host"] == socket.gethostname()
    assert rec["pid_start"] and rec["started"] and rec["boot_id"] == unlock_if_idle.boot_id()
    assert set(rec["locks"]) == {"0.input.lock", "0.output.lock"}
    assert not (tmp_path / ".snakemake/modexp-run.json").exists()   # ended, lock gone


def test_a_killed_run_leaves_a_record_that_frees_its_lock(tmp_path):
    run = run_recorded(tmp_path, "kill", "0")
    assert run.returncode == 128 + signal.SIGKILL
    rec = unlock_if_idle.read_record(tmp_path)
    assert rec["pid"] == json.loads(run.stdout)["pid"]
    assert rec["locks"] == unlock_if_idle.lock_files(tmp_path)
    assert unlock_if_idle.judge(tmp_path).action == "release"


def test_run_keeps_the_record_of_a_lock_still_held(tmp_path):
    lock(tmp_path)
    theirs = record(tmp_path, 4242, host="node17.cluster.example")
    run = subprocess.run([sys.executable, str(SCRIPT), "--run", sys.executable, "-c", "pass"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert unlock_if_idle.read_record(tmp_path) == theirs


def test_failed_jobs_are_named_at_the_end(tmp_path):
    log = snakemake_log(tmp_path, socket.gethostname(), name="2100-01-01T000000.000000")
    log.write_text(log.read_text() + textwrap.dedent("""\
        [Tue Dec 16 03:16:25 2026]
        Error in rule adapted:
            jobid: 12
            output: results/primitives/lizard/adapted/3.json
            log: results/logs/adapted/lizard_3.log (check log file(s) for error details)
        Error in rule evaluate:
            jobid: 30
            output: results/trials/lizard/r/3.csv
        Finished jobid: 30 (Rule: evaluate)
        Exiting because a job execution failed. Look above for error messages
        """))
    [line] = unlock_if_idle.failed_jobs(tmp_path, time.time())
    assert line.startswith("1 job(s) failed: rule adapted (jobid 12, log results/logs/adapted/lizard_3.log)")
