"""What a study's run cost, from its work directory (issue 33, point 2).

Reads the Snakemake benchmark files under WORKDIR/results in either layout (the store's
`results/store/{key}/benchmarks/...` or the older `results/benchmarks/...`: a file is known by
its path after `benchmarks/`), the Snakemake logs `WORKDIR/logs/run*.log` (one per start or
resume), `logs/resumes.txt` (scripts/long_run.sh's line per start: time, commit, the Snakemake
args it added; scripts/checkpoint.py's line per restore into a lost work dir) and the dry
runs' job stats `logs/plan*.txt`. Writes a Markdown report (wall and CPU time per stage and robot against the
estimate, peak memory, results/ on disk, progress, failed jobs with their cause, resumes and
what they recomputed) and, beside it, a CSV of the per-stage table. It works on an unfinished
run: the progress row says how far it is, the still-to-do row what is left and its hours at the
mean wall of the jobs done so far. With --beside, it says how long another study (another work
dir) ran on the same machine meanwhile, from both runs' logs: wall times made beside it are not
the machine's own.

  .venv/bin/python scripts/study_cost.py /work/full --out docs/full/cost.md --beside /work/chains
"""

from __future__ import annotations

import argparse
import datetime as dt
import os
import re
from pathlib import Path

import pandas as pd

# docs/timings.md, row "full study (estimate)": the paper study's learning (adapted, task-based)
# and evaluation on 2 cores, projected from 16 level-3 jobs; the Fig. 12 stage is not in it.
ESTIMATE_H = 16.1
ESTIMATE_SOURCE = "docs/timings.md, full study (estimate): 16.1 h on 2 cores"
ESTIMATED = ("adapted", "taskbased", "evaluate")  # the stages (rules) the estimate covers
STAGE_ORDER = ("predefined", "adapted", "taskbased", "evaluate r", "evaluate a", "evaluate m")

# A benchmark file's path after `benchmarks/` -> its stage, robot and failure set; first match wins.
TAILS = [re.compile(p) for p in (
    r"(?P<rule>evaluate)/(?P<robot>[^/]+)/(?P<strategy>[^/]+)/(?P<broken>[^/]+)",
    r"(?P<rule>render)/(?P<what>plans)/(?P<robot>[^/]+)/(?P<strategy>[^/]+)/(?P<broken>[^/]+)",
    r"(?P<rule>render)/(?P<what>[^/]+)/(?P<robot>[^/]+)/(?P<broken>[^/]+)",
    r"(?P<rule>[^/]+)/(?P<robot>[^/]+)/(?P<broken>[^/]+)",
    r"(?P<rule>[^/]+)/(?P<robot>[^/]+)",
    r"(?P<rule>[^/]+)",
)]
# A benchmark file's stage -> the Snakemake rule of its job, where the file is not named after it
JOB_RULE = {"fig13": "fig13_runs", "render plans": "render_plan", "render fig11": "render_fig11"}
JOB_START = re.compile(r"^(?:local)?rule (\S+):$")
ERROR_START = re.compile(r"^Error in rule (\S+):$")
FIELD = re.compile(r"^    (\w[\w ]*): (.*)$")
WHEN = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
PROGRESS = re.compile(r"^(\d+) of (\d+) steps \(")
FINISHED = re.compile(r"^Finished job(?:id:)? (\d+)(?:.*\(Rule: (\S+)\))?")
CAUSE_LINES = 3  # last lines of a failed job's log quoted as its cause


def describe(tail: str) -> dict:
    """Stage (a rule, with the strategy or figure where one rule has several), robot and set of a
    benchmark file, from its path after `benchmarks/` without `.tsv`."""
    for pattern in TAILS:
        m = pattern.fullmatch(tail)
        if m:
            g = m.groupdict()
            stage = " ".join(x for x in (g["rule"], g.get("what"), g.get("strategy")) if x)
            return {"rule": g["rule"], "stage": stage, "robot": g.get("robot") or "-",
                    "broken": g.get("broken") or "-"}
    raise ValueError(f"not a benchmark path: {tail}")


