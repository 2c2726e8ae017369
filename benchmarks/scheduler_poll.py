"""Snakemake's own CPU while a long local run waits on its jobs, by --max-jobs-per-timespan.

Snakemake's default rate limit (100/1s) makes the scheduler wake every second, and each time it
looks at every ready job's inputs and runs its job selection. The full study has about 1,200 ready
jobs for most of its run and one 2-thread job at a time on 2 cores, so that polling is work the
studies' jobs do not get. A job that ends wakes the scheduler anyway, so a long timespan with as
many jobs in it loses nothing locally while jobs run; but Snakemake then waits up to a timespan
to exit (its last re-evaluation timer is not a daemon thread), which this measures too. This runs a workflow of N ready jobs that only sleep, one
at a time, under each setting side by side, and measures the Snakemake process's CPU seconds
(/proc) over the same wall time after its start-up.

  python benchmarks/scheduler_poll.py                # 1,200 ready jobs, 60 s a setting, about 3 min
  python benchmarks/scheduler_poll.py --jobs 300 --seconds 30 --settings 100/1s 6000/1m
"""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SNAKEFILE = """
N = int(config["jobs"])
rule all:
    input: expand("out/{i}.txt", i=range(N))
rule job:
    input: "in/{i}.txt"
    output: "out/{i}.txt"
    threads: 2
    shell: "sleep 3; cp {input} {output}"
"""


def cpu_seconds(pid: int) -> float:
    """User and system CPU of the process itself (all its threads, not its children)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def measure(setting: str, jobs: int, seconds: float, warmup: float) -> tuple[float, int, float]:
    """CPU seconds Snakemake spent in `seconds` of wall time, the jobs done by then, and the
    seconds from an interrupt to its exit."""
    with tempfile.TemporaryDirectory() as work:
        work = Path(work)
        (work / "Snakefile").write_text(SNAKEFILE)
        (work / "in").mkdir()
        for i in range(jobs):
            (work / "in" / f"{i}.txt").write_text(str(i))
        snakemake = Path(sys.executable).with_name("snakemake")
        run = subprocess.Popen([str(snakemake), "--cores", "2", "--config", f"jobs={jobs}", "--quiet",
                                "--max-jobs-per-timespan", setting], cwd=work,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            time.sleep(warmup)
            start = cpu_seconds(run.pid)
            time.sleep(seconds)
            used = cpu_seconds(run.pid) - start
            done = len(list((work / "out").glob("*.txt")))
        finally:
            stop = time.monotonic()
            run.send_signal(signal.SIGINT)
            run.wait()
        return used, done, time.monotonic() - stop


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=1200, help="ready jobs (the full study: about 1,200)")
    parser.add_argument("--seconds", type=float, default=60, help="wall seconds measured a setting")
    parser.add_argument("--warmup", type=float, default=20, help="seconds of start-up left out")
    parser.add_argument("--settings", nargs="+", default=["100/1s", "6000/1m"])
    args = parser.parse_args(argv)
    print("| --max-jobs-per-timespan | Snakemake CPU s | share of one core | jobs done | exit s |")
    print("| --- | --- | --- | --- | --- |")
    for setting in args.settings:
        used, done, exit_s = measure(setting, args.jobs, args.seconds, args.warmup)
        print(f"| {setting} | {used:.1f} | {100 * used / args.seconds:.1f} % | {done} | {exit_s:.1f} |")


if __name__ == "__main__":
    main()
