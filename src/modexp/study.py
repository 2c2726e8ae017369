"""A study's stages as the workflow runs them: what each stage reads, where its outputs live,
the named scenarios of a study, and the outputs scenarios share.

A scenario is the study's config with an overlay merged (config `scenarios`). Each stage of a
scenario has a key: the hash of the settings it reads, its version, the software that runs it
and the keys of the stages it reads from (the robot file's bytes for the models). A stage's
version stands for its code: it is bumped when the code changes the stage's bytes, and a test
(tests/test_stage_bytes.py) fails when bytes move under an unchanged version, so a refactor
keeps every key and a study of hours stays valid. A stage's outputs live in the store under
their key, results/store/{key}/, so whether a result exists depends on what produced it alone;
each study's folder shows its stored files as links, each made by a rule of its own (view_*)
that reruns when the link no longer points at the key the study computes (docs/store.md).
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
NAME = re.compile(r"[A-Za-z0-9_-]+")
MODEL_PHYSICS = ("timestep", "integrator", "cone", "friction")  # the model file is the same on either backend


@dataclass(frozen=True)
class Stage:
    """What a stage reads of the config: whole sections, and some keys of others (`parts`;
    `None` for every key of a section but `figure-only` ones)."""
    sections: tuple = ()
    parts: dict = field(default_factory=dict)
    upstream: tuple = ()  # the stages whose outputs it reads ("primitives": the strategy's)
    version: int = 1  # bumped when the stage's code changes its bytes (tests/test_stage_bytes.py)


LEARN = ("seed", "module", "cpg", "pso")
PREDEFINED = {"physics": ("backend",), "primitives": ("predefined", "virtual_goal", "start", "chained_budget")}  # the task-based keys do not rerun r and a
STAGES = {
    "model": Stage(("module", "servo"), {"scene": ("start",), "physics": MODEL_PHYSICS}),
    # the robot in the scene, for the planner; learning never reaches the obstacles, so it
    # runs on the model above and a change of the scene reruns no learning
    "scene": Stage(("module", "servo"), {"scene": ("start", "obstacles"), "physics": MODEL_PHYSICS}),
    "predefined": Stage(LEARN, PREDEFINED, ("model",)),
    "adapted": Stage(LEARN, PREDEFINED, ("model", "predefined")),
    "taskbased": Stage(LEARN, {"physics": ("backend",),
                               "primitives": ("taskbased", "taskbased_learner", "start", "chained_budget")},
                       ("model",)),
    # rrt: every key but the Fig. 8 examples (adding an example must not rerun every evaluation)
    "evaluate": Stage(("seed", "module", "cpg", "scene"), {"primitives": ("virtual_goal",), "rrt": None,
                                                            "physics": ("backend",)},
                      ("scene", "primitives")),
    "execute": Stage(("seed", "module", "cpg"), {"primitives": ("virtual_goal",), "physics": ("backend",)},
                     ("model", "primitives")),
}
# Stages of a whole study, not of a robot: Fig. 12's learning on the physical robot (and its
# supplement) and Fig. 13's plans executed on it; stored and shown as the others.
REALITY = ("seed", "module", "servo", "physics", "cpg", "pso", "reality")
STUDY_STAGES = {
    "realitygap": Stage(REALITY, {"scene": ("start",)}),
    "supplement": Stage(REALITY, {"scene": ("start",)}),
    # rrt: every key but the Fig. 8 examples (NOT_READ); reality: only its spreads (the physical robots)
    "fig13": Stage(("seed", "module", "physics", "cpg", "primitives", "scene", "fig13"),
                   {"rrt": None, "reality": ("perturbation",)}),
}
UPSTREAM = {up for stage in STAGES.values() for up in stage.upstream}  # the names of the keys a key holds
VERSIONS = {name: stage.version for name, stage in {**STAGES, **STUDY_STAGES}.items()}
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
    spec = STAGES.get(stage) or STUDY_STAGES[stage]
    return settings(config, spec.sections, spec.parts)


# what the simulating stages compute with: the physics, the arrays, the hull of strategy m's cost
# (scipy) and the model's parts (dm_control's mjcf)
SOFTWARE = ("mujoco", "numpy", "scipy", "dm_control")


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
    "realitygap": "{root}tables/fig12.csv",
    "supplement": "{root}tables/fig12_supplement.csv",
    "fig13": "{root}tables/fig13.csv",
}


RUNS = ("evaluate", "execute")  # stages with a key per strategy
BESIDE = {"model": (".png",), "evaluate": (".json",), "fig13": ("_runs.csv", "_paths.json")}  # more files a stage writes


def stored(key: str, stage: str, robot: str, broken: str = "none", strategy: str | None = None) -> str:
    """A stage's output in the store: its key's folder, then the path it has in a study's folder."""
    return f"{STORE}{key}/" + PATHS[stage].format(root="", robot=robot, broken=broken, strategy=strategy)


