"""A study's stages as the workflow runs them: what each stage reads, where its outputs live,
the named scenarios of a study, and the outputs scenarios share.

A scenario is the study's config with an overlay merged (config `scenarios`). Each stage of a
scenario has a key: the hash of the settings it reads, the code it runs, the software that
runs it and the keys of the stages it reads from (the robot file's bytes for the models). A
stage's outputs live in the store under their key, results/store/{key}/, so whether a result
exists depends on what produced it alone, never on the order, names or presence of the
scenarios; each study's folder shows its stored files as links (`view`, docs/outputs.md).
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

from .config import (ConfigError, KIND, check, follow_robots, merge, resolve_robot_dirs, robot_path, schema_problem,
                     study_robots)
from .morphology import FOLDER

PLAIN = "results/"
STORE = "results/store/"
KEY_LENGTH = 16  # hex digits of the sha256 that name a key's folder
COMPARISON_ROOT = "results/comparisons/"  # a scenario file's comparison, and its scenarios' folders
LEGACY_SCENARIO_ROOT = "results/scenarios/"  # where scenarios lived before their comparison's folder (migrate)
NAME = re.compile(r"[A-Za-z0-9_-]+")
MODEL_PHYSICS = ("timestep", "integrator", "cone", "friction")  # the model file is the same on either backend


@dataclass(frozen=True)
class Stage:
    """What a stage reads of the config: whole sections, and some keys of others (`parts`;
    `None` for every key of a section but `figure-only` ones), and the CLI command it runs."""
    sections: tuple = ()
    parts: dict = field(default_factory=dict)
    command: str = ""
    upstream: tuple = ()  # the stages whose outputs it reads ("primitives": the strategy's)


LEARN = ("seed", "module", "cpg", "pso")
PREDEFINED = {"physics": ("backend",), "primitives": ("predefined", "virtual_goal", "start", "chained_budget")}  # the task-based keys do not rerun r and a
STAGES = {
    "model": Stage(("module", "servo"), {"scene": ("start",), "physics": MODEL_PHYSICS}, "cli:cmd_model"),
    # the robot in the scene, for the planner; learning never reaches the obstacles, so it
    # runs on the model above and a change of the scene reruns no learning
    "scene": Stage(("module", "servo"), {"scene": ("start", "obstacles"), "physics": MODEL_PHYSICS}, "cli:cmd_model"),
    "predefined": Stage(LEARN, PREDEFINED, "cli:_learn", ("model",)),
    "adapted": Stage(LEARN, PREDEFINED, "cli:_learn", ("model", "predefined")),
    "taskbased": Stage(LEARN, {"physics": ("backend",),
                               "primitives": ("taskbased", "taskbased_learner", "start", "chained_budget")},
                       "cli:_learn", ("model",)),
    # rrt: every key but the Fig. 8 examples (adding an example must not rerun every evaluation)
    "evaluate": Stage(("seed", "module", "cpg", "scene"), {"primitives": ("virtual_goal",), "rrt": None,
                                                            "physics": ("backend",)},
                      "cli:cmd_evaluate", ("scene", "primitives")),
    "execute": Stage(("seed", "module", "cpg"), {"primitives": ("virtual_goal",), "physics": ("backend",)},
                     "cli:cmd_execute", ("model", "primitives")),
}
NOT_READ = {"rrt": ("examples",)}
SIMULATING = ("predefined", "adapted", "taskbased", "evaluate", "execute")


def settings(config: dict, sections=(), parts=None) -> str:
    """The config sections a stage reads, as one JSON string (a rule's params), so a stage
    reruns only when what it reads changes."""
    chosen = {key: config[key] for key in sections}
    for key, keys in (parts or {}).items():
        keys = [k for k in config[key] if k not in NOT_READ.get(key, ())] if keys is None else keys
        chosen[key] = {k: config[key][k] for k in keys}
    return json.dumps(chosen, sort_keys=True)


def stage_settings(config: dict, stage: str) -> str:
    return settings(config, STAGES[stage].sections, STAGES[stage].parts)


# what the simulating stages compute with: the physics, the arrays, the hull of strategy m's cost
# (scipy) and the model's parts (dm_control's mjcf)
SOFTWARE = ("mujoco", "numpy", "scipy", "dm_control")
LEGACY_SOFTWARE = ("mujoco", "numpy")  # what the layout before the store recorded (migrate checks it)


def software(config: dict, names=SOFTWARE) -> str:
    """The versions of the packages whose numbers a simulating stage's results depend on: a
    new one reruns them (a rule's param, and part of the stage's key), and the results record them."""
    names = (*names, *(("mujoco-warp", "warp-lang") if config["physics"]["backend"] == "warp" else ()))
    return json.dumps({name: _version(name) for name in names}, sort_keys=True)


@functools.cache
def _version(name: str) -> str | None:
    """An installed package's version, looked up once a process (every stage's key asks)."""
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


def scenario_root(comparison: str, name: str) -> str:
    """A scenario's study folder: in its comparison's, so that two scenario files that both name
    a scenario (e.g. `rest`) keep their tables and figures apart."""
    return f"{COMPARISON_ROOT}{comparison}/{name}/"


def scenario_configs(config: dict, root: Path, overlays_given: dict, comparison: str) -> dict[str, dict]:
    """Each study's config by its root: the plain study's (results/), then each scenario's
    (scenario_root), its overlay merged on the plain one and checked as the plain one is; an
    error names the scenario and the key."""
    studies = {PLAIN: config}
    for name, overlay in (config.get("scenarios") or {}).items():
        where = f"scenarios.{name}"
        if not NAME.fullmatch(name):
            raise ConfigError(f"{where}: a scenario's name is letters, digits, - and _ (it names a folder)")
        if not isinstance(overlay, dict):
            raise ConfigError(f"{where}: an overlay is a mapping of config sections, not {type(overlay).__name__}")
        if "scenarios" in overlay:
            raise ConfigError(f"{where}.scenarios: a scenario cannot hold scenarios")
        studies[scenario_root(comparison, name)] = overlaid(config, overlay, root, overlays_given, where)
    return studies


def overlaid(config: dict, overlay: dict, root: Path, overlays_given: dict, where: str) -> dict:
    """The plain study's config with `overlay` merged, checked as the plain one is; an error
    names `where` and the key."""
    from snakemake.utils import validate

    schema = Path(root) / "workflow/schemas/config.schema.yaml"
    merged = merge(config, overlay)
    merged["scenarios"] = {}
    if "robot_dir" in overlay:
        merged["robot_dir"] = overlay["robot_dir"]
    problem = schema_problem(merged, schema)
    if problem:
        raise ConfigError(f"{where}: {problem}")
    validate(merged, str(schema))
    try:
        follow_robots(merged, merge(overlays_given, overlay))
        if "robot_dir" in overlay:
            resolve_robot_dirs(merged, root)
        check(merged)
    except ConfigError as err:
        raise ConfigError(f"{where}: {err}") from None
    return merged


MORPHOLOGY = "results/morphology/"


def comparison_name(config: dict, configfiles) -> str:
    """Where the scenarios' comparison lands: config `comparison`, else the name of the last
    config file that names scenarios, so that two scenario files compared in one folder keep both."""
    import yaml

    if config.get("comparison"):
        return config["comparison"]
    named = [Path(f).stem for f in configfiles if "scenarios" in (yaml.safe_load(Path(f).read_text()) or {})]
    name = named[-1] if named else "scenarios"
    if not NAME.fullmatch(name):
        raise ConfigError(f"{name}: a scenario file's name names its comparison's folder: letters, digits, - and _"
                          " (or set `comparison`)")
    return name


def morphology_config(config: dict, root: Path, overlays_given: dict, generated: list[str]) -> dict:
    """The morphology study (config `morphology`, docs/morphology.md): the generated robots
    (in results/morphology/robots, searched first) and `morphology.beside`, healthy, with r
    and m; the failure levels and strategies are the overlays' where they set them."""
    beside = config["morphology"]["beside"]
    clash = sorted(set(beside) & set(generated))
    if clash:
        raise ConfigError(f"morphology.beside: {clash} are names of generated robots (rand01, ...); rename yours")
    overlay = {"robots": generated + beside, "gallery": [],
               "robot_dir": [str(Path(FOLDER).absolute()), *config["robot_dir"]]}
    if "strategies" not in overlays_given:
        overlay["strategies"] = [s for s in config["strategies"] if s != "a"]  # a on a healthy robot is r re-learned
    elif not {"r", "m"} <= set(config["strategies"]):
        raise ConfigError(f"strategies: {config['strategies']}: the morphology study compares r and m; name both")
    if "levels" not in overlays_given.get("failures", {}):
        overlay["failures"] = {"levels": [0], "sample": None}
    return overlaid(config, overlay, root, overlays_given, "morphology")


