# Config validation, the studies (the plain one, its scenarios, the morphology study) and the rules' helpers.
import functools
import json
import sys
import time
from pathlib import Path

from snakemake.logging import logger

from snakemake.utils import validate

from modexp.config import (KIND, SCHEMA, ConfigError, check, follow_robots, resolve_robot_dirs, robot_path, schema_problem,
                           study_robots, study_sets, typed)
from modexp.provenance import code_hash
from modexp import morphology, study
from modexp.io import write_text
from modexp.robot import TO_WRITE

PACKAGE = os.path.join(workflow.basedir, "src", "modexp")  # the checkout's package: what the rules run and hash
# --config reads nested values as text ('rrt={"k_max": 9}' gives "9"): each is read as YAML,
# as the same value in an overlay file would be
for key, value in workflow.config_settings.config.items():
    if isinstance(value, (dict, list)):
        config[key] = typed(value, config.get(key))
if problem := schema_problem(config, os.path.join(workflow.basedir, SCHEMA)):
    raise WorkflowError(f"config: {problem}")
validate(config, os.path.join(workflow.basedir, SCHEMA))  # fills in the defaults
GIVEN = workflow.config_settings.overwrite_config  # what the --configfile overlays and --config set, merged
try:
    follow_robots(config, GIVEN)
    resolve_robot_dirs(config, workflow.basedir)  # the user's robot_dir relative to the working directory
    ROBOTS = check(config)
    # The morphology study's robot files: generated here, in memory (robot.TO_WRITE), so that
    # every study's stage keys can read their bytes; rule morphology_robot writes a file when a
    # job reads it, so reading the workflow writes no file.
    GENERATED = morphology.planned(config["morphology"])
    COMPARISON = study.comparison_name(config, workflow.overwrite_configfiles)
    STUDIES = study.Studies({**study.scenario_configs(config, workflow.basedir, GIVEN, COMPARISON),
                             study.MORPHOLOGY: study.morphology_config(config, workflow.basedir, GIVEN, GENERATED)})
except ConfigError as err:
    raise WorkflowError(f"config: {err}")

# The rules call the `modexp` command of the environment that runs Snakemake (it has modexp
# installed), on a cluster node too, where each job's Snakemake reads this file again; the
# checkout's src/ comes first on PYTHONPATH, so the code that runs is the code hashed.
shell.prefix(f'set -euo pipefail; export PATH="{os.path.dirname(sys.executable)}:$PATH"'
             f' PYTHONPATH="{os.path.dirname(PACKAGE)}${{{{PYTHONPATH:+:$PYTHONPATH}}}}"; ')
# `snakemake --lint` asks each rule for a conda environment or container, and that lint is kept on purpose.
# The software is the project's virtual environment (pyproject.toml and constraints.txt, `make
# install`); the versions a simulating stage depends on are its `software` param (study.software).
SOFTWARE = study.software(config)
ROOT = "results/|results/comparisons/[A-Za-z0-9_-]+/[A-Za-z0-9_-]+/|results/morphology/"


def root_of(wildcards):
    """The study a job runs for: its root (results/, a scenario's), or for a stored stage
    (results/store/{key}/) any study with that key: they compute the same; a whole-study stage's
    (Figs 12, 13) the plain study's."""
    key, robot = wildcards.get("key"), wildcards.get("robot")
    return STUDIES.root_of(key, robot) if key and robot else wildcards.get("root", study.PLAIN)


def of(wildcards):
    """The config of the study whose output a job makes."""
    return STUDIES.configs[root_of(wildcards)]


# A robot file is read by its bytes, not its path: a rule takes its digest as a param (a
# changed file reruns what reads it) and its path as a param of the output (Snakemake does not
# compare those), so a study or checkout copied or moved elsewhere reruns nothing.
def robot_paths(robots):
    return lambda wildcards: [robot_path(of(wildcards), robot) for robot in robots(wildcards)]


def robot_files(robots):
    """Params for reading the robot files of `robots(wildcards)`, their digests and paths."""
    paths = robot_paths(robots)
    return {"robots": lambda wildcards: [study.digest(path) for path in paths(wildcards)],
            "robot_files": lambda wildcards, output: " ".join(map(str, paths(wildcards)))}


