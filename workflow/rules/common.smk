# Config validation and the helpers the rules share.
import json
import sys

from snakemake.utils import validate

from modexp.config import (SCHEMA, ConfigError, check, follow_robots, primitives_path, resolve_robot_dirs, robot_path,
                           schema_problem, study_robots, study_sets)
from modexp.provenance import code_hash

if problem := schema_problem(config, os.path.join(workflow.basedir, SCHEMA)):
    raise WorkflowError(f"config: {problem}")
validate(config, os.path.join(workflow.basedir, SCHEMA))  # fills in the defaults
try:
    # what the --configfile overlays and --config set, merged, beside config/config.yaml
    follow_robots(config, workflow.config_settings.overwrite_config)
    resolve_robot_dirs(config, workflow.basedir)  # the user's robot_dir relative to the working directory
    ROBOTS = check(config)
except ConfigError as err:
    raise WorkflowError(f"config: {err}")

# The rules call the `modexp` command of the environment that runs Snakemake (it has modexp
# installed), on a cluster node too, where each job's Snakemake reads this file again.
shell.prefix(f'set -euo pipefail; export PATH="{os.path.dirname(sys.executable)}:$PATH"; ')
# `snakemake --lint` asks each rule for a conda environment or container, and that lint is kept on purpose.
# The software is the project's virtual environment (pyproject.toml, `make install`); the
# package registries it installs from are all this project's machines reach.
STUDY = config["robots"]
# What the simulating stages read of physics: the backend (the model file carries the rest).
BACKEND = {"physics": ("backend",)}
MODELLED = study_robots(config)


def robot_file(wildcards):
    return str(robot_path(config, wildcards.robot))


def settings(*sections, **parts):
    """The config sections a stage reads, as one JSON string (a rule's params); `parts` picks
    some keys of a section, so a stage reruns only when what it reads changes."""
    chosen = {key: config[key] for key in sections}
    chosen.update({key: {k: config[key][k] for k in keys} for key, keys in parts.items()})
    return json.dumps(chosen, sort_keys=True)


# The figures' example sets are built on demand and stay out of the tables.
SETS = {robot: study_sets(config, robot, ROBOTS[robot].m) for robot in STUDY}
# Fig. 8 examples and Fig. 11 rows follow the failure study (modexp.config.study_robots).
FIG11 = {robot: broken for robot, broken in config["figures"]["fig11"].items() if robot in STUDY}
EXAMPLES = [(robot, broken) for robot, sets in config["rrt"]["examples"].items() if robot in STUDY for broken in sets]


def shard_jobs():
    """(name suffix, log name, robot, failure sets) of each job of a per-set stage: the
    study's sets of each robot in shards of `shard` sets, learned or evaluated in lockstep in
    one job; then the one-set job pattern for any set outside them (a figure's example set, a
    file asked for by hand), which makes every job when the shard size is 1."""
    size = config["shard"]
    jobs = [] if size == 1 else [
        (f"_{robot}_{k // size}", f"shard{k // size}", robot, SETS[robot][k:k + size])
        for robot in STUDY for k in range(0, len(SETS[robot]), size)]
    return jobs + [("", "{broken}", "{robot}", ["{broken}"])]


# A job's robot, strategy and failure sets, read from its output paths
# (results/{kind}/{robot}/[{strategy}/]{broken}.{ext}): params derived from the output do not
# trigger reruns, so a new shard size reruns nothing whose outputs exist.
def job_robot(wildcards, output):
    return output[0].split("/")[2]


def job_strategy(wildcards, output):
    return output[0].split("/")[3]


def shard_sets(wildcards, output):
    return " ".join(os.path.splitext(os.path.basename(f))[0] for f in output)


def per_set(pattern, strategies=("r", "a", "m")):
    """`pattern` expanded over every study robot, its failure sets and the strategies."""
    return [pattern.format(robot=r, broken=b, strategy=s) for r in STUDY for b in SETS[r] for s in strategies]


def primitives_file(robot, strategy, broken):
    return primitives_path("results/primitives", robot, strategy, broken)


def strategy_primitives(wildcards):
    return primitives_file(wildcards.robot, wildcards.strategy, wildcards.broken)


def caption(name):
    return os.path.join(workflow.basedir, "workflow/report", f"{name}.rst")


def fig11_inputs(wildcards):
    files = []
    for robot, broken in FIG11.items():
        files += [f"results/primitives/{robot}/predefined.json",
                  f"results/primitives/{robot}/executed/r/{broken}.json",
                  f"results/primitives/{robot}/adapted/{broken}.json",
                  f"results/primitives/{robot}/taskbased/{broken}.json"]
    return files


def convergence_inputs(wildcards):
    """Per study robot: the healthy robot's predefined and task-based learning, then the first
    `figures.convergence` failing sets' adapted and task-based learning."""
    files = []
    for robot in STUDY:
        failing = [b for b in SETS[robot] if b != "none"][: config["figures"]["convergence"]]
        files += [f"results/primitives/{robot}/predefined.json", f"results/primitives/{robot}/taskbased/none.json"]
        for broken in failing:
            files += [f"results/primitives/{robot}/adapted/{broken}.json",
                      f"results/primitives/{robot}/taskbased/{broken}.json"]
    return files
