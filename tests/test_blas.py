"""A result's bytes do not depend on the BLAS kernel the machine picks (OPENBLAS_CORETYPE; numpy's
OpenBLAS chooses one per processor unless told): a learning, an execution and an evaluation job
of the smoke study, run again with the kernel for the oldest x86-64 processors and with the
machine's own choice, write the bytes the study wrote. Before cost.distance, a vector's length
was BLAS's dot product, and the AVX-512 kernel's last bit differed from the others'."""

import json
import os
import platform
import subprocess
import sys
from pathlib import Path

import pytest

from modexp.study import record_path

JOBS = ("primitives/quadropod/taskbased/none.json", "primitives/quadropod/executed/r/2-6.json",
        "trials/quadropod/r/none.csv")
KERNELS = {"oldest": "Prescott", "the machine's": None}


def rerun(study: Path, shown: str, kernel: str | None, out: Path) -> dict[str, bytes]:
    """The job that wrote a study file, run again into `out` with that kernel: its outputs' bytes."""
    stored = os.path.relpath((study / "results" / shown).resolve(), study)
    record = json.loads(record_path(stored, str(study / ".snakemake/metadata")).read_text())
    command, outputs = record["shellcmd"], {}
    for path in sorted({p for p in command.split() if p.startswith("results/store/")} - set(record["input"])):
        outputs[path] = out / Path(path).name  # the job's outputs and its log
        command = command.replace(path, str(outputs[path]))
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env['PATH']}"
    if kernel:
        env["OPENBLAS_CORETYPE"] = kernel
    done = subprocess.run(["bash", "-c", command], cwd=study, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    return {path: target.read_bytes() for path, target in outputs.items() if "/logs/" not in path}


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"), reason="the kernel names are x86-64's")
@pytest.mark.parametrize("shown", JOBS)
def test_a_job_writes_the_same_bytes_with_any_blas_kernel(smoke_study, tmp_path, shown):
    for name, kernel in KERNELS.items():
        out = tmp_path / name.replace(" ", "_").replace("'", "")
        out.mkdir()
        written = rerun(smoke_study, shown, kernel, out)
        assert written, f"{shown}: the job's outputs were not found in its command"
        for path, data in written.items():
            assert data == (smoke_study / path).read_bytes(), f"{path} with {name} BLAS kernel ({kernel})"
