"""Failure sets: which joints are stuck, and the stable names used as the {broken} wildcard.

A failed joint is stuck at the angle it had when it failed and ignores its control. In the
study failures happen at the start, where every joint is at 0 rad.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

HEALTHY = "none"


@dataclass(frozen=True)
class Failure:
    joints: tuple[int, ...] = ()
    angles: tuple[float, ...] = ()

    def __post_init__(self):
        if len(self.joints) != len(self.angles):
            raise ValueError("a failure needs one stuck angle per stuck joint")

    @property
    def name(self) -> str:
        return name(self.joints)

    @classmethod
    def at_start(cls, joints) -> "Failure":
        """Joints stuck where the study's robots start: straight, at 0 rad."""
        joints = tuple(sorted(int(j) for j in joints))
        return cls(joints, tuple(0.0 for _ in joints))


def name(joints) -> str:
    """'none', '3', '3-7-12': sorted module indices joined by '-'."""
    joints = sorted(int(j) for j in joints)
    return "-".join(str(j) for j in joints) if joints else HEALTHY


def parse(text: str, m: int) -> Failure:
    """The Failure a {broken} name stands for; refuses names that are not canonical."""
    if text == HEALTHY:
        return Failure()
    try:
        joints = tuple(int(part) for part in text.split("-"))
    except ValueError:
        raise ValueError(f"failure set {text!r}: expected 'none' or module indices joined by '-'") from None
    if any(j < 0 or j >= m for j in joints) or name(joints) != text or len(set(joints)) != len(joints):
        raise ValueError(f"failure set {text!r}: not a sorted set of distinct module indices below {m}")
    return Failure.at_start(joints)


def failure_sets(m: int, levels, sample: int | list | None = None, seed: int = 0) -> list[str]:
    """Names of every combination of i broken modules for each level i.

    With `sample`, a seeded sample of at most that many sets per level (level 0 always has
    its single set), so the quick study keeps every level; a list gives one such number per
    level (None: every combination), so a study can keep the small levels whole and sample
    the large ones.
    """
    names = []
    per_level = sample if isinstance(sample, list) else [sample] * len(levels)
    for level, sample in zip(levels, per_level):
        combos = [name(c) for c in itertools.combinations(range(m), level)]
        if sample is not None and len(combos) > sample:
            rng = np.random.default_rng([seed, m, level])
            keep = sorted(rng.choice(len(combos), size=sample, replace=False))
            combos = [combos[k] for k in keep]
        names.extend(combos)
    return names


def level(text: str) -> int:
    return 0 if text == HEALTHY else text.count("-") + 1