def robot_inputs(robots):
    """An input function: those of the robot files that a rule writes (the generated robots).
    Ancient: a file rewritten with the same bytes reruns nothing; new bytes change the digest
    in the params (robot_files), which does."""
    paths = robot_paths(robots)
    return lambda wildcards: [ancient(os.path.relpath(path)) for path in paths(wildcards)
                              if str(path.absolute()) in TO_WRITE]


ROBOT_FILE = robot_files(lambda wildcards: [wildcards.robot])
ROBOT_INPUT = robot_inputs(lambda wildcards: [wildcards.robot])


def stage_settings(stage):
    return lambda wildcards: settings_of(root_of(wildcards), stage)


@functools.cache
def settings_of(root, stage):
    """A study's settings of a stage (one JSON string: a rule's params), made once, not per job."""
    return study.stage_settings(STUDIES.configs[root], stage)


def stage_version(stage):
    return study.VERSIONS[stage]


def held(**stages):
    """An input function (to unpack): where the job's study finds each named stage's output
    (study.Studies.path), e.g. held(model="scene", primitives="primitives"); one function a
    job, as Snakemake's call of each is dear over 3,000 jobs."""
    def find(wildcards):
        root = root_of(wildcards)
        robot, broken, strategy = wildcards.robot, wildcards.get("broken", "none"), wildcards.get("strategy")
        return {name: STUDIES.path(root, stage, robot, broken, strategy) for name, stage in stages.items()}
    return find


def settings(*sections, **parts):
    """The plain study's config sections a stage reads, as one JSON string (a rule's params)."""
    return study.settings(config, sections, parts)


# Resources of a heavy job (study.runtime, study.memory): a retry asks for more; with the Warp
# backend a job also asks for a GPU (docs/scaling.md says how to override them).
def runtime(stage):
    return lambda wildcards, threads, attempt: minutes(stage, root_of(wildcards), wildcards.robot, threads, attempt)


@functools.cache
def minutes(stage, root, robot, threads, attempt):
    """One value per stage, study and robot: Snakemake asks for a job's resources many times."""
    return study.runtime(stage, STUDIES.configs[root], robots_of(root)[robot].m, threads, attempt)


def memory(wildcards, attempt):
    return study.memory(attempt)


GPU = {"gpu": 1} if config["physics"]["backend"] == "warp" else {}


def heavy(stage):
    """A heavy job's resources: the set's runtime (a cluster's time limit; a local run ignores
    it) and memory, each more on a retry. A cluster bundles sets into job groups by its profile
    (profiles/slurm: `groups`, `group-components`), not by the rules."""
    return {"runtime": runtime(stage), "mem_mb": memory, **GPU}


@functools.cache
def robots_of(root):
    """A study's parsed robots (checked once; the plain study's when the config was)."""
    return ROBOTS if root == study.PLAIN else check(STUDIES.configs[root])


@functools.cache
def sets_of(root):
    """Each study robot's failure sets (the figures' example sets are built on demand and stay out of the tables)."""
    config_ = STUDIES.configs[root]
    return {robot: study_sets(config_, robot, robots_of(root)[robot].m) for robot in config_["robots"]}


# Fig. 8 examples and Fig. 11 rows follow the failure study (modexp.config.study_robots).
def fig11_rows(root):
    config_ = STUDIES.configs[root]
    return {robot: broken for robot, broken in config_["figures"]["fig11"].items() if robot in config_["robots"]}


def examples(root):
    config_ = STUDIES.configs[root]
    return [(robot, broken) for robot, sets in config_["rrt"]["examples"].items() if robot in config_["robots"]
            for broken in sets]


FIG11 = fig11_rows(study.PLAIN)
EXAMPLES = examples(study.PLAIN)


def strategies(root):
    return STUDIES.configs[root]["strategies"]


def all_strategies(root):
    """Figs 8 and 11 and the learning curves compare r, a and m: drawn only when all three run."""
    return set(strategies(root)) == {"r", "a", "m"}


def per_set(root, stage, chosen=None, details=False):
    """Where `root`'s study finds a stage's output of every robot, failure set and strategy (the
    study's strategies, or those `chosen` of them)."""
    chosen = [s for s in strategies(root) if chosen is None or s in chosen]
    files = [study.shown(root, stage, robot, broken, strategy)
             for robot, sets in sets_of(root).items() for broken in sets for strategy in chosen]
    return list(dict.fromkeys(details_of(f) if details else f for f in files))


