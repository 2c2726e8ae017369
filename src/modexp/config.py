"""Checks of the study config that a JSON schema cannot express.

The schema (workflow/schemas/config.schema.yaml, applied with snakemake.utils.validate)
handles types, ranges, defaults and unknown keys; this module checks what needs the robots:
that each robot file exists and parses, that ranges are ordered, and that the failure sets
named for the figures exist.
"""

from __future__ import annotations

import copy
import functools
import math
from dataclasses import dataclass
from pathlib import Path

import yaml

from . import failure
from .cpg import PARAMETERS
from .robot import TO_WRITE, Robot, RobotError, load_robot, to_write


SCHEMA = "workflow/schemas/config.schema.yaml"  # relative to the workflow's root
BUILT_IN_ROBOTS = "config/robots"  # relative to the workflow's root


class ConfigError(ValueError):
    """A config value that cannot work; the message names the key."""


def resolve_robot_dirs(config: dict, root) -> None:
    """Turn `robot_dir` into the folders robot_path searches, in order: the user's own
    (relative to the working directory, as --configfile paths are), then the built-in
    robots, so a user's robots add to them and a user's file wins where a name is in both."""
    own = config["robot_dir"]
    own = [] if own is None else [own] if isinstance(own, str) else own
    folders = [Path(folder).absolute() for folder in own]
    for folder in folders:
        if not folder.is_dir() and not any(Path(path).parent == folder for path in TO_WRITE):
            raise ConfigError(f"robot_dir: {folder}: no such folder")
    config["robot_dir"] = list(dict.fromkeys(map(str, folders + [Path(root).absolute() / BUILT_IN_ROBOTS])))


def robot_path(config: dict, name: str) -> Path:
    """The robot's file in the first of the folders of resolve_robot_dirs that holds one."""
    paths = [Path(folder) / f"{name}.yaml" for folder in config["robot_dir"]]
    found = [path for path in paths if path.is_file() or to_write(path) is not None]
    if not found:
        raise RobotError(f"no robot file {name}.yaml in {' or '.join(config['robot_dir'])}")
    return found[0]


def follow_robots(config: dict, overlays: dict) -> None:
    """The gallery (Fig. 7, beside the study robots) follows `robots`: overlays that name their
    own robots and no gallery draw only those, not the paper's gallery of config/config.yaml."""
    if "robots" in overlays and "gallery" not in overlays:
        config["gallery"] = []


KIND = {"r": "predefined", "a": "adapted", "m": "taskbased"}  # the primitives each strategy plans with


def primitives_path(folder, robot: str, strategy: str, broken: str) -> str:
    """Where a study keeps a strategy's primitives, under its primitives `folder`: r, the
    healthy predefined ones; a, those adapted to the failure; m, the task-based ones for it."""
    if strategy == "r":
        return f"{folder}/{robot}/predefined.json"
    return f"{folder}/{robot}/{KIND[strategy]}/{broken}.json"


def study_robots(config: dict) -> list[str]:
    """Every robot the workflow touches: the failure study's and the gallery's (Fig. 7).
    Fig. 8 examples and Fig. 11 rows follow the failure study: those of other robots are
    skipped, so an overlay that names other study robots needs no other change."""
    return list(dict.fromkeys(list(config["robots"]) + list(config["gallery"])))


def study_sets(config: dict, robot: str, m: int | None = None) -> list[str]:
    """The failure sets of a study robot of `m` modules (default: read its robot file): every
    combination per level, or the config's seeded sample."""
    m = len(load_robot(robot_path(config, robot)).modules) if m is None else m
    return failure.failure_sets(m, config["failures"]["levels"], config["failures"]["sample"], config["seed"])


@functools.lru_cache(maxsize=None)
def _schema(path: str) -> dict:
    return yaml.safe_load(Path(path).read_text())


# Keys a study no longer reads, with where their job went.
REMOVED = {"shard": "failure sets per cluster job are Snakemake job groups now: the SLURM profile bundles 10"
                    " (--group-components adapted=N taskbased=N evaluate=N); a local run has a job per set"
                    " (docs/scaling.md)"}


def schema_problem(config: dict, schema_path) -> str | None:
    """The config's first schema violation in one line, naming the key and what is expected
    (Snakemake's own message prints the whole schema), or None."""
    from .schemas import violation

    for key, why in REMOVED.items():
        if key in config:
            return f"{key}: {why}"

    found = violation(config, _schema(str(schema_path)))
    if found is None:
        return None
    key, error = found
    key = key or "top level"
    if error.validator == "additionalProperties":
        allowed = ", ".join(error.schema.get("properties", {}))
        return f"{key}: {error.message}; expected one of: {allowed}"
    return f"{key}: {error.message}"


