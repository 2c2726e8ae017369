"""The configuration reference (docs/configuration.md), generated from the config schema.

The schema's descriptions are the one source of what each key means, so the reference cannot
drift from what the workflow accepts: tests/test_reference.py fails when a key has no
description or when the committed reference differs from a fresh one.

    python -m modexp.reference            # writes docs/configuration.md of the working directory
    python -m modexp.reference --check    # exits 1 when it is stale
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import yaml

from .config import SCHEMA

REFERENCE = "docs/configuration.md"  # relative to the workflow's root
PATTERNS = {"^[a-z0-9_]+$": "a-z, 0-9, _", "^[A-Za-z0-9_-]+$": "letters, digits, _, -"}  # in words
BOUNDS = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
HEADER = """# Configuration reference

Generated from `workflow/schemas/config.schema.yaml` by `python -m modexp.reference`
(`make docs`); edit the schema's descriptions, not this file. `config/config.yaml` is the
paper's study and gives each value's reason beside it; overlays (`--configfile`) change
some keys and keep the rest. The schema checks every value before any job runs: a wrong type,
a value out of range or an unknown key stops the run with a message that names the key; so
does a robot file that does not parse (robot files: [robots.md](robots.md); checking
overlays: [running.md](running.md)). The default is what a run gets without overlays:
`config/config.yaml`'s value, else the schema's. Lengths in the scene, the costs and the
planner are in module sizes.

"""


def keys(schema: dict, prefix: str = ""):
    """(dotted key, its schema) for every key, sections before their keys; the keys of a list's
    items as `key[].item`."""
    for name, node in schema.get("properties", {}).items():
        key = f"{prefix}{name}"
        yield key, node
        yield from keys(node, f"{key}.")
        if "properties" in node.get("items", {}):
            yield from keys(node["items"], f"{key}[].")


def missing_descriptions(schema: dict) -> list[str]:
    return [key for key, node in keys(schema) if not str(node.get("description", "")).strip()]


def _resolve(node: dict, schema: dict) -> dict:
    if "$ref" not in node:
        return node
    target = schema
    for part in node["$ref"].lstrip("#/").split("/"):
        target = target[part]
    return {**_resolve(target, schema), **{k: v for k, v in node.items() if k != "$ref"}}


def type_of(node: dict, schema: dict) -> str:
    """A schema node's type in words: alternatives, enums, lists, maps and bounds."""
    node = _resolve(node, schema)
    if "oneOf" in node:
        return "; or ".join(type_of(option, schema) for option in node["oneOf"])
    if "enum" in node:
        return " \\| ".join(f"`{value}`" for value in node["enum"])
    types = node.get("type", "any")
    types = [types] if isinstance(types, str) else types
    words = []
    for kind in types:
        if kind == "array":
            item = type_of(node["items"], schema) if "items" in node else "any"
            count = node.get("minItems")
            words.append(f"{count} x {item}" if count is not None and count == node.get("maxItems")
                         else f"list of {item}")
        elif kind == "object" and "properties" in node:
            words.append("mapping")
        elif kind == "object" and isinstance(node.get("additionalProperties"), dict):
            keys = node.get("propertyNames", {}).get("title", "robot")
            words.append(f"map of {keys} name to {type_of(node['additionalProperties'], schema)}")
        elif kind == "string" and "pattern" in node:
            words.append(f"name ({PATTERNS.get(node['pattern'], node['pattern'])})")
        else:
            words.append(kind)
    bounds = [f"{sign} {node[word]}" for word, sign in BOUNDS.items() if word in node]
    bounds += [f"multiple of {node['multipleOf']}"] if "multipleOf" in node else []
    text = " or ".join(words)
    return f"{text} ({', '.join(bounds)})" if bounds else text


def default_of(key: str, node: dict, config: dict) -> str:
    """config/config.yaml's value (with the schema's defaults); a list item's key: the schema's."""
    if "properties" in node:
        return ""
    if "[]" in key:
        return f"`{json.dumps(node['default'])}`" if "default" in node else "required"
    for part in key.split("."):
        config = config[part]
    return f"`{json.dumps(config)}`"


def markdown(root) -> str:
    """The reference of the schema of the workflow in `root`, with config/config.yaml's values."""
    from snakemake.utils import validate

    root = Path(root)
    schema = yaml.safe_load((root / SCHEMA).read_text())
    missing = missing_descriptions(schema)
    if missing:
        raise ValueError(f"{root / SCHEMA}: no description for {', '.join(missing)}")
    config = yaml.safe_load((root / "config/config.yaml").read_text())
    validate(config, str(root / SCHEMA))  # fills in the schema's defaults
    rows = ["| key | type | default | description |", "| --- | --- | --- | --- |"]
    for key, node in keys(schema):
        description = " ".join(node["description"].split()).replace("|", "\\|")
        rows.append(f"| `{key}` | {type_of(node, schema)} | {default_of(key, node, config)} | {description} |")
    return HEADER + "\n".join(rows) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description="write the configuration reference from the schema")
    p.add_argument("--check", action="store_true", help=f"exit 1 when {REFERENCE} differs from a fresh one")
    p.add_argument("--root", default=".", help="the workflow's root (default: the working directory)")
    args = p.parse_args(argv)
    path = Path(args.root) / REFERENCE
    try:
        text = markdown(args.root)
    except (OSError, ValueError) as err:
        sys.exit(f"modexp.reference: {err}")
    if args.check:
        if not path.is_file() or path.read_text() != text:
            sys.exit(f"{path} is stale: run python -m modexp.reference")
        return 0
    path.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
