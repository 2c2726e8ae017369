"""Command line of the study's stages; the Snakemake rules call these.

Every stage takes the config sections it needs as one JSON string (--settings), which is
what Snakemake passes as the rule's params, so changing a stage's parameters reruns only
that stage and what follows it.
"""

from __future__ import annotations

import argparse
import json
import sys

from .robot import RobotError, load_robot


def _settings(text: str) -> dict:
    try:
        value = json.loads(text)
    except json.JSONDecodeError as err:
        raise SystemExit(f"modexp: --settings is not valid JSON ({err})")
    if not isinstance(value, dict):
        raise SystemExit("modexp: --settings must be a JSON object")
    return value


def cmd_model(args) -> None:
    from . import schematic
    from .io import atomic_path, write_text
    from .model import compile_model, model_xml

    robot = load_robot(args.robot)
    xml = model_xml(robot, _settings(args.settings))
    compile_model(xml)  # refuse to write a model MuJoCo cannot load
    write_text(args.xml, xml)
    with atomic_path(args.schematic) as tmp:
        schematic.save(robot, tmp)


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="modexp", description=__doc__.splitlines()[0])
    sub = top.add_subparsers(dest="command", required=True)
    p = sub.add_parser("model", help="robot file -> MJCF in the scene, and its schematic")
    p.add_argument("--robot", required=True, help="robot YAML file")
    p.add_argument("--settings", required=True, help="JSON: module, servo, physics, scene sections")
    p.add_argument("--xml", required=True, help="output MJCF path")
    p.add_argument("--schematic", required=True, help="output PNG path")
    p.set_defaults(func=cmd_model)
    return top


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    try:
        args.func(args)
    except (RobotError, ValueError, KeyError) as err:
        print(f"modexp {args.command}: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