PATHS = {
    "model": "{root}models/{robot}.xml",
    "scene": "{root}scenes/{robot}.xml",
    "predefined": "{root}primitives/{robot}/predefined.json",
    "adapted": "{root}primitives/{robot}/adapted/{broken}.json",
    "taskbased": "{root}primitives/{robot}/taskbased/{broken}.json",
    "evaluate": "{root}trials/{robot}/{strategy}/{broken}.csv",
    "execute": "{root}primitives/{robot}/executed/{strategy}/{broken}.json",
}


RUNS = ("evaluate", "execute")  # stages with a key per strategy


def stored(key: str, stage: str, robot: str, broken: str = "none", strategy: str | None = None) -> str:
    """A stage's output in the store: its key's folder, then the path it has in a study's folder."""
    return f"{STORE}{key}/" + PATHS[stage].format(root="", robot=robot, broken=broken, strategy=strategy)


class Studies:
    """The plain study and its scenarios, with each stage's key, which names its outputs' place in the store."""

    def __init__(self, configs: dict[str, dict], code: dict[str, str]):
        self.configs = configs
        self.code = code  # a stage's code hash by its command
        self._keys: dict = {}
        self._roots: dict = {}  # (key, robot): a study with that robot's stage of that key (any: they compute the same)

    def key(self, root: str, stage: str, robot: str, strategy: str | None = None) -> str:
        """The hash of all a stage's outputs of one robot depend on (per strategy for the runs)."""
        memo = (root, stage, robot, strategy)
        if memo not in self._keys:
            config, spec = self.configs[root], STAGES[stage]
            parts = {"stage": stage, "settings": stage_settings(config, stage), "code": self.code[spec.command]}
            if stage in SIMULATING:
                parts["software"] = software(config)
            if stage in ("model", "scene"):
                parts["robot"] = digest(robot_path(config, robot))
            for up in spec.upstream:
                if up == "primitives":
                    parts[up] = self.key(root, KIND[strategy], robot)
                else:
                    parts[up] = self.key(root, up, robot)
            key = hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()[:KEY_LENGTH]
            self._keys[memo] = key
            self._roots.setdefault((key, robot), root)
        return self._keys[memo]

    def path(self, root: str, stage: str, robot: str, broken: str = "none", strategy: str | None = None) -> str:
        """Where `root`'s study finds a stage's output for a robot (and failure set, strategy): the store."""
        if stage == "primitives":  # the file a strategy plans with
            stage = KIND[strategy]
            strategy = None
        return stored(self.key(root, stage, robot, strategy if stage in RUNS else None), stage, robot, broken, strategy)

    def root_of(self, key: str, robot: str) -> str:
        """A study whose stage of this robot has this key: its config is the one the stored job
        runs with. Two robot files with the same bytes share a key, not a study: the robot's name
        picks one that models it."""
        if (key, robot) not in self._roots:
            for root, config in self.configs.items():
                for modelled in study_robots(config):
                    for stage in STAGES:
                        for strategy in (config["strategies"] if stage in RUNS else [None]):
                            self.key(root, stage, modelled, strategy)
        if (key, robot) not in self._roots:
            raise ConfigError(f"{STORE}{key}: no stage of {robot} in this config's studies has this key (a stored"
                              " result of another config or code: run with that config to use it)")
        return self._roots[(key, robot)]

    def legacy_path(self, root: str, stage: str, robot: str, broken: str = "none", strategy: str | None = None):
        """Where the layout before the store kept the output: under the first study (plain first,
        then the scenarios in the config's order) with the same key; for `migrate` only."""
        if stage == "primitives":
            stage, strategy = KIND[strategy], None
        runs = strategy if stage in RUNS else None
        mine = self.key(root, stage, robot, runs)
        holder = next(other for other in self.configs
                      if _has(self.configs[other], robot) and self.key(other, stage, robot, runs) == mine)
        return PATHS[stage].format(root=legacy_root(holder), robot=robot, broken=broken, strategy=strategy)


