"""Pack a long run's finished work into the repository, in parts (docs/maintainers.md).

A long run's work folder lives on one machine; its parts in the repository outlive it, and the
finished study's parts are what users restore (published/, modexp.published). Every stage output
in the store (`results/store/{key}/...`) is named by the hash of what produced it (settings,
stage version, software, its inputs' keys), so a finished one is valid for any later run of the same commit. `save`
packs the work folder's files that are finished and not yet saved, or changed since, into a new
part `DIR/partNN.tar.xz` and lists them in `DIR/MANIFEST.tsv` (path, sha256, part), to be
committed. `restore` unpacks every part into a work folder the machine lost, checks each file's
hash, and gives them all one modification time, so that no input looks newer than its output.
Snakemake then computes only what is missing: it has no record (`.snakemake/metadata`) of the
restored files, and a missing record triggers no rerun.

Finished: a file under `results/` or the run's `logs/` that Snakemake has not marked incomplete
(`.snakemake/incomplete/`, a running job's outputs), and not a temporary file (a name starting
with a dot, modexp.io's atomic writes). A log still being written is saved as it is and saved
again by a later `save` once it has changed; `restore` takes each file's last saved version.

  .venv/bin/python scripts/checkpoint.py save /work/full published/full --source /work/full-src
  .venv/bin/python scripts/checkpoint.py restore published/full /work/full --source /work/full-src

The folder's COMMIT names the commit the run came from (its worktree must be clean): the files
outside the store (tables, figures, the run's logs) are not keyed, so a checkpoint serves one
commit's run only.
"""

from __future__ import annotations

import argparse
import datetime as dt
import hashlib
import io
import os
import sys
import tarfile
import tempfile
import time
from pathlib import Path

from modexp.study import record_path
from publish import PublishError, commit_of  # scripts/publish.py, beside this file

SAVED = ("results", "logs")  # the work folder's folders a checkpoint keeps
MANIFEST = "MANIFEST.tsv"
COMMIT = "COMMIT"  # the commit the run came from: the files outside the store are not keyed
HEADER = "path\tsha256\tpart\n"


class CheckpointError(Exception):
    pass


def content(path: Path) -> bytes:
    """A file's bytes, or a link's target: what the manifest's hash is of."""
    return ("link:" + os.readlink(path)).encode() if path.is_symlink() else path.read_bytes()


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def manifest(folder: Path) -> dict[str, tuple[str, str]]:
    """The saved files: path -> (sha256, part) of its last saved version."""
    listed = folder / MANIFEST
    if not listed.is_file():
        return {}
    lines = listed.read_text().splitlines()
    if not lines or lines[0] + "\n" != HEADER:
        raise CheckpointError(f"{listed}: not a checkpoint manifest (its first line is not {HEADER.strip()!r})")
    saved = {}
    for line in lines[1:]:
        path, digest, part = line.split("\t")
        saved[path] = (digest, part)
    return saved


def finished(workdir: Path) -> list[str]:
    """The work folder's files a checkpoint may keep, relative to it, sorted."""
    incomplete = workdir / ".snakemake" / "incomplete"
    files = []
    for top in SAVED:
        for parent, folders, names in os.walk(workdir / top):  # a link to a folder is listed, not followed
            for name in folders + names:
                path = Path(parent, name)
                if name.startswith(".") or not (path.is_symlink() or path.is_file()):
                    continue
                relative = path.relative_to(workdir).as_posix()
                if not (incomplete.is_dir() and record_path(relative, str(incomplete)).exists()):
                    files.append(relative)
    return sorted(files)


def check_commit(folder: Path, source: Path) -> str:
    """The commit of the run's worktree, which must be the checkpoint's."""
    commit = commit_of(source)
    held = (folder / COMMIT).read_text().strip() if (folder / COMMIT).is_file() else commit
    if held != commit:
        raise CheckpointError(f"{folder} holds a run of {held}, {source} is at {commit}")
    return commit


