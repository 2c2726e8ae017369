"""A robot: a tree of one-hinge modules read from a small YAML file.

The file lists modules by index (index order is joint order). Exactly one module is the
pivot (no parent); every other module names its parent, the parent's face it sits on, its
orientation about that face's normal and its hinge axis. Modules live on a unit lattice
(one cell per module at zero joint angles), which is how overlaps are found.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

FACES = ("front", "back", "left", "right", "top", "bottom")
HINGES = ("pitch", "yaw")
ORIENTATIONS = (0, 90, 180, 270)
MODULE_KEYS = {"index", "parent", "face", "orientation", "hinge", "note"}
ROBOT_KEYS = {"name", "description", "modules"}


class RobotError(ValueError):
    """A malformed robot file; the message names the file and the module."""


def _rot_x(deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _rot_y(deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rot_z(deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


# Frame of a child on each face of its parent, in the parent's frame: the child's +x points
# out of the face, so a chain of "front" modules is a straight line along +x.
FACE_ROTATION = {
    "front": np.eye(3),
    "back": _rot_z(180),
    "left": _rot_z(90),
    "right": _rot_z(-90),
    "top": _rot_y(-90),
    "bottom": _rot_y(90),
}
FACE_NORMAL = {face: rot[:, 0] for face, rot in FACE_ROTATION.items()}
HINGE_AXIS = {"pitch": np.array([0.0, 1.0, 0.0]), "yaw": np.array([0.0, 0.0, 1.0])}


@dataclass(frozen=True)
class Module:
    index: int
    parent: int | None
    face: str | None
    orientation: int
    hinge: str

    def rotation(self) -> np.ndarray:
        """The module's frame in its parent's frame: the face's, turned by the orientation."""
        return FACE_ROTATION[self.face] @ _rot_x(self.orientation)


@dataclass(frozen=True)
class Robot:
    name: str
    modules: tuple[Module, ...]
    description: str = ""

    @property
    def m(self) -> int:
        return len(self.modules)

    @property
    def pivot(self) -> int:
        return next(mod.index for mod in self.modules if mod.parent is None)

    def children(self, index: int) -> list[Module]:
        return [mod for mod in self.modules if mod.parent == index]

    def frames(self) -> dict[int, tuple[np.ndarray, np.ndarray]]:
        """Lattice cell (in module sizes) and rotation of every module at zero joint angles."""
        out = {self.pivot: (np.zeros(3), np.eye(3))}
        stack = [self.pivot]
        while stack:
            parent = stack.pop()
            pos, rot = out[parent]
            for child in self.children(parent):
                out[child.index] = (pos + rot @ FACE_NORMAL[child.face], rot @ child.rotation())
                stack.append(child.index)
        return out


def _fail(source: str, what: str) -> RobotError:
    return RobotError(f"{source}: {what}")


def _parse_module(source: str, position: int, raw) -> Module:
    if not isinstance(raw, dict):
        raise _fail(source, f"module entry #{position} is not a mapping")
    label = f"module {raw.get('index', '#' + str(position))}"
    unknown = set(raw) - MODULE_KEYS
    if unknown:
        raise _fail(source, f"{label}: unknown key(s) {sorted(unknown)}; allowed: {sorted(MODULE_KEYS)}")
    index = raw.get("index")
    if not isinstance(index, int) or isinstance(index, bool):
        raise _fail(source, f"{label}: 'index' must be an integer")
    if index != position:
        raise _fail(source, f"module {index}: indices must be 0, 1, 2, ... in file order (expected {position})")
    parent = raw.get("parent")
    face = raw.get("face")
    if parent is not None and (not isinstance(parent, int) or isinstance(parent, bool)):
        raise _fail(source, f"{label}: 'parent' must be a module index")
    if parent is None and face is not None:
        raise _fail(source, f"{label}: has a face but no parent")
    if parent is not None and face not in FACES:
        raise _fail(source, f"{label}: face {face!r} is not one of {list(FACES)}")
    orientation = raw.get("orientation", 0)
    if orientation not in ORIENTATIONS:
        raise _fail(source, f"{label}: orientation {orientation!r} is not one of {list(ORIENTATIONS)}")
    hinge = raw.get("hinge", "pitch")
    if hinge not in HINGES:
        raise _fail(source, f"{label}: hinge {hinge!r} is not one of {list(HINGES)}")
    return Module(index, parent, face, int(orientation), hinge)