def legacy_root(root: str) -> str:
    """A study's folder in the layout before the store: a scenario's was results/scenarios/{name}/."""
    return f"{LEGACY_SCENARIO_ROOT}{root.split('/')[-2]}/" if root.startswith(COMPARISON_ROOT) else root


def view(pairs, out) -> None:
    """Show stored files in a study's folder: each (path, stored) as a relative link, so the
    folder can be moved with its store; `out` names them. A plain file of the layout before
    the store is replaced only when its bytes are the stored ones (else `migrate` first)."""
    import os

    from .io import write_text

    for mine, target in pairs:
        link, target = Path(mine), Path(target)
        if link.exists() and not link.is_symlink() and link.read_bytes() != target.read_bytes():
            raise OSError(f"{link}: a result of the layout before the store, not the stored {target};"
                          " `snakemake migrate` moves such files into the store (docs/running.md)")
        link.parent.mkdir(parents=True, exist_ok=True)
        temporary = link.with_name(f".{link.name}.link")
        temporary.unlink(missing_ok=True)
        temporary.symlink_to(os.path.relpath(target, link.parent))
        temporary.replace(link)
    write_text(out, "path,stored\n" + "".join(f"{mine},{target}\n" for mine, target in pairs))


def recorded_params(path: str, metadata: str = ".snakemake/metadata") -> list[str] | None:
    """The params Snakemake recorded for an output (their reprs), read from its metadata folder
    as Snakemake 9 lays it out (the path, URL-safe base64, split where a name grows too long)."""
    record = record_path(path, metadata)
    return json.loads(record.read_text()).get("params") if record.is_file() else None