def job_rules(jobs: pd.DataFrame) -> pd.Series:
    """The Snakemake rule of each benchmark file's job (the plans and logs count by rule)."""
    return jobs["stage"].map(JOB_RULE).fillna(jobs["rule"])


def benchmark_files(results: Path) -> list[Path]:
    """Every `*.tsv` under a `benchmarks/` folder of results/, each real file once (a link
    to one seen elsewhere is not a second job)."""
    seen, files = set(), []
    for folder, dirs, names in os.walk(results):
        dirs.sort()
        for name in sorted(names):
            path = Path(folder) / name
            if name.endswith(".tsv") and "benchmarks" in path.relative_to(results).parts[:-1]:
                real = path.resolve()
                if real not in seen and real.is_file():
                    seen.add(real)
                    files.append(path)
    return files


def benchmarks(workdir: Path) -> pd.DataFrame:
    """One row per job: its file, stage, robot, set and the last row of its benchmark file."""
    results = workdir / "results"
    rows = []
    for path in benchmark_files(results):
        parts = path.relative_to(results).parts
        cut = len(parts) - parts[::-1].index("benchmarks")  # just after the last benchmarks/
        row = pd.read_csv(path, sep="\t").iloc[-1]
        rows.append({"file": path.relative_to(workdir).as_posix(), **describe("/".join(parts[cut:])[:-4]),
                     **{k: pd.to_numeric(row.get(k), errors="coerce") for k in ("s", "cpu_time", "max_rss")}})
    return pd.DataFrame(rows, columns=["file", "rule", "stage", "robot", "broken", "s", "cpu_time", "max_rss"])


def stage_order(stage: str) -> tuple:
    return (STAGE_ORDER.index(stage), "") if stage in STAGE_ORDER else (len(STAGE_ORDER), stage)


def per_stage(jobs: pd.DataFrame) -> pd.DataFrame:
    """Jobs, wall and CPU hours and peak memory per stage and robot, then the estimated stages'
    sum and the total of all jobs."""
    def summary(group: pd.DataFrame) -> dict:
        peak = group["max_rss"].idxmax() if group["max_rss"].notna().any() else None
        return {"jobs": len(group), "wall_s": round(group["s"].sum(), 2),
                "wall_h": round(group["s"].sum() / 3600, 3), "cpu_h": round(group["cpu_time"].sum() / 3600, 3),
                "max_rss_mb": None if peak is None else group.at[peak, "max_rss"],
                "peak_job": None if peak is None else group.at[peak, "file"]}

    rows = [{"stage": stage, "robot": robot, **summary(group)}
            for (stage, robot), group in jobs.groupby(["stage", "robot"], sort=False)]
    rows.sort(key=lambda r: (stage_order(r["stage"]), r["robot"]))
    estimated = jobs[jobs["rule"].isin(ESTIMATED)]
    if len(estimated):
        rows.append({"stage": "estimated stages (" + ", ".join(ESTIMATED) + ")", "robot": "all", **summary(estimated)})
    if len(jobs):
        rows.append({"stage": "total", "robot": "all", **summary(jobs)})
    return pd.DataFrame(rows, columns=["stage", "robot", "jobs", "wall_s", "wall_h", "cpu_h", "max_rss_mb", "peak_job"])


def disk_size(results: Path) -> int:
    """Bytes of the files under results/, like `du -sb` less the folders: links are not followed
    (a link counts its own size, its target once where it lies under results/), a hard-linked
    file counts once."""
    seen, total = set(), 0
    for folder, dirs, names in os.walk(results):
        for name in names + [d for d in dirs if os.path.islink(Path(folder) / d)]:
            st = os.lstat(Path(folder) / name)
            if (st.st_dev, st.st_ino) not in seen:
                seen.add((st.st_dev, st.st_ino))
                total += st.st_size
    return total