def details_of(trials):
    """The plans' JSON beside a trials CSV (the evaluate stage writes both)."""
    return os.path.splitext(trials)[0] + ".json"


def caption(name):
    return os.path.join(workflow.basedir, "workflow/report", f"{name}.rst")


def fig11_inputs(wildcards):
    files = []
    for robot, broken in fig11_rows(wildcards.root).items():
        files += [study.shown(wildcards.root, "predefined", robot),
                  study.shown(wildcards.root, "execute", robot, broken, "r"),
                  study.shown(wildcards.root, "adapted", robot, broken),
                  study.shown(wildcards.root, "taskbased", robot, broken)]
    return files


def convergence_inputs(wildcards):
    """Per study robot: the healthy robot's predefined and task-based learning, then the first
    `figures.convergence` failing sets' adapted and task-based learning."""
    root, files = wildcards.root, []
    for robot, sets in sets_of(root).items():
        failing = [b for b in sets if b != "none"][: STUDIES.configs[root]["figures"]["convergence"]]
        files += [study.shown(root, "predefined", robot), study.shown(root, "taskbased", robot)]
        for broken in failing:
            files += [study.shown(root, "adapted", robot, broken), study.shown(root, "taskbased", robot, broken)]
    return files


def study_figures(root):
    """A study's figures (Figs 7-11, the budget's, the survival curves, hull against s-ratio and
    the learning curves; Fig. 12 is the plain study's)."""
    compared = all_strategies(root)
    return ([f"{root}figures/{name}.png" for name in ("fig07", "fig09", "fig10", "fig10_budget", "survival", "hull")]
            + ([f"{root}figures/convergence.png"] if compared else [])
            + [f"{root}figures/fig08_{robot}_{broken}.png" for robot, broken in examples(root) if compared]
            + ([f"{root}figures/fig11.png"] if fig11_rows(root) and compared else []))


def healthy_details(wildcards):
    """The evaluation's JSONs of the morphology study's healthy robots, per robot and strategy."""
    return [details_of(study.shown(wildcards.root, "evaluate", robot, "none", strategy))
            for robot in of(wildcards)["robots"] for strategy in strategies(wildcards.root)]


# A study's folder shows its stored stage outputs where docs/outputs.md says they are, as links
# into the store, each made by a rule view_{stage} of its own (model.smk), so that every such path
# is a target and is never stale (docs/store.md).
VIEWED = ("model", "scene", "predefined", "adapted", "taskbased", "evaluate", "execute")


def outputs_of(root, stage):
    """A stage's outputs in a study, as (robot, failure set, strategy): the failure study's sets,
    and where Figs 8 and 11 are drawn their example sets and rows."""
    config_, sets, chosen = STUDIES.configs[root], sets_of(root), strategies(root)
    if stage == "model":
        return [(robot, "none", None) for robot in study_robots(config_)]
    if stage == "scene":
        return [(robot, "none", None) for robot in config_["robots"]]
    if stage == "predefined":  # what r plans with and a adapts: a study of m alone learns none
        return [(robot, "none", None) for robot in config_["robots"] if {"r", "a"} & set(chosen)]
    drawn = all_strategies(root)
    sets_shown = [(robot, broken) for robot in sets for broken in sets[robot]] + (examples(root) if drawn else [])
    if stage in ("adapted", "taskbased"):
        rows = list(fig11_rows(root).items()) if drawn else []
        wanted = {"adapted": "a", "taskbased": "m"}[stage] in chosen
        return list(dict.fromkeys((robot, broken, None) for robot, broken in sets_shown + rows if wanted))
    if stage == "evaluate":
        return list(dict.fromkeys((robot, broken, s) for robot, broken in sets_shown for s in chosen))
    return [(robot, broken, "r") for robot, broken in fig11_rows(root).items() if drawn]


def views(root, stages=VIEWED):
    """The files a study's folder shows of its stored stages (both files of a model or a trials file)."""
    return [path for stage in stages for robot, broken, strategy in outputs_of(root, stage)
            for path in study.beside(study.shown(root, stage, robot, broken, strategy), stage)]