def record_path(path: str, metadata: str = ".snakemake/metadata") -> Path:
    """Where Snakemake 9 keeps an output's record (persistence/file.py: the path in URL-safe
    base64, split into folders where a name would pass the file system's longest)."""
    import base64
    import os

    name = base64.urlsafe_b64encode(path.encode()).decode()
    longest = (os.pathconf(metadata, "PC_NAME_MAX") if Path(metadata).is_dir() else 255) or 255
    parts = [name[i:i + longest - 1] for i in range(0, len(name), longest - 1)]
    return Path(metadata, *["@" + part for part in parts[:-1]], parts[-1])


def migrate(moves, recorded=recorded_params) -> list[str]:
    """Move results of the layout before the store to their stored place, recomputing nothing.
    `moves`: (old, stored, the params the stored job has); an old file moves only when
    Snakemake's record of it (`recorded(path)`: its params) holds those params, i.e. it was made
    with the same settings, code and software. Nothing moves if any file is refused."""
    import shutil

    todo, refused = {}, []  # by the stored file: studies that share a stage name it more than once
    for old, target, params in moves:
        old, target = Path(old), Path(target)
        if target.exists() or target in todo or not old.is_file() or old.is_symlink():
            continue
        record = recorded(str(old))
        if record is not None and set(map(repr, params)) <= set(record):
            todo[target] = old
        else:
            refused.append((old, target))
    if refused:
        raise ConfigError(f"migrate: {len(refused)} files have no record of being made with this config's settings,"
                          f" code and software (first: {refused[0][0]}); nothing was moved")
    for target, old in todo.items():
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(old, target)  # keeps its modification time: nothing downstream looks newer
    return [f"{old} -> {target}" for target, old in todo.items()]


