"""Atomic outputs: a killed job never leaves a half-written file that Snakemake would trust.
Checked inputs: a stage that reads a broken intermediate file names it and how to recover."""

from __future__ import annotations

import json
import math
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np


@contextmanager
def atomic_path(path: str | Path):
    """Yield a temporary path beside `path`; rename it onto `path` only if the block succeeds."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; outputs should read like any other file
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _plain(value):
    """JSON-safe values: numpy to Python, non-finite floats to null."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_json(path: str | Path, data) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(_plain(data), indent=1))


RECOVER = "remove it and rerun Snakemake, which rebuilds it"


class InputError(ValueError):
    """An input file that a stage cannot use; the message names the file and the way out."""


def read_json(path: str | Path, schema: str | None = None):
    """The JSON in `path`, checked against one of modexp.schemas.SCHEMAS when `schema` is named."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise InputError(f"{path}: not valid JSON ({err}); {RECOVER}") from None
    if schema is not None:
        from .schemas import SCHEMAS, violation

        found = violation(data, SCHEMAS[schema])
        if found is not None:
            where, error = found
            raise InputError(f"{path}: not a {schema} file ({error.message} at {where or 'the top level'}); {RECOVER}")
    return data


def read_table(path: str | Path, columns):
    """A CSV that a stage reads, with the `columns` it needs; refused with its name otherwise."""
    import pandas as pd

    try:
        table = pd.read_csv(path, dtype={"broken": str})
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as err:
        raise InputError(f"{path}: not a table ({err}); {RECOVER}") from None
    missing = [c for c in columns if c not in table.columns]
    if missing or table.empty:
        raise InputError(f"{path}: no rows or missing columns {missing}; {RECOVER}")
    return table


def write_text(path: str | Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)