def _check_tree(source: str, modules: list[Module]) -> None:
    pivots = [mod.index for mod in modules if mod.parent is None]
    if not pivots:
        raise _fail(source, "no pivot: exactly one module must have no parent")
    if len(pivots) > 1:
        raise _fail(source, f"modules {pivots} have no parent; exactly one (the pivot) may")
    indices = {mod.index for mod in modules}
    for mod in modules:
        if mod.parent is not None and mod.parent not in indices:
            raise _fail(source, f"module {mod.index}: unknown parent {mod.parent}")
        if mod.parent == mod.index:
            raise _fail(source, f"module {mod.index}: is its own parent")
    parent_of = {mod.index: mod.parent for mod in modules}
    for mod in modules:
        seen, node = {mod.index}, mod.parent
        while node is not None:
            if node in seen:
                raise _fail(source, f"module {mod.index}: its parents form a cycle through module {node}")
            seen.add(node)
            node = parent_of[node]
    used: dict[tuple[int, str], int] = {}
    for mod in modules:
        if mod.parent is None:
            continue
        key = (mod.parent, mod.face)
        if key in used:
            raise _fail(source, f"module {mod.index}: face {mod.face} of module {mod.parent} already holds module {used[key]}")
        if mod.face == "back" and parent_of[mod.parent] is not None:
            raise _fail(source, f"module {mod.index}: the back face of module {mod.parent} is where it joins its own parent")
        used[key] = mod.index


def parse_robot(data, source: str = "robot") -> Robot:
    """Build a Robot from the parsed YAML, refusing malformed trees with the module named."""
    if not isinstance(data, dict):
        raise _fail(source, "a robot file is a mapping with 'name' and 'modules'")
    unknown = set(data) - ROBOT_KEYS
    if unknown:
        raise _fail(source, f"unknown key(s) {sorted(unknown)}; allowed: {sorted(ROBOT_KEYS)}")
    if not isinstance(data.get("name"), str):
        raise _fail(source, "'name' must be a string")
    raw_modules = data.get("modules")
    if not isinstance(raw_modules, list) or not raw_modules:
        raise _fail(source, "'modules' must be a non-empty list")
    modules = [_parse_module(source, i, raw) for i, raw in enumerate(raw_modules)]
    _check_tree(source, modules)
    robot = Robot(data["name"], tuple(modules), str(data.get("description", "")))
    cells: dict[tuple[int, ...], int] = {}
    frames = robot.frames()
    for index in sorted(frames):
        cell = tuple(int(v) for v in np.rint(frames[index][0]))
        if cell in cells:
            raise _fail(source, f"module {index}: overlaps module {cells[cell]} at lattice cell {cell}")
        cells[cell] = index
    return robot


# Robot files that a rule of the workflow writes (the morphology study's generated robots),
# by absolute path: read from here until they exist, so that reading the workflow writes no file.
TO_WRITE: dict[str, str] = {}


def to_write(path: str | Path) -> str | None:
    """The text a rule writes at `path`, whether or not the file is there: a file left by other
    settings (another morphology seed) is stale, and its bytes must not name the stage's key."""
    return TO_WRITE.get(str(Path(path).absolute()))


def robot_bytes(path: str | Path) -> bytes:
    """A robot file's bytes, or those a rule writes there."""
    text = to_write(path)
    return Path(path).read_bytes() if text is None else text.encode()


def load_robot(path: str | Path) -> Robot:
    path = Path(path)
    if not path.is_file() and to_write(path) is None:
        raise RobotError(f"{path}: robot file not found")
    try:
        data = yaml.safe_load(robot_bytes(path))
    except yaml.YAMLError as err:
        raise RobotError(f"{path}: not valid YAML ({err})") from None
    return parse_robot(data, str(path))