def fig13_cases(config: dict) -> list:
    """Fig. 13's cases of a study: those of its robots, as Figs 8 and 11 follow them (a study of
    the Lizard alone runs the Lizard's cases); a case that names no robot file, or a failure set
    its robot lacks, is refused by name (config.check_fig13)."""
    from .config import check_fig13, fig13_cases as named
    from .robot import RobotError

    def known(robot):
        try:
            return robot_path(config, robot) is not None
        except RobotError:
            return False

    robots = [case.robot for case in named(config) if known(case.robot)]
    checked = check_fig13({**config, "gallery": list(config["gallery"]) + robots})
    return [case for case in checked if case.robot in config["robots"]]


EXECUTION = ("threads",)  # how a study runs, not what it computes


def recorded(config: dict) -> dict:
    """The config recorded beside a study's results: all but how it was run."""
    return {key: value for key, value in config.items() if key not in EXECUTION}


def digest(path) -> str:
    """A file's bytes as a hash: what a stage reads of a robot file, wherever it lies."""
    from .robot import robot_bytes

    return hashlib.sha256(robot_bytes(path)).hexdigest()[:16]


def _has(config: dict, robot: str) -> bool:
    """Whether a study models the robot: only such a study holds its outputs, in its own folder."""
    return robot in study_robots(config)


# Rollouts of a chained PSO iteration against the paper's (4 primitives, 20 particles: 420 and
# 660 against 80; docs/scenarios.md), for a cluster job's time limit.
CHAINED = {"predefined": 420 / 80, "adapted": 420 / 80, "taskbased": 660 / 80}


def runtime(stage: str, config: dict, modules: int, threads: int, attempt: int) -> int:
    """Minutes a cluster job of one failure set asks for: the measured per-set time of the
    paper study (docs/timings.md: 27-28 s to learn, 10-19 s to evaluate a Lizard set on 2
    threads) scaled by the budget, the robot's size and the threads, five times over, plus
    the job's start; each retry asks for as much again. Chained learning (primitives.start)
    runs up to CHAINED times the rollouts of an iteration, and as many iterations only when
    its budget is `iterations`."""
    tau = config["cpg"]["tau"] / 2.0
    size = modules / 14 * 2 / max(threads, 1)
    if stage in ("predefined", "adapted", "taskbased"):
        seconds = 30 * config["pso"]["particles"] * config["pso"]["iterations"] / 2000 * tau * size
        if config["primitives"].get("start") == "chained" and config["primitives"].get("chained_budget") == "iterations":
            seconds *= CHAINED[stage]
    elif stage == "evaluate":
        k = config["rrt"]["k_extended"] or 2 * config["rrt"]["k_max"]
        seconds = 20 * config["rrt"]["runs"] / 20 * k / 300 * tau * size
    else:
        seconds = 5
    return attempt * (2 + math.ceil(5 * seconds / 60))


def memory(attempt: int) -> int:
    """MB a job asks for: the heavy jobs peak at 150-340 MB (docs/timings.md); each retry doubles it."""
    return 1000 * 2 ** (attempt - 1)


def compare(summaries: dict):
    """Every scenario's summary rows in one table, the scenario's name first."""
    import pandas as pd

    frames = [summary.assign(scenario=name) for name, summary in summaries.items()]
    table = pd.concat(frames, ignore_index=True)
    return table[["scenario"] + [c for c in table.columns if c != "scenario"]]
