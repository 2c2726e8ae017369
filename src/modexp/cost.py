"""The primitives' cost functions, in module sizes.

Predefined primitives: f = D - d (paper Sec. IV-A), D and d the 3D distances of the pivot
to a virtual goal placed in the primitive's direction relative to the robot's heading at
the start, before and after tau. Task-based primitives: the area of the convex hull of the
K primitives' end points (Sec. IV-B). Both are maximised; an infeasible primitive scores
-inf, the worst value.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull, QhullError

# Direction of each predefined primitive relative to the robot's heading, rad.
DIRECTIONS = {"forward": 0.0, "left": np.pi / 2, "back": np.pi, "right": -np.pi / 2}
WORST = -np.inf


def virtual_goal(start: np.ndarray, heading: float, direction: str, distance: float) -> np.ndarray:
    """The virtual goal `distance` away from the start pivot, in the primitive's direction."""
    angle = heading + DIRECTIONS[direction]
    return np.asarray(start, dtype=float) + distance * np.array([np.cos(angle), np.sin(angle), 0.0])


def distance(a, b):
    """|a - b| over the last axis. Not np.linalg.norm of one vector: that is BLAS's dot product,
    whose last bit depends on the kernel the machine picks (OPENBLAS_CORETYPE), and a result's
    bytes must not (tests/test_blas.py)."""
    return np.linalg.norm(np.asarray(a, dtype=float) - b, axis=-1)


def progress(start, end, goal, feasible) -> np.ndarray:
    """D - d for a batch: start, end (batch, 3) pivot positions, goal (batch, 3)."""
    return np.where(feasible, distance(goal, start) - distance(goal, end), WORST)


def hull_area(points) -> float:
    """Area of the convex hull of 2D points; fewer than 3 points or collinear ones give 0."""
    points = np.asarray(points, dtype=float)
    if len(points) < 3 or not np.isfinite(points).all():
        return 0.0
    try:
        return float(ConvexHull(points).volume)  # in 2D, the hull's "volume" is its area
    except QhullError:
        return 0.0


def known_hull(end_points) -> float:
    """The cooperative task-based score, maximised: the hull area of the end points known so
    far (None: that primitive has none yet)."""
    return hull_area([e for e in end_points if e is not None])


def end_point_hull(primitives: list[dict]) -> float:
    """Hull area of a primitives JSON's feasible end points: for predefined or adapted
    primitives, a feasible answer to the task-based problem that its learner should match."""
    return hull_area([[p["end_pose"]["x"], p["end_pose"]["y"]] for p in primitives if p["feasible"]])


def taskbased(end_points, feasible) -> np.ndarray:
    """Hull area per candidate: end_points (batch, K, 2), feasible (batch, K); any infeasible -> worst."""
    return np.array([hull_area(pts) if ok.all() else WORST for pts, ok in zip(end_points, feasible)])