def check_files(paths) -> dict:
    """Config files as Snakemake would merge them, each checked on its own: a missing file, a
    YAML error (with its line) or a file that is not a mapping is named in one line."""
    config: dict = {}
    for path in map(Path, paths):
        try:
            over = yaml.safe_load(path.read_text())
        except OSError as err:
            raise ConfigError(f"{path}: {err.strerror}") from None
        except yaml.YAMLError as err:
            mark = getattr(err, "problem_mark", None)
            where = f" line {mark.line + 1}, column {mark.column + 1}:" if mark else ""
            raise ConfigError(f"{path}:{where} not valid YAML ({getattr(err, 'problem', None) or err})") from None
        if over is None:
            raise ConfigError(f"{path}: is empty; a config file holds a mapping of sections")
        if not isinstance(over, dict):
            raise ConfigError(f"{path}: a config file holds a mapping of sections, not {type(over).__name__}")
        config = merge(config, over)
    return config


def check(config: dict) -> dict[str, Robot]:
    """Raise ConfigError naming the key of the first problem; return the parsed robots."""
    if config["physics"]["backend"] == "warp":
        from .backends import WARP_MISSING, warp_installed

        if not warp_installed():
            raise ConfigError(WARP_MISSING)
    for key in PARAMETERS:
        lo, hi = config["cpg"][key]
        if lo > hi:
            raise ConfigError(f"cpg.{key}: lower bound {lo} is above upper bound {hi}")
    for axis in ("x", "y"):
        lo, hi = config["scene"]["bounds"][axis]
        if lo >= hi:
            raise ConfigError(f"scene.bounds.{axis}: lower bound {lo} is not below upper bound {hi}")
    robots = {}
    for name in study_robots(config):
        try:
            robots[name] = load_robot(robot_path(config, name))
        except RobotError as err:
            raise ConfigError(f"robot {name!r}: {err}") from None
    try:
        load_robot(robot_path(config, config["reality"]["robot"]))
    except RobotError as err:
        raise ConfigError(f"reality.robot {config['reality']['robot']!r}: {err}") from None
    lo, hi = config["morphology"]["modules"]
    if lo > hi:
        raise ConfigError(f"morphology.modules: the least number of modules {lo} is above the most {hi}")
    rrt = config["rrt"]
    if rrt.get("k_extended") is not None and rrt["k_extended"] < rrt["k_max"]:
        raise ConfigError(f"rrt.k_extended: {rrt['k_extended']} is below rrt.k_max {rrt['k_max']}; runs go on"
                          " past K_max up to it (k_extended: k_max turns the extension off, null: 2 x k_max)")
    sample = config["failures"]["sample"]
    if isinstance(sample, list) and len(sample) != len(config["failures"]["levels"]):
        raise ConfigError(f"failures.sample: {len(sample)} entries for {len(config['failures']['levels'])} levels;"
                          " a list holds one sample size (or null: every set) per entry of failures.levels")
    for name in config["robots"]:
        too_many = [i for i in config["failures"]["levels"] if i >= robots[name].m]
        if too_many:
            raise ConfigError(f"failures.levels: {too_many} broken modules leave no working joint"
                              f" of the {robots[name].m} modules of {name} (at most {robots[name].m - 1})")
    for key, table in (("rrt.examples", config["rrt"]["examples"]), ("figures.fig11", config["figures"]["fig11"])):
        for name, sets in table.items():
            if name not in config["robots"]:
                continue  # follows the failure study (study_robots)
            for text in [sets] if isinstance(sets, str) else sets:
                try:
                    failure.parse(text, robots[name].m)
                except ValueError as err:
                    raise ConfigError(f"{key}.{name}: {err}") from None
    return robots


