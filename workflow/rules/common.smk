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
