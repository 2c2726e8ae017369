"""Random module trees (config `morphology`), for a study of unusual robots (docs/morphology.md).

Each robot grows one module at a time from its pivot: the new module joins the module added
last (a chain) or, with probability `branching`, any earlier one (a branch), on one of the
`faces` drawn at random, with a pitch hinge at probability `pitch_share`, else yaw. A draw
the robot loader refuses (two modules on one face, a back face that joins a parent,
overlapping modules) or that touches a module it is not joined to is drawn again. Robot k
draws from its own generator, seeded by (seed, k): another `count` keeps the first robots.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .config import ConfigError
from .robot import RobotError, parse_robot

FOLDER = "results/morphology/robots"  # relative to the working directory, as results/ is
PREFIX = "rand"
TRIES = 200  # draws of one module before the robot starts again


def names(settings: dict) -> list[str]:
    """The generated robots' names, rand01, rand02, ... (as many digits as the count needs)."""
    width = max(2, len(str(settings["count"])))
    return [f"{PREFIX}{k:0{width}d}" for k in range(1, settings["count"] + 1)]


def is_generated(name: str) -> bool:
    """A generated robot's name (rand01, ...), as opposed to a robot run beside them."""
    return name.startswith(PREFIX) and name[len(PREFIX):].isdigit()


def touching(robot) -> tuple[int, int] | None:
    """Two modules in neighbouring lattice cells that are not joined: at rest they are one
    module gap apart, the gap meant for joined halves, and touch at the slightest move."""
    cells = {index: pos for index, (pos, _) in robot.frames().items()}
    joined = {frozenset((mod.index, mod.parent)) for mod in robot.modules if mod.parent is not None}
    for a in cells:
        for b in cells:
            if a < b and frozenset((a, b)) not in joined and np.abs(cells[a] - cells[b]).sum() < 1.5:
                return a, b
    return None


def _draw(rng: np.random.Generator, settings: dict) -> list[dict] | None:
    """One robot's modules, or None when a module found no place in TRIES draws."""
    lo, hi = settings["modules"]
    hinge = lambda: "pitch" if rng.random() < settings["pitch_share"] else "yaw"  # noqa: E731
    modules = [{"index": 0, "hinge": hinge()}]
    for index in range(1, int(rng.integers(lo, hi + 1))):
        for _ in range(TRIES):
            parent = int(rng.integers(index)) if rng.random() < settings["branching"] else index - 1
            face = settings["faces"][int(rng.integers(len(settings["faces"])))]
            candidate = modules + [{"index": index, "parent": parent, "face": face, "hinge": hinge()}]
            try:
                robot = parse_robot({"name": "draw", "modules": candidate})  # the loader's own checks
            except RobotError:
                continue
            if touching(robot) is None:
                modules = candidate
                break
        else:
            return None
    return modules


def robot_text(name: str, modules: list[dict], where: str) -> str:
    """A robot file in the format of config/robots (docs/robots.md)."""
    lines = [f"name: {name}", f"description: a random module tree ({where}, modexp.morphology)", "modules:"]
    for mod in modules:
        fields = [f"index: {mod['index']}"]
        if "parent" in mod:
            fields += [f"parent: {mod['parent']}", f"face: {mod['face']}"]
        fields.append(f"hinge: {mod['hinge']}")
        lines.append("  - {" + ", ".join(fields) + "}")
    return "\n".join(lines) + "\n"


def generate(settings: dict) -> dict[str, str]:
    """Each generated robot's file text by its name: the same settings, the same bytes."""
    lo, hi = settings["modules"]
    robots = {}
    for k, name in enumerate(names(settings), start=1):
        rng = np.random.default_rng([settings["seed"], k])
        for _ in range(TRIES):
            modules = _draw(rng, settings)
            if modules is not None:
                break
        else:
            raise ConfigError(f"morphology: no robot {name} of {lo}-{hi} modules on faces {settings['faces']}"
                                  f" in {TRIES} draws; allow more faces or more branching")
        robots[name] = robot_text(name, modules, f"seed {settings['seed']}, robot {k}")
    return robots


def planned(settings: dict, folder: str | Path = FOLDER) -> list[str]:
    """The generated robots, their files to be written by the workflow's rule (robot.TO_WRITE):
    reading the workflow writes no file, and a file is written only when a job reads it."""
    from .robot import TO_WRITE

    robots = generate(settings)
    TO_WRITE.update({str((Path(folder) / f"{name}.yaml").absolute()): text for name, text in robots.items()})
    return list(robots)


def write(settings: dict, folder: str | Path = FOLDER) -> list[str]:
    """Write the generated robots into `folder`, each file only where its bytes change (so
    nothing that reads it reruns), and remove generated robots of an earlier, larger count."""
    from .io import write_text

    folder = Path(folder)
    robots = generate(settings)
    for name, text in robots.items():
        path = folder / f"{name}.yaml"
        if not path.is_file() or path.read_text() != text:
            write_text(path, text)
    for stale in folder.glob(f"{PREFIX}*.yaml"):
        if stale.stem not in robots and is_generated(stale.stem):
            stale.unlink()
    return list(robots)