def merge(base: dict, over: dict) -> dict:
    """`over` laid on `base` key by key, as Snakemake merges a --configfile onto the config."""
    out = copy.deepcopy(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def typed(value, base=None):
    """A --config value as an overlay file would give it: Snakemake reads the leaves of a nested
    --config value as text ('rrt={"k_max": 9}' gives "9"), so each leaf is read as YAML and the
    result laid on `base` (what the config has at that key)."""
    def leaves(v):
        if isinstance(v, dict):
            return {k: leaves(x) for k, x in v.items()}
        if isinstance(v, list):
            return [leaves(x) for x in v]
        if isinstance(v, str):
            try:
                return yaml.safe_load(v)
            except yaml.YAMLError:
                return v
        return v

    value = leaves(value)
    return merge(base, value) if isinstance(base, dict) and isinstance(value, dict) else value


def load(root: Path, *overlays) -> dict:
    """The workflow's config outside Snakemake (tests, scripts): root's config/config.yaml with
    overlays (dicts, or YAML paths relative to the working directory, as Snakemake's
    --configfile takes them) merged, validated and checked."""
    from snakemake.utils import validate

    root = Path(root)
    files = [root / "config/config.yaml"] + [Path(o).absolute() for o in overlays if not isinstance(o, dict)]
    config = check_files(files[:1])
    problem = schema_problem(config, root / SCHEMA)
    if problem:
        raise ConfigError(problem)
    named, user = iter(files[1:]), {}
    for over in overlays:  # checked after each overlay, so the one that breaks the config is named
        source = "--set" if isinstance(over, dict) else next(named)
        over = over if isinstance(over, dict) else check_files([source])
        config, user = merge(config, over), merge(user, over)
        problem = schema_problem(config, root / SCHEMA)
        if problem:
            raise ConfigError(f"{source}: {problem}")
    validate(config, str(root / SCHEMA))  # fills in the schema's defaults
    follow_robots(config, user)
    resolve_robot_dirs(config, root)
    check(config)
    return config


# Fig. 13's cases (modexp.fig13), checked when the workflow is read: here, beside the other
# checks, so that reading it imports no simulation (dm_control's import would configure logging).
FIG13_MODES = ("open_loop", "replanning")
FIG13_SCENE, FIG13_TASK = "scene", "task"


@dataclass(frozen=True)
class Fig13Case:
    """A robot, strategy and failure set planned in the study's scene, or the paper's task."""

    robot: str
    strategy: str
    broken: str
    scene: str = FIG13_SCENE  # FIG13_SCENE: the study's scene, behind its wall; FIG13_TASK: the paper's open floor

    @property
    def name(self) -> str:
        return f"task/{self.robot}" if self.scene == FIG13_TASK else f"{self.robot}/{self.strategy}/{self.broken}"


def fig13_cases(settings: dict) -> list[Fig13Case]:
    """The config's cases, the paper's task last; refuses a mode, a gap size or a strategy that
    the experiment does not know, naming it."""
    fig = settings["fig13"]
    for mode in fig["modes"]:
        if mode not in FIG13_MODES:
            raise ValueError(f"fig13.modes: {mode!r} is not a mode ({', '.join(FIG13_MODES)})")
    for gap in fig["gaps"]:
        if not (isinstance(gap, (int, float)) and math.isfinite(gap) and gap > 0):
            raise ValueError(f"fig13.gaps: {gap!r} is not a size of the gap (a positive number scaling the reality spreads)")
    out = []
    for k, case in enumerate(fig["cases"]):
        if case["strategy"] not in tuple(KIND):
            raise ValueError(f"fig13.cases[{k}].strategy: {case['strategy']!r} is not one of {', '.join(tuple(KIND))}")
        out.append(Fig13Case(case["robot"], case["strategy"], case["broken"]))
    if fig.get("task"):
        out.append(Fig13Case(fig["task"]["robot"], "r", failure.HEALTHY, FIG13_TASK))
    names = [c.name for c in out]
    if len(set(names)) != len(names):
        raise ValueError(f"fig13.cases: {sorted({n for n in names if names.count(n) > 1})} named twice")
    return out


def check_fig13(config: dict) -> list[Fig13Case]:
    """The cases of a study's config, each robot one the study models and each failure set one
    of its robot's; a ConfigError names the key (study.fig13_cases picks those of the study's robots)."""
    try:
        found = fig13_cases(config)
    except ValueError as err:
        raise ConfigError(str(err)) from None
    modelled = study_robots(config)
    for k, case in enumerate(found):
        where = "fig13.task" if case.scene == FIG13_TASK else f"fig13.cases[{k}]"
        if case.robot not in modelled:
            raise ConfigError(f"{where}.robot: {case.robot!r} is not a robot of the study (robots, gallery: "
                              f"{', '.join(modelled)})")
        try:
            m = len(load_robot(robot_path(config, case.robot)).modules)
            failure.parse(case.broken, m)
        except (RobotError, ValueError) as err:
            raise ConfigError(f"{where}: {err}") from None
    return found