def shown(root: str, stage: str, robot: str, broken: str = "none", strategy: str | None = None) -> str:
    """Where a study's folder shows a stage's output (docs/outputs.md); "primitives": the strategy's."""
    if stage == "primitives":
        stage, strategy = KIND[strategy], None
    return PATHS[stage].format(root=root, robot=robot, broken=broken, strategy=strategy)


def beside(path: str, stage: str) -> list[str]:
    """A stage's files for one output: the path, and the others it writes beside it."""
    stem = path[: -len(Path(path).suffix)]
    return [path] + [stem + end for end in BESIDE.get(stage, ())]


KEY_RECORD = "key.json"  # in each key's folder: what the key is the hash of (Studies.parts)


class Studies:
    """The plain study and its scenarios, with each stage's key, which names its outputs' place in the store.

    `versions` and `software` are the stages' versions and the packages' versions the keys are
    made with: this checkout's and the installed ones, or a published study's (modexp.published)."""

    def __init__(self, configs: dict[str, dict], versions: dict | None = None, software_of=software):
        self.configs = configs
        self.versions = versions or VERSIONS
        self.software_of = software_of
        self._parts: dict = {}
        self._roots: dict = {}  # (key, robot): a study with that robot's stage of that key (any: they compute the same)

    def parts(self, root: str, stage: str, robot: str, strategy: str | None = None) -> dict:
        """What all of a stage's outputs of one robot depend on (per strategy for the runs)."""
        memo = (root, stage, robot, strategy)
        if memo not in self._parts:
            config, spec = self.configs[root], STAGES[stage]
            parts = {"stage": stage, "version": self.versions[stage], "settings": stage_settings(config, stage)}
            if stage in SIMULATING:
                parts["software"] = self.software_of(config)
            if stage in ("model", "scene"):
                parts["robot"] = digest(robot_path(config, robot))
            for up in spec.upstream:
                parts[up] = self.key(root, KIND[strategy] if up == "primitives" else up, robot)
            self._parts[memo] = parts
            self._roots.setdefault((key_of(parts), robot), root)
        return self._parts[memo]

    def key(self, root: str, stage: str, robot: str, strategy: str | None = None) -> str:
        return key_of(self.parts(root, stage, robot, strategy))

    def study_parts(self, root: str, stage: str) -> dict:
        """What a whole-study stage's outputs depend on: Fig. 12's the physical robot's file, Fig.
        13's the keys of its cases' models and primitives (fig13_cases)."""
        from .config import FIG13_TASK

        memo = (root, stage)
        if memo not in self._parts:
            config = self.configs[root]
            parts = {"stage": stage, "version": self.versions[stage], "settings": stage_settings(config, stage),
                     "software": self.software_of(config)}
            if stage == "fig13":
                cases = fig13_cases(config)
                parts["inputs"] = [self.key(root, "model" if case.scene == FIG13_TASK else "scene", case.robot)
                                   for case in cases] + [self.key(root, KIND[case.strategy], case.robot) for case in cases]
            else:
                parts["robot"] = digest(robot_path(config, config["reality"]["robot"]))
            self._parts[memo] = parts
        return self._parts[memo]

    def study_path(self, root: str, stage: str) -> str:
        """Where a whole-study stage's output is stored."""
        return f"{STORE}{key_of(self.study_parts(root, stage))}/" + PATHS[stage].format(root="")

    def parts_of(self, key: str) -> dict | None:
        """The parts of a key this config's studies have computed (None: not one of them)."""
        if not hasattr(self, "_by_key") or len(self._by_key) != len(self._parts):
            self._by_key = {key_of(parts): parts for parts in self._parts.values()}
        return self._by_key.get(key)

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


