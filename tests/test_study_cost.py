"""scripts/study_cost.py on a fake work dir: both benchmark layouts, a link, a failed job, a
resume that reran an incomplete job. Fast: no Snakemake."""

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "study_cost.py"
HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"

RUN1 = """Building DAG of jobs...
[Wed Dec 16 20:01:17 2026]
localrule taskbased:
    input: results/models/lizard.xml
    output: results/primitives/lizard/taskbased/0-2.json
    log: results/logs/taskbased/lizard/0-2.log
    jobid: 7
    benchmark: results/benchmarks/taskbased/lizard/0-2.tsv
    reason: Missing output files: results/primitives/lizard/taskbased/0-2.json
    wildcards: root=results/, robot=lizard, broken=0-2
    threads: 2
[Wed Dec 16 20:03:00 2026]
Error in rule taskbased:
    jobid: 7
    input: results/models/lizard.xml
    output: results/primitives/lizard/taskbased/0-2.json
    log: results/logs/taskbased/lizard/0-2.log (check log file(s) for error details)
    shell:
        modexp learn taskbased --broken 0-2
        (command exited with non-zero exit code)
1 of 10 steps (10%) done
Exiting because a job execution failed. Look below for error messages
Error in rule taskbased:
    jobid: 7
    output: results/primitives/lizard/taskbased/0-2.json
    log: results/logs/taskbased/lizard/0-2.log (check log file(s) for error details)
"""

RUN2 = """Building DAG of jobs...
[Thu Dec 17 08:00:00 2026]
localrule evaluate:
    output: results/trials/lizard/r/0-1.csv
    jobid: 3
    reason: Incomplete output files: results/trials/lizard/r/0-1.csv
    wildcards: root=results/, robot=lizard, strategy=r, broken=0-1
Finished jobid: 3 (Rule: evaluate)
3 of 5 steps (60%) done
[Thu Dec 17 09:30:00 2026]
"""

PLAN2 = """Job stats:
job          count
---------  -------
adapted          2
evaluate         3
total            5
"""


def write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def bench(path: Path, s: float, rss: float, cpu: float) -> None:
    write(path, HEADER + f"{s}\t0:00:00\t{rss}\t500\t100\t100\t0\t0\t50\t{cpu}\n")


def fake_workdir(tmp_path: Path) -> Path:
    work = tmp_path / "work"
    r = work / "results"
    bench(r / "benchmarks/taskbased/lizard/0-1.tsv", 3600, 200, 1800)  # the layout before the store
    bench(r / "store/k1/benchmarks/evaluate/lizard/r/0-1.tsv", 1800, 350.5, 3000)  # the store's
    bench(r / "store/k1/benchmarks/predefined/quadropod.tsv", 720, 100, 1000)
    bench(r / "benchmarks/realitygap.tsv", 360, 300, 600)  # Fig. 12's, in the study's folder
    view = r / "stored/benchmarks/evaluate/lizard/r/0-1.tsv"  # a link to a job seen already
    view.parent.mkdir(parents=True)
    os.symlink(r / "store/k1/benchmarks/evaluate/lizard/r/0-1.tsv", view)
    write(r / "logs/taskbased/lizard/0-2.log", "iteration 1\nTraceback (most recent call last):\n"
          "  File x, line 1\nValueError: set 0-2 has no free module\n")
    write(work / "logs/run1.log", RUN1)
    write(work / "logs/run2.log", RUN2)
    write(work / "logs/resumes.txt", "2026-12-16T20:01:02Z run1 commit aaaa111 planned: 10 jobs\n"
          "unlock_if_idle: removed the stale Snakemake lock\n"
          "2026-12-17T07:59:00Z restored 1234 files from checkpoints/full (1 parts)\n"
          "2026-12-17T08:00:00Z run2 commit bbbb222 planned: 5 jobs args: --set-threads evaluate=1\n")
    write(work / "logs/plan1.txt", "fresh start; dry run before resume 1 planned 10 jobs (total), "
          "4 adapted, 6 evaluate\n")
    write(work / "logs/plan2.txt", PLAN2)
    return work


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True)