def parse_log(path: Path) -> dict:
    """A Snakemake log's "Error in rule" blocks (with the wildcards of the job's own block), the
    jobs rerun for incomplete output, the jobs finished, its last progress line and its first
    and last time."""
    jobs, errors, incomplete, finished, times, by_rule = [], [], [], 0, [], {}
    progress, block, listing = (None, None), None, False
    for line in path.read_text(errors="replace").splitlines():
        m = FIELD.match(line)
        if block is not None and m:
            block[m.group(1)] = m.group(2)
            continue
        if block is not None and line.startswith("        "):
            continue  # a shell command's lines
        if listing and line.startswith((" ", "\t")) and line.strip():
            incomplete.append({"rule": "", "what": line.strip()})
            continue
        block, listing = None, line.startswith("Incomplete files:")
        if m := JOB_START.match(line):
            block = {"rule": m.group(1)}
            jobs.append(block)
        elif m := ERROR_START.match(line):
            block = {"rule": m.group(1)}
            errors.append(block)
        elif m := WHEN.match(line):
            times.append(dt.datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y"))
        elif m := PROGRESS.match(line):
            progress = (int(m.group(1)), int(m.group(2)))
        elif m := FINISHED.match(line):
            finished += 1
            if m.group(2):
                by_rule[m.group(2)] = by_rule.get(m.group(2), 0) + 1
    incomplete += [{"rule": b["rule"], "what": b.get("wildcards") or b.get("output", "")}
                   for b in jobs if "Incomplete output files" in b.get("reason", "")]
    by_id = {b.get("jobid"): b for b in jobs}
    unique = {}
    for e in errors:  # Snakemake repeats an error at the end of the log
        unique.setdefault((e["rule"], e.get("jobid")), {**by_id.get(e.get("jobid"), {}), **e})
    return {"errors": list(unique.values()), "incomplete": incomplete, "finished": finished, "by_rule": by_rule,
            "progress": progress, "start": min(times, default=None), "end": max(times, default=None)}


def cause(workdir: Path, logs: str) -> str:
    """The last lines of a failed job's log, which say why it stopped."""
    lines = []
    for name in logs.split(" (check log")[0].split(", "):
        log = workdir / name.strip()
        if log.is_file():
            lines += [x.strip() for x in log.read_text(errors="replace").splitlines() if x.strip()]
        else:
            lines.append(f"({name.strip()}: no such file)")
    return " / ".join(lines[-CAUSE_LINES:])


def parse_plan(path: Path) -> dict:
    """A dry run's job counts per rule and its total: Snakemake's "Job stats" table, or a
    sentence naming "N jobs (total)" and "N rule" (a start recorded by hand)."""
    text = path.read_text()
    rows = re.findall(r"^(\w+)\s+(\d+)$", text, flags=re.M)
    if rows:
        return {rule: int(n) for rule, n in rows}
    counts = {rule: int(n) for n, rule in re.findall(r"(\d+) ([a-z_]+)(?=,|\.|$)", text, flags=re.M)}
    total = re.search(r"(\d+) jobs \(total\)", text)
    if total:
        counts["total"] = int(total.group(1))
    return counts


def numbered(workdir: Path, pattern: str) -> dict[int, Path]:
    """logs/run{n}.log or logs/plan{n}.txt by n."""
    found = {}
    for path in (workdir / "logs").glob(pattern.format(n="*")):
        m = re.fullmatch(pattern.format(n=r"(\d+)").replace(".", r"\."), path.name)
        if m:
            found[int(m.group(1))] = path
    return dict(sorted(found.items()))


def resumes(workdir: Path, logs: dict[int, dict]) -> pd.DataFrame:
    """Each start (resumes.txt), its plan (what it had to compute) and what its run did: jobs
    finished, failed and rerun as incomplete."""
    starts, last, restored = {}, None, None
    text = workdir / "logs" / "resumes.txt"
    # scripts/long_run.sh's lines: "{time} run{n} commit {commit} planned: {jobs} jobs[ args: {args}]";
    # scripts/checkpoint.py's: "{time} restored {files} files from {folder} ({parts} parts)", before a start
    for line in text.read_text().splitlines() if text.is_file() else []:
        if m := re.match(r"\S+ restored (\d+) files from (\S+)", line):
            restored = f"{int(m.group(1)):,} files from {m.group(2)}"
        if m := re.match(r"(\S+) run(\d+) commit (\S+) planned:", line):
            last = int(m.group(2))
            starts[last] = {"at": m.group(1), "commit": m.group(3), "restored": restored or ""}
            restored = None
        if (m := re.search(r"jobs args: (.*)$", line)) and last is not None:
            starts[last]["args"] = m.group(1)
    plans = numbered(workdir, "plan{n}.txt")
    rows, left = [], None
    for n in sorted(set(starts) | set(plans) | set(logs)):
        plan = parse_plan(plans[n]) if n in plans else {}
        log = logs.get(n, {})
        done, of = log.get("progress", (None, None))
        planned = plan.get("total", of)
        # a resume's plan less what the run before it left to do: 0 is nothing recomputed
        recomputed = planned - left if None not in (planned, left) else ""
        left = planned - (done or 0) if planned is not None else None
        rows.append({"start": n, "at": starts.get(n, {}).get("at"), "commit": starts.get(n, {}).get("commit"),
                     "args": starts.get(n, {}).get("args", ""),
                     "planned": planned, "recomputed": recomputed,
                     "plan per rule": ", ".join(f"{r} {c}" for r, c in sorted(plan.items()) if r != "total"),
                     "done": done, "finished": log.get("finished"), "failed": len(log.get("errors", [])),
                     "rerun incomplete": "; ".join(f"{i['rule']} {i['what']}".strip() for i in log.get("incomplete", [])),
                     "first log time": log.get("start"), "last log time": log.get("end"),
                     "restored before it": starts.get(n, {}).get("restored", "")})
    return pd.DataFrame(rows, columns=["start", "at", "commit", "args", "planned", "recomputed", "plan per rule", "done", "finished",
                                       "failed", "rerun incomplete", "first log time", "last log time",
                                       "restored before it"])


def failures(workdir: Path, logs: dict[int, dict]) -> pd.DataFrame:
    """Every failed job of every run, with the cause its log gives."""
    rows = [{"run": n, "rule": e["rule"], "jobid": e.get("jobid"),
             "wildcards or output": e.get("wildcards") or e.get("output", ""),
             "log": e.get("log", "").split(" (check log")[0],
             "cause": cause(workdir, e.get("log", "")) if e.get("log") else ""}
            for n, log in logs.items() for e in log["errors"]]
    return pd.DataFrame(rows, columns=["run", "rule", "jobid", "wildcards or output", "log", "cause"])


def progress(starts: pd.DataFrame) -> tuple[int | None, int | None]:
    """(jobs done, jobs planned) of the study: the first start's plan less what the last start
    still had to do (its plan less the jobs its run has done)."""
    if starts.empty or pd.isna(starts["planned"].iloc[0]):
        return None, None
    first, last = starts.iloc[0], starts.iloc[-1]
    done = 0 if pd.isna(last["done"]) else int(last["done"])
    return max(int(first["planned"]) - (int(last["planned"]) - done), 0), int(first["planned"])


def to_do(plans: dict[int, Path], logs: dict[int, dict], jobs: pd.DataFrame) -> str | None:
    """What the last start still has to do per rule (its plan less the jobs its run finished),
    projected at each rule's mean wall per job so far (over every benchmark file of the rule:
    all robots, strategies and starts): an ETA for an unfinished run, at the load it ran under.
    None where it cannot be known: the last start has no plan, its dry run failed, or its log
    does not name the finished jobs' rules."""
    n = max(set(plans) | set(logs), default=None)
    if n is None or n not in plans:
        return None
    plan, log = parse_plan(plans[n]), logs.get(n, {})
    if "total" not in plan:
        return "nothing" if "Nothing to be done" in plans[n].read_text() else None
    if log.get("finished") and not log.get("by_rule"):
        return None
    left = {r: c - log.get("by_rule", {}).get(r, 0) for r, c in plan.items() if r != "total"}
    left = {r: c for r, c in sorted(left.items()) if c > 0}
    if not left:
        return "nothing"
    mean = jobs.assign(job=job_rules(jobs)).groupby("job")["s"].mean()
    known = {r: c * mean[r] for r, c in left.items() if r in mean.index and pd.notna(mean[r])}
    unknown = sum(c for r, c in left.items() if r not in known)
    text = ", ".join(f"{r} {c}" + (f" ({known[r] / 3600:.1f} h)" if r in known else "") for r, c in left.items())
    return (f"{sum(left.values())} jobs: {text}; {sum(known.values()) / 3600:.1f} h at the measured rules' mean wall"
            + (f", not counting the {unknown} jobs of rules with none measured yet" if unknown else ""))


def spans(starts: pd.DataFrame) -> list[tuple[dt.datetime, dt.datetime]]:
    """The time each start's run was going: from its log's first time to its last."""
    return [(a, b) for a, b in zip(starts["first log time"], starts["last log time"]) if pd.notna(a) and pd.notna(b)]


def overlap(mine: list, theirs: list) -> dt.timedelta:
    """How long two runs' spans were going at the same time (each run's own spans do not overlap)."""
    return sum((max(min(b, d) - max(a, c), dt.timedelta()) for a, b in mine for c, d in theirs), dt.timedelta())


def beside(starts: pd.DataFrame, others: list[Path]) -> list[tuple[str, str]]:
    """Summary rows: how long the run went, and how much of it another study ran on the same
    machine, from both runs' logs. Timings made beside another run are not the machine's own."""
    mine = spans(starts)
    going = sum((b - a for a, b in mine), dt.timedelta())
    rows = [("time its starts ran (first to last log time)", f"{going.total_seconds() / 3600:.2f} h")]
    for other in others:
        logs = {n: parse_log(path) for n, path in numbered(other, "run{n}.log").items()}
        if not logs:
            raise SystemExit(f"--beside {other}: no logs/run*.log there; not a study's work directory")
        shared = overlap(mine, spans(resumes(other, logs)))
        rows.append((f"of it beside {other}", f"{shared.total_seconds() / 3600:.2f} h "
                     f"({shared / going:.0%}), from the logs of both" if going else "0 h"))
    return rows


def markdown(frame: pd.DataFrame) -> str:
    """A frame as a Markdown table (pandas' to_markdown needs tabulate, which the project lacks)."""
    def cell(x) -> str:
        return "" if x is None or (isinstance(x, float) and pd.isna(x)) else str(x).replace("|", "\\|")

    lines = ["| " + " | ".join(frame.columns) + " |", "|" + " --- |" * len(frame.columns)]
    lines += ["| " + " | ".join(cell(x) for x in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join(lines)


def report(workdir: Path, others: list[Path] = ()) -> tuple[str, pd.DataFrame]:
    """The Markdown report and the per-stage table; OTHERS: work dirs of studies run on the same
    machine meanwhile."""
    results = workdir / "results"
    if not results.is_dir():
        raise SystemExit(f"{workdir}: no results/ folder; not a study's work directory")
    logs = {n: parse_log(path) for n, path in numbered(workdir, "run{n}.log").items()}
    jobs, starts = benchmarks(workdir), resumes(workdir, logs)
    table, fails = per_stage(jobs), failures(workdir, logs)
    done, planned = progress(starts)
    size = disk_size(results)
    plans = numbered(workdir, "plan{n}.txt")
    first_plan = parse_plan(next(iter(plans.values()))) if plans else {}
    measured = job_rules(jobs).value_counts()
    per_rule = ", ".join(f"{rule} {measured.get(rule, 0)} of {n}" for rule, n in sorted(first_plan.items())
                         if rule != "total")
    commits = list(dict.fromkeys(starts["commit"].dropna()))
    read = ([f"{len(jobs)} benchmark files under {results}"]
            + [str(p) for p in sorted((workdir / "logs").glob("*")) if p.is_file()])
    last = starts["last log time"].dropna().max()
    out = [f"# Cost of the study in {workdir}", "",
           f"Ran from commit {', then '.join(commits) or 'unknown (no logs/resumes.txt)'}. "
           f"Made at {dt.datetime.now(dt.timezone.utc):%Y-%m-%dT%H:%M:%SZ} by `scripts/study_cost.py` from: "
           + "; ".join(read) + "." + (f" The logs' last time: {last}." if last is not None and pd.notna(last) else ""), ""]
    total = table[table["stage"] == "total"]
    estimated = table[table["stage"].str.startswith("estimated")]
    out += ["## Summary", "", markdown(pd.DataFrame([
        ("jobs done of planned", f"{done} of {planned}" if planned else "unknown (no plan file)"),
        ("jobs with a benchmark file", len(jobs)),
        ("of the first start's plan, per rule", per_rule or "no plan per rule"),
        ("still to do, projected", to_do(plans, logs, jobs) or "unknown (the last start has no plan of jobs, or its log names no finished job's rule)"),
        ("wall time, all jobs", f"{total['wall_h'].iloc[0]:.2f} h" if len(total) else "0 h"),
        ("wall time, the estimated stages", (f"{estimated['wall_h'].iloc[0]:.2f} h against {ESTIMATE_H} h estimated "
                                             f"({estimated['wall_h'].iloc[0] / ESTIMATE_H:.0%}; {ESTIMATE_SOURCE})")
         if len(estimated) else f"none yet ({ESTIMATE_SOURCE})"),
        ("CPU time, all jobs", f"{total['cpu_h'].iloc[0]:.2f} h" if len(total) else "0 h"),
        ("peak memory (max_rss)", f"{total['max_rss_mb'].iloc[0]} MB, {total['peak_job'].iloc[0]}" if len(total) else ""),
        ("results/ on disk", f"{size / 1e6:.1f} MB ({size:,} bytes)"),
        ("failed jobs", len(fails)),
        *beside(starts, others),
    ], columns=["what", "value"])), "",
        "## Wall time per stage and robot", "",
        "Sums of the jobs' wall seconds (`s`) and CPU seconds (`cpu_time`) in their benchmark files; "
        "one job at a time on 2 cores, so the wall sum is the run's time.", "",
        markdown(table), "", "## Failed jobs", "",
        markdown(fails) if len(fails) else "None.", "", "## Starts and resumes", "",
        "Planned: the dry run's jobs before the start (logs/plan{n}.txt); recomputed: that plan less "
        "what the start before left to do (0: nothing done before was planned again; below 0: a restore "
        "or another run did some of it); finished, failed and rerun as incomplete: from its Snakemake "
        "log (logs/run{n}.log).", "",
        markdown(starts) if len(starts) else "No logs.", ""]
    return "\n".join(out), table


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("workdir", type=Path, help="the study's work directory (with results/ and logs/)")
    ap.add_argument("--out", type=Path, required=True, help="the Markdown report; the CSV goes beside it")
    ap.add_argument("--beside", type=Path, action="append", default=[], metavar="DIR",
                    help="the work dir of another study that ran on this machine meanwhile (repeatable): "
                         "the report says how much of the run it overlapped")
    args = ap.parse_args()
    text, table = report(args.workdir, args.beside)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    table.to_csv(args.out.with_suffix(".csv"), index=False)
    print(text)


if __name__ == "__main__":
    main()