# A view that shows another key than the study computes (a link to another key, an edited file)
# reads a marker written when the workflow is read, newer than the view: so it reruns with or
# without Snakemake's records. Not a missing input: Snakemake does not remake a missing input
# whose reader's outputs exist unless its records say the inputs changed. The view job deletes it.
STALE = "results/.stale/"
EXPLAINED = set()


def view_pairs(stage, wildcards):
    """(the file in the study's folder, where the study stores it) for a view job's files."""
    if stage in study.STUDY_STAGES:
        return list(zip(study.beside(study.shown(study.PLAIN, stage, ""), stage),
                        study.beside(STUDIES.study_path(study.PLAIN, stage), stage)))
    root, robot, broken, strategy = wildcards.root, wildcards.robot, wildcards.get("broken", "none"), wildcards.get("strategy")
    if root not in STUDIES.configs:
        raise WorkflowError(f"{root}: not a folder of this config's studies (results/, its scenarios', results/morphology/)")
    mine = study.beside(study.shown(root, stage, robot, broken, strategy), stage)
    return list(zip(mine, study.beside(STUDIES.path(root, stage, robot, broken, strategy), stage)))


def view_inputs(stage):
    """A view job's inputs: the stored files; and, where a file shows something else than what the
    study computes (a link to another key, an edited file), a marker that makes it rerun, with
    one line saying what moved."""
    def inputs(wildcards):
        pairs = view_pairs(stage, wildcards)
        files = [target for _, target in pairs]
        stale = [mine for mine, target in pairs if not study.current(mine, target)]
        if stale:
            explain(stage, stale[0], pairs[0][1])
            for mine in stale:  # new bytes each time: Snakemake skips a newer input of a checksum it recorded
                marker = Path(STALE + mine)
                marker.parent.mkdir(parents=True, exist_ok=True)
                marker.write_text(f"{mine} does not show {pairs[0][1]} ({time.time_ns()})\n")
                files.append(str(marker))
        return files
    return inputs


def explain(stage, mine, target):
    """Say once per old and new key why a study's files of a stage no longer show what it computes."""
    old = study.key_in(os.readlink(mine)) if os.path.islink(mine) else None
    new = study.key_in(target)
    if (old, new) in EXPLAINED:
        return
    EXPLAINED.add((old, new))
    where = os.path.dirname(mine) + "/"
    if old is None:
        why = "an edited file, not a link into the store"
    else:
        why = "; ".join(study.moved(study.read_record(old), STUDIES.parts_of(new) or {}, new_of=STUDIES.parts_of)) \
            or "the same parts"
        why = f"key {old} -> {new}: {why}"
    logger.info(f"{stage} in {where}: {why}")


def view_log(path):
    """A view's log: where its files came from, under the study's logs/view/."""
    root = "{root}" if path.startswith("{root}") else study.PLAIN
    return f"{root}logs/view/{path[len(root):]}.log"


def make_view(stage, wildcards, inputs, log):
    """A view job: link the study's files to the store, record the keys, delete its markers."""
    pairs = view_pairs(stage, wildcards)
    study.view(pairs, key_records(pairs))
    write_text(log, "".join(f"{mine} -> {target}\n" for mine, target in pairs))
    for marker in inputs:
        if marker.startswith(STALE):
            os.remove(marker)


def key_records(pairs):
    """Each stored file's key with its parts, for its folder's record (study.KEY_RECORD)."""
    keys = {study.key_in(target) for _, target in pairs}
    return {key: STUDIES.parts_of(key) for key in keys if STUDIES.parts_of(key) is not None}


# The report: each study's entries under a subcategory of their own, labelled with the study
# and the file, so the scenarios' figures of one name stay apart.
def study_label(wildcards):
    root = wildcards.root
    return "the study" if root == study.PLAIN else root[len("results/"):-1]


def study_report(path, caption_name, category):
    """A study's file in the report, under its study's subcategory, labelled with the study and the file."""
    name = os.path.basename(path)
    return report(path, caption=caption(caption_name), category=category, subcategory=study_label,
                  labels=lambda wildcards: {"study": study_label(wildcards), "file": name.format(**dict(wildcards.items()))})
