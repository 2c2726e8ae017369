# Config validation and the helpers the rules share.
import json
import sys

from snakemake.utils import validate

from modexp import failure
from modexp.config import SCHEMA, ConfigError, check, robot_path, study_robots
from modexp.provenance import code_hash

validate(config, os.path.join(workflow.basedir, SCHEMA))
if not os.path.isabs(config["robot_dir"]):
    config["robot_dir"] = os.path.join(workflow.basedir, config["robot_dir"])
try:
    ROBOTS = check(config)
except ConfigError as err:
    raise WorkflowError(f"config: {err}")

PY = sys.executable  # the interpreter that runs Snakemake has modexp installed
STUDY = config["robots"]
MODELLED = study_robots(config)


def robot_file(wildcards):
    return str(robot_path(config, wildcards.robot))


def settings(*sections, **parts):
    """The config sections a stage reads, as one JSON string (a rule's params); `parts` picks
    some keys of a section, so a stage reruns only when what it reads changes."""
    chosen = {key: config[key] for key in sections}
    chosen.update({key: {k: config[key][k] for k in keys} for key, keys in parts.items()})
    return json.dumps(chosen, sort_keys=True)


wildcard_constraints:
    robot="[a-z0-9_]+",
    broken="none|[0-9]+(-[0-9]+)*",


def study_sets(robot):
    """The failure sets of a study robot: every combination per level, or the config's seeded
    sample. The figures' example sets are built on demand and stay out of the tables."""
    m = ROBOTS[robot].m
    return failure.failure_sets(m, config["failures"]["levels"], config["failures"]["sample"], config["seed"])


SETS = {robot: study_sets(robot) for robot in STUDY}


def per_set(pattern, strategies=("r", "a", "m")):
    """`pattern` expanded over every study robot, its failure sets and the strategies."""
    return [pattern.format(robot=r, broken=b, strategy=s) for r in STUDY for b in SETS[r] for s in strategies]