def shape(robot) -> dict:
    """What tells shapes apart in the summary: modules, pitch hinges, branch points (modules
    with two or more children), depth (the longest chain from the pivot) and off_layer (modules
    above or below the pivot's layer: the 3D part of the tree)."""
    depth = {robot.pivot: 0}
    frames = robot.frames()  # every module, parents before children
    for index in frames:
        parent = robot.modules[index].parent
        if parent is not None:
            depth[index] = depth[parent] + 1
    return {"modules": robot.m, "pitch": sum(mod.hinge == "pitch" for mod in robot.modules),
            "branch_points": sum(len(robot.children(mod.index)) > 1 for mod in robot.modules),
            "depth": max(depth.values()),
            "off_layer": sum(abs(cell[2]) > 0.5 for cell, _ in frames.values())}


def summary(table, details: list[dict], robots: dict) -> "pd.DataFrame":
    """One row per healthy robot and strategy, robots in the order of `robots` (name: Robot):
    its s-ratio and mean iterations (sratio.csv's `table`), the median speed of its primitives,
    the hull area of their end points as executed (`details`, the evaluation's JSONs), each
    predefined primitive's D - d (strategies r and a; empty: infeasible) and the robot's shape."""
    import pandas as pd

    from .evidence import in_order, hulls
    from .sratio import speeds

    keys = ["robot", "strategy"]
    healthy = [d for d in details if d["broken"] == "none"]
    out = hulls(healthy, table).merge(table[keys + ["broken", "mean_iterations"]], on=keys + ["broken"])
    out = out.join(speeds(healthy).groupby(keys)["speed"].median().rename("median_speed"), on=keys)
    progress = pd.DataFrame([{"robot": d["robot"], "strategy": d["strategy"],
                              **{f"dd_{p['name']}": np.nan if p["cost"] is None else p["cost"] for p in d["primitives"]}}
                             for d in healthy if d["strategy"] != "m"])
    out = out.merge(progress, on=keys, how="left")
    shapes = pd.DataFrame([{"robot": name, **shape(robot)} for name, robot in robots.items()])
    out = out.merge(shapes, on="robot").assign(order=lambda frame: frame.robot.map(list(robots).index))
    out = in_order(out, ["order", "strategy"])
    first = ["robot", "modules", "strategy", "sratio", "mean_iterations", "median_speed", "hull"]
    return out[first + list(progress.columns[2:]) + ["pitch", "branch_points", "depth", "off_layer"]]


RANDOM = "random"  # the label of the generated robots pooled in paired.csv
SHARE = ["share_wins", "share_low", "share_high", "beats", "beaten"]  # of the pooled row


def pooled(sets: "pd.DataFrame") -> "pd.DataFrame":
    """Per-set rows (evidence.per_set) with the healthy generated robots added once more as one
    robot, `random`, each robot a 'set' of it: a comparison over them is paired by shape."""
    import pandas as pd

    shapes = sets[(sets.broken == "none") & sets.robot.map(is_generated)]
    if shapes.empty:
        return sets
    return pd.concat([shapes.assign(robot=RANDOM, broken=shapes.robot), sets], ignore_index=True)


def paired(table, details: list[dict], generated: list[str]) -> "pd.DataFrame":
    """m against r robot by robot (evidence.paired with each robot as one 'set'): the generated
    robots pooled (mean of m - r with a bootstrap interval over robots, the robots m wins,
    loses and ties, a sign test), then every robot alone (Fisher's exact test over its runs).
    The pooled row also holds the share of robots m wins with its Wilson interval, and the
    robots it wins and loses by Fisher's test at p < 0.05: a robot m 'beats' r on."""
    import pandas as pd

    from .evidence import CONFIDENCE, paired as paired_sets, per_set
    from .sratio import speeds, wilson

    healthy = table[table.broken == "none"]
    sets = per_set(healthy, speeds([d for d in details if d["broken"] == "none"]))
    out = paired_sets(pooled(sets), pairs=[("m", "r")])
    out[SHARE] = np.nan
    row = (out.robot == RANDOM) & (out.measure == "success")
    if row.any():
        alone = out[out.robot.isin(generated) & (out.measure == "success") & (out.p < 1 - CONFIDENCE)]
        wins, robots = int(out.loc[row, "wins"].iloc[0]), int(out.loc[row, "sets"].iloc[0])
        (low,), (high,) = wilson([wins], [robots], CONFIDENCE)
        out.loc[row, SHARE] = [
            100.0 * wins / robots, low, high, int((alone.difference > 0).sum()), int((alone.difference < 0).sum())]
    order = {name: k for k, name in enumerate([RANDOM, *generated])}
    return out.assign(order=out.robot.map(lambda name: order.get(name, len(order)))).sort_values(
        "order", kind="stable").drop(columns="order").reset_index(drop=True)
