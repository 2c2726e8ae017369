# Config validation, the studies (the plain one, its scenarios, the morphology study) and the rules' helpers.
import functools
import json
import sys

from snakemake.utils import validate

from modexp.config import (SCHEMA, ConfigError, check, follow_robots, resolve_robot_dirs, robot_path, schema_problem,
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
                             study.MORPHOLOGY: study.morphology_config(config, workflow.basedir, GIVEN, GENERATED)},
                            {stage.command: code_hash(stage.command, package=PACKAGE) for stage in study.STAGES.values()})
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
STUDY = config["robots"]
MODELLED = study_robots(config)
SOFTWARE = study.software(config)
ROOT = "results/|results/comparisons/[A-Za-z0-9_-]+/[A-Za-z0-9_-]+/|results/morphology/"


def root_of(wildcards):
    """The study a job runs for: its root (results/, a scenario's), or for a stored stage
    (results/store/{key}/) any study with that key: they compute the same."""
    key = wildcards.get("key")
    return STUDIES.root_of(key, wildcards.robot) if key else wildcards.get("root", study.PLAIN)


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


def stage_code(stage):
    return STUDIES.code[study.STAGES[stage].command]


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


# A run with an executor or a profile named (a cluster: profiles/slurm) asks for each job's
# resources; a local run ignores the runtime and has no retries. The executor is not known yet
# when the workflow is read, so the command line tells.
CLUSTER = bool(os.environ.get("SNAKEMAKE_PROFILE")) or any(
    arg in ("-e", "--executor", "--profile", "--workflow-profile")
    or arg.startswith(("--executor=", "--profile=", "--workflow-profile=")) for arg in sys.argv)


def grouped(stage):
    """A heavy stage's job group on a cluster, where profiles/slurm bundles sets into one SLURM
    job (group-components); none locally, where every job is one set anyway and Snakemake's
    group jobs only cost the dry run (a group job around each of 3,000 jobs)."""
    return stage if CLUSTER else None


def heavy(stage):
    """A heavy job's resources: on a cluster functions of the job (the set's runtime, more on a
    retry), locally plain numbers, which Snakemake evaluates at no cost (3,000 jobs)."""
    if not CLUSTER:
        return {"mem_mb": study.memory(1), **GPU}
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
    files = [STUDIES.path(root, stage, robot, broken, strategy)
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
        files += [STUDIES.path(wildcards.root, "predefined", robot),
                  STUDIES.path(wildcards.root, "execute", robot, broken, "r"),
                  STUDIES.path(wildcards.root, "adapted", robot, broken),
                  STUDIES.path(wildcards.root, "taskbased", robot, broken)]
    return files


def convergence_inputs(wildcards):
    """Per study robot: the healthy robot's predefined and task-based learning, then the first
    `figures.convergence` failing sets' adapted and task-based learning."""
    root, files = wildcards.root, []
    for robot, sets in sets_of(root).items():
        failing = [b for b in sets if b != "none"][: STUDIES.configs[root]["figures"]["convergence"]]
        files += [STUDIES.path(root, "predefined", robot), STUDIES.path(root, "taskbased", robot)]
        for broken in failing:
            files += [STUDIES.path(root, "adapted", robot, broken), STUDIES.path(root, "taskbased", robot, broken)]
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
    return [details_of(STUDIES.path(wildcards.root, "evaluate", robot, "none", strategy))
            for robot in of(wildcards)["robots"] for strategy in strategies(wildcards.root)]


# A study's folder shows its stored stage outputs where docs/outputs.md says they are, as links
# into the store, one table a stage naming them ({root}stored/{stage}.csv, rule `view`).
VIEWED = ("model", "scene", "predefined", "adapted", "taskbased", "evaluate", "execute")
BESIDE = {"model": ".png", "evaluate": ".json"}  # a second file each of these stages writes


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
    shown_sets = [(robot, broken) for robot in sets for broken in sets[robot]] + (examples(root) if drawn else [])
    if stage in ("adapted", "taskbased"):
        rows = list(fig11_rows(root).items()) if drawn else []
        wanted = {"adapted": "a", "taskbased": "m"}[stage] in chosen
        return list(dict.fromkeys((robot, broken, None) for robot, broken in shown_sets + rows if wanted))
    if stage == "evaluate":
        return list(dict.fromkeys((robot, broken, s) for robot, broken in shown_sets for s in chosen))
    return [(robot, broken, "r") for robot, broken in fig11_rows(root).items() if drawn]


def shown(root, stage, where=None):
    """(the file in the study's folder, where it is stored) for each output of a stage;
    `where`: another place to take it from (Studies.legacy_path, for `migrate`)."""
    where = where or STUDIES.path
    pairs = []
    for robot, broken, strategy in outputs_of(root, stage):
        mine = study.PATHS[stage].format(root=root, robot=robot, broken=broken, strategy=strategy)
        other = where(root, stage, robot, broken, strategy)
        pairs.append((mine, other))
        if stage in BESIDE:
            pairs.append(tuple(os.path.splitext(p)[0] + BESIDE[stage] for p in (mine, other)))
    return list(dict.fromkeys(pairs))


def legacy_params(root, stage):
    """What a stage's job of the layout before the store recorded as its params, for this config."""
    config_ = STUDIES.configs[root]
    params = [study.stage_settings(config_, stage), stage_code(stage)]
    return params + ([study.software(config_, study.LEGACY_SOFTWARE)] if stage in study.SIMULATING else [])


def views(root, stages=VIEWED):
    return [f"{root}stored/{stage}.csv" for stage in stages]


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
