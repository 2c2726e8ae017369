"""A published study (published/{name}/) restored into a study folder, so that a user starts
from its finished stages instead of recomputing them.

The archive holds the study folder as it ran: its store, its links into it (which say which key
holds which stage of the plain study), its recorded
config and software (results/study.json) and the versions of the stages it ran with
(`STAGES.json` beside the parts). Each stored stage is adopted under the key this checkout
computes for it only when the key the archive's config, software and stage versions give is
that same key: so an adopted file is, by the stage-version rule (modexp.study), the one this
code would compute, and a stage whose version, settings or software moved is left for
Snakemake to compute, named in the record with what moved.
"""

from __future__ import annotations

import csv
import json
import os
import re
import shutil
import tarfile
import time
from pathlib import Path

from . import study
from .study import key_of as key_of_parts
from .config import ConfigError, robot_path

RECORD = "results/published/{name}.json"  # what a restore adopted and left, in the study folder
VERSIONS = "STAGES.json"  # beside the parts: the stage versions the archive's stages ran with


def _pattern(stage: str) -> list[re.Pattern]:
    """The study-folder paths of the plain study's stage (and of the files beside), wildcards as groups."""
    path = study.PATHS[stage].format(root=study.PLAIN, robot="{robot}", broken="{broken}", strategy="{strategy}")
    patterns = []
    for template in map(re.escape, study.beside(path, stage)):
        for name in ("robot", "broken", "strategy"):
            template = template.replace(re.escape("{" + name + "}"), f"(?P<{name}>[^/]+)")
        patterns.append(re.compile(template + "$"))
    return patterns


def archived_views(staged: Path, links: dict | None = None) -> list[tuple[str, str, str | None, str]]:
    """(stage, robot, strategy, old key) for each stored stage the archived plain study showed:
    read off its links into the store (every layout since the store has them); `links` gets
    each link's path by its stage, robot and strategy."""
    patterns = {stage: _pattern(stage) for stage in study.STAGES}
    found = {}
    for link in sorted((staged / study.PLAIN).rglob("*")):
        if not link.is_symlink():
            continue
        path, key = str(link.relative_to(staged)), study.key_in(os.readlink(link))
        for stage, pattern in ((stage, p) for stage, ps in patterns.items() for p in ps):
            match = pattern.match(path)
            if match and key:
                strategy = match.groupdict().get("strategy") if stage in study.RUNS else None
                found[(stage, match["robot"], strategy)] = key
                if links is not None:
                    links.setdefault((stage, match["robot"], strategy), []).append(path)
    return [(stage, robot, strategy, key) for (stage, robot, strategy), key in sorted(found.items(), key=str)]


def unpack(folder: Path, staged: Path) -> None:
    """Every part of the archive into `staged`, each file checked against the manifest's sha256."""
    import hashlib

    manifest = {}
    with (folder / "MANIFEST.tsv").open() as rows:
        for row in csv.DictReader(rows, delimiter="\t"):
            manifest[row["path"]] = row["sha256"]
    for part in sorted(folder.glob("part*.tar.xz")):
        with tarfile.open(part) as tar:
            tar.extractall(staged, filter="tar")
    for path, expected in manifest.items():
        file = staged / path
        data = ("link:" + os.readlink(file)).encode() if file.is_symlink() else file.read_bytes()
        if hashlib.sha256(data).hexdigest() != expected:
            raise ConfigError(f"{folder}: {path} does not match MANIFEST.tsv (a damaged archive)")