def key_of(parts: dict) -> str:
    return hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()[:KEY_LENGTH]


def key_in(path: str) -> str | None:
    """The key of a store path (results/store/{key}/...), or None."""
    match = re.search(rf"(?:^|/)store/([0-9a-f]{{{KEY_LENGTH}}})/", path)
    return match.group(1) if match else None


def current(mine: str, target: str) -> bool:
    """Whether a study folder's file shows `target`: a link to it, or absent (then Snakemake
    makes it anyway). A link to another key, a dangling one or a plain file (an edit) is not."""
    import os

    if not os.path.lexists(mine):
        return True
    return os.path.islink(mine) and os.readlink(mine) == os.path.relpath(target, os.path.dirname(mine))


def view(pairs, records: dict | None = None, base: Path = Path(".")) -> None:
    """Show stored files in a study's folder: each (path, stored) as a relative link, so the
    folder can be moved with its store; `records`: each key's parts, written once into its
    folder (KEY_RECORD) so that a later rerun can say what moved; paths relative to `base`."""
    import os

    from .io import write_text

    for mine, target in pairs:
        link, target = Path(base, mine), Path(base, target)
        link.parent.mkdir(parents=True, exist_ok=True)
        temporary = link.with_name(f".{link.name}.link")
        temporary.unlink(missing_ok=True)
        temporary.symlink_to(os.path.relpath(target, link.parent))
        temporary.replace(link)
    for key, parts in (records or {}).items():
        record = Path(base, STORE, key, KEY_RECORD)
        if not record.exists():
            write_text(record, json.dumps(parts, indent=1, sort_keys=True) + "\n")


def read_record(key: str, store: str = STORE) -> dict | None:
    record = Path(store, key, KEY_RECORD)
    return json.loads(record.read_text()) if record.is_file() else None


def moved(old: dict | None, new: dict, old_of=read_record, new_of=read_record) -> list[str]:
    """What differs between the parts of an old key and a new one, by name: a setting
    (`rrt.k_max: 8 -> 9`), the stage's version, a package's version, the robot file, or, followed
    into both keys' parts (`old_of`, `new_of`), an upstream stage's (`predefined: pso.iterations: 2 -> 3`)."""
    if old is None:
        return ["the old key has no record of what made it"]
    changes = []
    for name in sorted(set(old) | set(new)):
        before, after = old.get(name), new.get(name)
        if before == after:
            continue
        if name in ("settings", "software"):
            changes += [f"{path}: {a} -> {b}" for path, a, b in _diff(json.loads(before or "{}"), json.loads(after or "{}"))]
        elif name == "version":
            changes.append(f"version {before} -> {after}")
        elif name == "robot":
            changes.append("the robot file's bytes")
        elif name in UPSTREAM and before and after and old_of(before) is not None and new_of(after) is not None:
            changes += [f"{name}: {change}" for change in moved(old_of(before), new_of(after), old_of, new_of)]
        else:
            changes.append(f"{name}'s key")
    return changes


def _diff(before, after, prefix=""):
    """(dotted path, before, after) for each leaf that differs between two nested mappings."""
    if isinstance(before, dict) and isinstance(after, dict):
        for key in sorted(set(before) | set(after)):
            yield from _diff(before.get(key), after.get(key), f"{prefix}{key}.")
    elif before != after:
        yield prefix[:-1], json.dumps(before), json.dumps(after)


def record_path(path: str, metadata: str = ".snakemake/metadata") -> Path:
    """Where Snakemake 9 keeps an output's record (persistence/file.py: the path in URL-safe
    base64, split into folders where a name would pass the file system's longest)."""
    import base64
    import os

    name = base64.urlsafe_b64encode(path.encode()).decode()
    longest = (os.pathconf(metadata, "PC_NAME_MAX") if Path(metadata).is_dir() else 255) or 255
    parts = [name[i:i + longest - 1] for i in range(0, len(name), longest - 1)]
    return Path(metadata, *["@" + part for part in parts[:-1]], parts[-1])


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
