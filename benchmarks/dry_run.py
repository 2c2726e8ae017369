"""CPU time of the paper study's dry run (3,000 jobs planned and printed), this checkout against
another (e.g. a worktree of an earlier commit), side by side in one run, each in a fresh folder:
every SLURM job and every `-n` pays the workflow's start. Beside them, Snakemake's own floor: a
trivial workflow of as many jobs (600 sets: two learning and three evaluation jobs each, one
input function and one params function a job, as the study's).

    python benchmarks/dry_run.py --baseline /path/to/other/checkout [--repeats 3]
"""

import argparse
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


FLOOR = """
N = range(600)
rule all:
    input: expand("t/{s}/{i}.csv", i=N, s=list("ram")), expand("l/{k}/{i}.json", i=N, k=list("at"))
rule learn:
    output: "l/{k}/{i}.json"
    params: settings=lambda w: w.k
    shell: "touch {output}"
rule evaluate:
    input: model="m.xml", primitives=lambda w: f"l/{'a' if w.s == 'a' else 't'}/{w.i}.json"
    output: "t/{s}/{i}.csv"
    params: settings=lambda w: w.s
    shell: "touch {output}"
rule model:
    output: "m.xml"
    shell: "touch {output}"
"""


def dry_run_cpu(checkout: Path) -> tuple[float, float, int]:
    """CPU seconds (user + system) and wall seconds of one dry run, and the jobs it planned."""
    import time

    with tempfile.TemporaryDirectory() as workdir:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        run = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--snakefile", str(checkout / "Snakefile"),
                              "--directory", workdir, "--cores", "2"], capture_output=True, text=True)
        wall = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if run.returncode != 0:
        sys.exit(f"dry run of {checkout} failed: {run.stderr[-2000:]}")
    total = [line.split()[1] for line in run.stdout.splitlines() + run.stderr.splitlines()
             if line.startswith("total ")]
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return cpu, wall, int(total[0]) if total else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, required=True, help="another checkout's root (its Snakefile)")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    if not (args.baseline / "Snakefile").is_file():
        sys.exit(f"--baseline {args.baseline}: no Snakefile there")
    runs = {"baseline": [], "this checkout": [], "Snakemake's floor": []}
    with tempfile.TemporaryDirectory() as floor:
        (Path(floor) / "Snakefile").write_text(FLOOR)
        for _ in range(args.repeats):  # interleaved, so a change of the machine's load falls on all
            runs["baseline"].append(dry_run_cpu(args.baseline))
            runs["this checkout"].append(dry_run_cpu(ROOT))
            runs["Snakemake's floor"].append(dry_run_cpu(Path(floor)))
    best = {}
    for name, measured in runs.items():
        cpu, wall, jobs = min(measured)
        best[name] = cpu
        print(f"{name}: {jobs} jobs, CPU {cpu:.1f} s (best of {len(measured)}; all: "
              f"{', '.join(f'{c:.1f}' for c, _, _ in measured)}), wall {wall:.1f} s")
    print(f"ratio this / baseline CPU: {best['this checkout'] / best['baseline']:.2f}")


if __name__ == "__main__":
    main()
