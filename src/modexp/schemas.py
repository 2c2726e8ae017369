"""Schemas of the intermediate JSON files, so a stage that reads a truncated, emptied or
foreign file says which file and what is wrong instead of failing deep inside (io.read_json)."""

NUMBER = {"type": "number"}
MAYBE_NUMBER = {"type": ["number", "null"]}  # non-finite values are written as null
POINTS = {"type": "array", "items": {"type": "array", "items": NUMBER, "minItems": 2, "maxItems": 2}}

PRIMITIVE = {
    "type": "object",
    "required": ["name", "params", "cost", "feasible", "reason", "end_pose", "displacement", "trajectory"],
    "properties": {
        "name": {"type": "string"},
        "params": {"type": "array", "minItems": 1,
                   "items": {"type": "array", "items": NUMBER, "minItems": 4, "maxItems": 4}},
        "cost": MAYBE_NUMBER,
        "feasible": {"type": "boolean"},
        "reason": {"type": "string"},
        "end_pose": {"type": "object", "required": ["x", "y", "z", "yaw"],
                     "properties": {k: MAYBE_NUMBER for k in ("x", "y", "z", "yaw")}},
        "displacement": MAYBE_NUMBER,
        "trajectory": POINTS,
    },
}
PRIMITIVE_LIST = {"type": "array", "minItems": 1, "items": PRIMITIVE}

SCHEMAS = {
    # a learning stage's output: predefined.json, adapted/{broken}.json, taskbased/{broken}.json
    "primitives": {
        "type": "object",
        "required": ["kind", "failure", "robot", "primitives", "history", "simulations"],
        "properties": {
            "kind": {"enum": ["predefined", "adapted", "taskbased"]},
            "failure": {"type": "string"},
            "robot": {"type": "string"},
            "primitives": PRIMITIVE_LIST,
            "history": {"type": "array", "items": {"type": "array", "items": MAYBE_NUMBER}},
            "infeasible": {"type": "array", "items": NUMBER},
            "simulations": {"type": "integer"},
            "learner": {"enum": ["cooperative", "single"]},  # task-based files only
            "hull_area": MAYBE_NUMBER,  # task-based files only
        },
        "if": {"required": ["kind"], "properties": {"kind": {"const": "taskbased"}}},
        "then": {"required": ["hull_area"]},
    },
    # the evaluate stage's details: results/trials/{robot}/{strategy}/{broken}.json
    "trials": {
        "type": "object",
        "required": ["robot", "strategy", "broken", "primitives", "plans", "tree"],
        "properties": {
            "robot": {"type": "string"},
            "strategy": {"enum": ["r", "a", "m"]},
            "broken": {"type": "string"},
            "primitives": PRIMITIVE_LIST,
            "plans": {"type": "array", "items": {"type": "object", "required": ["run", "success", "steps"]}},
            "tree": {"type": ["object", "null"]},
        },
    },
    # the execute stage's output: results/primitives/{robot}/executed/{strategy}/{broken}.json
    "executed": {
        "type": "object",
        "required": ["robot", "strategy", "broken", "primitives"],
        "properties": {"primitives": PRIMITIVE_LIST, "strategy": {"enum": ["r", "a", "m"]}},
    },
}


def violation(data, schema: dict):
    """The most relevant way `data` breaks `schema` (jsonschema's best match) as (where, error),
    `where` the dotted path of the offending key; None when it fits."""
    from jsonschema import Draft7Validator
    from jsonschema.exceptions import best_match

    error = best_match(Draft7Validator(schema).iter_errors(data))
    if error is None:
        return None
    return ".".join(map(str, error.absolute_path)), error