def restore(folder: Path, workdir: Path, config: dict, name: str, schema: Path, log: str | None = None) -> dict:
    """Adopt the archive's stored stages of the plain study into `workdir`'s store under this
    checkout's keys for `config`; returns (and writes, RECORD) what was adopted and what was left.
    The archive's robot files are this checkout's where their bytes are those it ran with
    (`robots` in STAGES.json); a robot whose file changed has none of its stages adopted."""
    folder, workdir = Path(folder), Path(workdir)
    if not (folder / "MANIFEST.tsv").is_file():
        raise ConfigError(f"{folder}: not a published study (no MANIFEST.tsv)")
    staged = workdir / "results/.published" / name
    shutil.rmtree(staged, ignore_errors=True)
    try:
        unpack(folder, staged)
        recorded = json.loads((staged / "results/study.json").read_text())
        software = json.dumps(recorded["software"], sort_keys=True)
        stages = json.loads((folder / VERSIONS).read_text())
        versions = stages["versions"]
        archived_config = _validated({**recorded["config"], "robot_dir": config["robot_dir"]}, schema)
        archived = study.Studies({study.PLAIN: archived_config}, versions, lambda _: software)
        current = study.Studies({study.PLAIN: config})
        changed = {robot for robot, digest in stages["robots"].items() if study.digest(robot_path(config, robot)) != digest}
        adopted, left, now = [], [], time.time()

        def adopt(entry: dict, then: str, robots: set, put) -> None:
            """Adopt one stored stage under its key, `put(folder)` filling its folder, or say what moved."""
            key = entry["key"]
            if robots & changed:
                left.append({**entry, "moved": ["the robot file's bytes"]})
            elif then != key:
                left.append({**entry, "moved": study.moved(archived.parts_of(then), current.parts_of(key),
                                                           archived.parts_of, current.parts_of)})
            else:
                target = workdir / study.STORE / key
                if not target.exists():
                    put(target)
                    (target / study.KEY_RECORD).write_text(json.dumps(current.parts_of(key), indent=1, sort_keys=True) + "\n")
                adopted.append({**entry, "files": sum(1 for f in target.rglob("*") if f.is_file())})

        links = {}
        for stage, robot, strategy, old in archived_views(staged, links):
            key = current.key(study.PLAIN, stage, robot, strategy)
            adopt({"stage": stage, "robot": robot, "strategy": strategy, "key": key},
                  archived.key(study.PLAIN, stage, robot, strategy), {robot},
                  lambda target, old=old: shutil.move(staged / study.STORE / old, target))
        for stage in study.STUDY_STAGES:  # Figs 12 and 13: links into the store, or files of the layout before
            files = study.beside(study.shown(study.PLAIN, stage, ""), stage)
            if all(os.path.lexists(staged / f) for f in files):
                key = key_of_parts(current.study_parts(study.PLAIN, stage))
                adopt({"stage": stage, "robot": None, "strategy": None, "key": key},
                      key_of_parts(archived.study_parts(study.PLAIN, stage)), set(stages["robots"]),
                      lambda target, files=files: _copy(staged, files, target))
        for entry in adopted:  # one time for all: no stored file looks newer than one made from it
            for file in (workdir / study.STORE / entry["key"]).rglob("*"):
                os.utime(file, (now, now))
        # and the study's folder linked to them as the archive's was, so that no view is to make
        study.view([(mine, f"{study.STORE}{entry['key']}/{Path(mine).relative_to(study.PLAIN)}")
                    for entry in adopted
                    for mine in links.get((entry["stage"], entry["robot"], entry["strategy"]),
                                          study.beside(study.shown(study.PLAIN, entry["stage"], ""), entry["stage"])
                                          if entry["stage"] in study.STUDY_STAGES else [])], base=workdir)
    finally:
        shutil.rmtree(workdir / "results/.published", ignore_errors=True)
    commit = (folder / "COMMIT").read_text().strip() if (folder / "COMMIT").is_file() else None
    result = {"archive": str(folder), "commit": commit, "versions": versions, "adopted": adopted, "left": left}
    record = workdir / RECORD.format(name=name)
    record.parent.mkdir(parents=True, exist_ok=True)
    record.write_text(json.dumps(result, indent=1) + "\n")
    if log:
        Path(log).parent.mkdir(parents=True, exist_ok=True)
        Path(log).write_text(summary(result, name))
    return result


def _copy(staged: Path, files: list[str], target: Path) -> None:
    """A study folder's files into a key's folder (a link is followed into the archive's store)."""
    for file in files:
        stored = target / Path(file).relative_to(study.PLAIN)
        stored.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(staged / file, stored)


def _validated(config: dict, schema: Path) -> dict:
    """The archived config with this checkout's defaults filled in for keys added since."""
    from snakemake.utils import validate

    config = json.loads(json.dumps(config))
    config.setdefault("threads", 1)
    validate(config, str(schema))
    return config


def summary(done: dict, name: str) -> str:
    """What a restore adopted and left, one line a stage left, for the log and the terminal."""
    lines = [f"published {name}: adopted {len(done['adopted'])} stored stages, left {len(done['left'])} to compute"]
    lines += [f"  {e['stage']} {e['robot'] or ''} {e['strategy'] or ''}: " + "; ".join(e["moved"]) for e in done["left"]]
    print(*lines, sep="\n")
    return "\n".join(lines) + "\n"
