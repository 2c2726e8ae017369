# Config validation and the helpers the rules share.
import json
import sys

from snakemake.utils import validate

from modexp import failure
from modexp.config import ConfigError, check, study_robots

validate(config, os.path.join(workflow.basedir, "workflow/schemas/config.schema.yaml"))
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
    return os.path.join(config["robot_dir"], f"{wildcards.robot}.yaml")


def settings(*sections):
    """The config sections a stage reads, as one JSON string (a rule's params)."""
    return json.dumps({key: config[key] for key in sections}, sort_keys=True)


wildcard_constraints:
    robot="[a-z0-9_]+",
    broken="none|[0-9]+(-[0-9]+)*",


def study_sets(robot):
    """The failure sets evaluated for a study robot: every combination per level (or the
    config's seeded sample), plus the sets the figures need as examples."""
    m = ROBOTS[robot].m
    sets = failure.failure_sets(m, config["failures"]["levels"], config["failures"]["sample"], config["seed"])
    extra = list(config["rrt"]["examples"].get(robot, []))
    if robot in config["figures"]["fig11"]:
        extra.append(config["figures"]["fig11"][robot])
    return sets + [s for s in dict.fromkeys(extra) if s not in sets]


SETS = {robot: study_sets(robot) for robot in STUDY}


def per_set(pattern, strategies=("r", "a", "m")):
    """`pattern` expanded over every study robot, its failure sets and the strategies."""
    return [pattern.format(robot=r, broken=b, strategy=s) for r in STUDY for b in SETS[r] for s in strategies]