def save(workdir: Path, folder: Path, source: Path, beside: tuple = ()) -> list[str]:
    """Pack the finished files not yet saved, or changed since, into the next part; a file whose
    bytes another archive holds (`beside`: e.g. published/full, restored into the work folder
    first) is not packed again."""
    if not (workdir / "results").is_dir():
        raise CheckpointError(f"{workdir}: no results/ to save")
    commit = check_commit(folder, source)
    saved = manifest(folder)
    known = {digest for other in beside for digest, _ in manifest(Path(other)).values()}
    todo = [relative for relative in finished(workdir)
            if saved.get(relative, (None,))[0] != (digest := sha256(content(workdir / relative))) and digest not in known]
    if not todo:
        return []
    parts = sorted(folder.glob("part*.tar.xz"))
    part = f"part{len(parts) + 1:02d}.tar.xz"
    folder.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=folder, prefix=f".{part}.") as tmp:  # removed unless renamed
        with tarfile.open(fileobj=tmp, mode="w:xz") as tar:
            for relative in todo:  # read again, once: a log still being written is packed as hashed
                data = content(workdir / relative)
                info = tar.gettarinfo(workdir / relative, arcname=relative)
                info.mtime, info.uid, info.gid, info.uname, info.gname = 0, 0, 0, "", ""
                if info.isreg():
                    info.size = len(data)
                    tar.addfile(info, io.BytesIO(data))
                else:
                    tar.addfile(info)
                saved[relative] = (sha256(data), part)
        tmp.flush()
        os.chmod(tmp.name, 0o644)
        os.link(tmp.name, folder / part)
    text = HEADER + "".join(f"{p}\t{d}\t{n}\n" for p, (d, n) in sorted(saved.items()))
    with tempfile.NamedTemporaryFile("w", dir=folder, prefix=f".{MANIFEST}.", delete=False) as tmp:
        tmp.write(text)
    os.chmod(tmp.name, 0o644)
    os.replace(tmp.name, folder / MANIFEST)
    (folder / COMMIT).write_text(commit + "\n")
    return [f"{part}: {len(todo)} files, {(folder / part).stat().st_size / 2**20:.1f} MB"]


def restore(folder: Path, workdir: Path, source: Path, onto: bool = False) -> list[str]:
    """Unpack every part's last saved versions into a work folder that has neither results/ nor
    logs/, or (`onto`) over the published study a run was saved beside, which it never overwrites."""
    saved = manifest(folder)
    if not saved:
        raise CheckpointError(f"{folder}: no {MANIFEST}: not a checkpoint")
    check_commit(folder, source)
    held = [top for top in SAVED if (workdir / top).exists()]
    if held and not onto:
        raise CheckpointError(f"{workdir}/{held[0]} exists: restore fills only a work folder the machine lost")
    clash = [p for p in saved if os.path.lexists(workdir / p) and sha256(content(workdir / p)) != saved[p][0]]
    if clash:
        raise CheckpointError(f"{workdir / clash[0]} exists with other bytes: nothing was restored")
    by_part: dict[str, list[str]] = {}
    for path, (_, part) in saved.items():
        by_part.setdefault(part, []).append(path)
    with tempfile.TemporaryDirectory(dir=workdir.parent if workdir.parent.exists() else None) as tmp:
        staged = Path(tmp)
        for part, paths in sorted(by_part.items()):
            if not (folder / part).is_file():
                raise CheckpointError(f"{folder / part}: missing, the manifest lists {len(paths)} files in it")
            with tarfile.open(folder / part, mode="r:xz") as tar:
                tar.extractall(staged, members=[tar.getmember(p) for p in paths], filter="data")
        now = time.time()
        for path, (digest, _) in saved.items():
            if sha256(content(staged / path)) != digest:
                raise CheckpointError(f"{path}: its bytes are not those saved (sha256): nothing was restored")
            os.utime(staged / path, (now, now), follow_symlinks=False)
        workdir.mkdir(parents=True, exist_ok=True)
        for path in saved:  # file by file: the folders may hold the published study's already
            (workdir / path).parent.mkdir(parents=True, exist_ok=True)
            if os.path.lexists(workdir / path):
                os.remove(workdir / path)
            os.replace(staged / path, workdir / path)
    line = f"{dt.datetime.now(dt.timezone.utc):%Y-%m-%dT%H:%M:%SZ} restored {len(saved)} files from {folder}" \
           f" ({len(by_part)} parts)\n"
    (workdir / "logs").mkdir(exist_ok=True)
    with open(workdir / "logs" / "resumes.txt", "a") as log:
        log.write(line)
    return [line.strip()]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("save", help="pack the finished files not yet saved into a new part")
    p.add_argument("workdir", type=Path)
    p.add_argument("folder", type=Path, help="the checkpoint folder (committed)")
    p.add_argument("--beside", nargs="*", default=(), help="archives whose files are not packed again (published/full)")
    p = sub.add_parser("restore", help="unpack a checkpoint into a work folder the machine lost")
    p.add_argument("folder", type=Path)
    p.add_argument("workdir", type=Path)
    p.add_argument("--onto", action="store_true", help="over the published study it was saved beside")
    for p in sub.choices.values():
        p.add_argument("--source", type=Path, required=True, help="the worktree the run comes from")
    args = parser.parse_args(argv)
    try:
        if args.command == "save":
            notes = save(args.workdir, args.folder, args.source, args.beside) or [f"{args.folder}: nothing new to save"]
        else:
            notes = restore(args.folder, args.workdir, args.source, args.onto)
    except (CheckpointError, PublishError, OSError, tarfile.TarError) as error:
        print(f"checkpoint {args.command}: {error}", file=sys.stderr)
        return 1
    print("\n".join(notes))
    return 0


if __name__ == "__main__":
    sys.exit(main())