def test_cost_table_from_both_layouts(tmp_path):
    work = fake_workdir(tmp_path)
    out = tmp_path / "docs/cost.md"
    done = run(work, "--out", out)
    assert done.returncode == 0, done.stderr
    table = pd.read_csv(out.with_suffix(".csv")).set_index(["stage", "robot"])
    assert table.loc[("taskbased", "lizard"), "wall_h"] == 1.0
    assert table.loc[("evaluate r", "lizard"), "jobs"] == 1  # the link is not a second job
    assert table.loc[("predefined", "quadropod"), "wall_s"] == 720
    assert table.loc[("realitygap", "-"), "wall_s"] == 360
    estimated = table.loc[("estimated stages (adapted, taskbased, evaluate)", "all")]
    assert (estimated["jobs"], estimated["wall_h"]) == (2, 1.5)
    total = table.loc[("total", "all")]
    assert (total["jobs"], total["wall_s"], total["cpu_h"]) == (4, 6480, round(6400 / 3600, 3))
    assert total["max_rss_mb"] == 350.5
    assert total["peak_job"] == "results/store/k1/benchmarks/evaluate/lizard/r/0-1.tsv"

    md = out.read_text()
    assert "Ran from commit aaaa111, then bbbb222." in md
    assert "| jobs done of planned | 8 of 10 |" in md  # 10 planned, the resume had 5 to do and did 3
    assert "1.50 h against 16.1 h estimated" in md
    assert "adapted 0 of 4, evaluate 1 of 6" in md
    # the resume's plan less the evaluate its log finished, at the measured evaluate's wall (1,800 s)
    assert ("| still to do, projected | 4 jobs: adapted 2, evaluate 2 (1.0 h); 1.0 h at the measured rules' mean"
            " wall, not counting the 2 jobs of rules with none measured yet |") in md
    files = [p for p in (work / "results").rglob("*") if p.is_file() and not p.is_symlink()]
    size = sum(p.stat().st_size for p in files) + len(str(work / "results/store/k1/benchmarks/evaluate/lizard/r/0-1.tsv"))
    assert f"| results/ on disk | {size / 1e6:.1f} MB ({size:,} bytes) |" in md
    # the failure, once though the log repeats it, with the job's wildcards and its log's last lines
    failed = [line for line in md.splitlines() if line.startswith("| 1 | taskbased")]
    assert len(failed) == 1
    assert "broken=0-2" in failed[0] and "results/logs/taskbased/lizard/0-2.log" in failed[0]
    assert failed[0].endswith("File x, line 1 / ValueError: set 0-2 has no free module |")
    # the resume: its plan per rule and the incomplete job Snakemake reran
    resume = next(line for line in md.splitlines() if line.startswith("| 2 | 2026-12-17T08:00:00Z"))
    # 5 planned where run 1 left 9 (10 less its 1 done): the restore before it did 4 of them
    assert "| bbbb222 | --set-threads evaluate=1 | 5 | -4 | adapted 2, evaluate 3 | 3 | 1 | 0 |" in resume
    assert "evaluate root=results/, robot=lizard, strategy=r, broken=0-1" in resume
    assert resume.endswith("| 1,234 files from checkpoints/full |")  # the restore before that start


def test_disk_size_counts_a_link_once(tmp_path):
    sys.path.insert(0, str(SCRIPT.parent))
    try:
        from study_cost import disk_size
    finally:
        sys.path.remove(str(SCRIPT.parent))
    (tmp_path / "a").write_bytes(b"x" * 1000)
    os.symlink(tmp_path / "a", tmp_path / "b")
    os.link(tmp_path / "a", tmp_path / "c")
    (tmp_path / "d").mkdir()
    os.symlink(tmp_path / "d", tmp_path / "e")
    assert disk_size(tmp_path) == 1000 + len(str(tmp_path / "a")) + len(str(tmp_path / "d"))


def test_no_results_is_one_clear_error(tmp_path):
    done = run(tmp_path, "--out", tmp_path / "cost.md")
    assert done.returncode != 0
    assert done.stderr.strip() == f"{tmp_path}: no results/ folder; not a study's work directory"
    assert not (tmp_path / "cost.md").exists()


def test_still_to_do_knows_a_job_by_its_rule_and_a_failed_dry_run_from_a_finished_study(tmp_path):
    sys.path.insert(0, str(SCRIPT.parent))
    import study_cost

    work = fake_workdir(tmp_path)
    bench(work / "results/benchmarks/fig13.tsv", 3240, 500, 3000)  # fig13_runs' file
    write(work / "logs/plan2.txt", PLAN2.replace("evaluate         3", "evaluate         3\nfig13_runs       1\nfig13            1"))
    logs = {n: study_cost.parse_log(work / f"logs/run{n}.log") for n in (1, 2)}
    plans = study_cost.numbered(work, "plan{n}.txt")
    jobs = study_cost.benchmarks(work)
    assert "fig13_runs 1 (0.9 h)" in study_cost.to_do(plans, logs, jobs)
    assert "fig13 1," in study_cost.to_do(plans, logs, jobs)  # the figure's own job: none measured
    write(work / "logs/plan3.txt", "LockException: Error: Directory cannot be locked.\n")  # a dry run that failed
    assert study_cost.to_do(study_cost.numbered(work, "plan{n}.txt"), logs, jobs) is None
    write(work / "logs/plan3.txt", "Building DAG of jobs...\nNothing to be done (all requested files are present and up to date).\n")
    assert study_cost.to_do(study_cost.numbered(work, "plan{n}.txt"), logs, jobs) == "nothing"
    write(work / "logs/run4.log", RUN2)  # a start without its plan: its leftovers are not known
    logs[4] = study_cost.parse_log(work / "logs/run4.log")
    assert study_cost.to_do(study_cost.numbered(work, "plan{n}.txt"), logs, jobs) is None


def test_beside_says_how_long_another_study_ran_meanwhile(tmp_path):
    work = fake_workdir(tmp_path)  # its runs go 20:01:17-20:03:00 and 08:00-09:30 the next day
    other = tmp_path / "other"
    write(other / "logs/run1.log", "[Thu Dec 17 09:00:00 2026]\nlocalrule evaluate:\n[Thu Dec 17 10:00:00 2026]\n")
    out = tmp_path / "cost.md"
    done = run(work, "--out", out, "--beside", other)
    assert done.returncode == 0, done.stderr
    md = out.read_text()
    going = 1.5 + 103 / 3600
    assert f"| time its starts ran (first to last log time) | {going:.2f} h |" in md
    assert f"| of it beside {other} | 0.50 h ({0.5 / going:.0%}), from the logs of both |" in md

    bad = run(work, "--out", tmp_path / "bad.md", "--beside", tmp_path / "nothing")
    assert bad.returncode != 0
    assert bad.stderr.strip() == f"--beside {tmp_path / 'nothing'}: no logs/run*.log there; not a study's work directory"
    assert not (tmp_path / "bad.md").exists()
