"""Top-view schematic of a robot: one square per module, its index, broken modules in red."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from .robot import Robot  # noqa: E402

HEALTHY_COLOUR = "#4a78c8"
BROKEN_COLOUR = "#d62728"
PIVOT_EDGE = "#111111"


def draw(robot: Robot, ax, broken=(), title: str | None = None) -> None:
    """Draw the robot seen from above; modules below the pivot's layer are drawn lighter,
    shifted down-left, labelled in their visible corner, so the module above stays readable."""
    frames = robot.frames()
    for index in sorted(frames, key=lambda i: frames[i][0][2]):
        (x, y, z), rot = frames[index]
        shift = 0.3 * z
        colour = BROKEN_COLOUR if index in broken else HEALTHY_COLOUR
        ax.add_patch(Rectangle((x - 0.45 + shift, y - 0.45 + shift), 0.9, 0.9, facecolor=colour,
                               alpha=1.0 if z >= 0 else 0.55,
                               edgecolor=PIVOT_EDGE, linewidth=2.5 if index == robot.pivot else 0.8))
        axis = rot[:, 1] if robot.modules[index].hinge == "pitch" else rot[:, 2]
        hinge_mark = "|" if abs(axis[1]) > 0.5 else ("-" if abs(axis[0]) > 0.5 else "o")
        low = z < 0
        ax.text(x + shift - 0.28 * low, y + shift + 0.28 * low, f"{index}" if low else f"{index}\n{hinge_mark}",
                ha="center", va="center", color="black" if low else "white", fontsize=6 if low else 8,
                fontweight="bold", linespacing=0.9, zorder=5)
    cells = [pos for pos, _ in frames.values()]
    xs, ys = [c[0] for c in cells], [c[1] for c in cells]
    ax.set_xlim(min(xs) - 1, max(xs) + 1)
    ax.set_ylim(min(ys) - 1, max(ys) + 1)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title if title is not None else f"{robot.name} (m = {robot.m})", fontsize=9)


def save(robot: Robot, path) -> None:
    """The schematic as a PNG; front (+x) points right, the pivot has a thick edge."""
    fig, ax = plt.subplots(figsize=(3.2, 3.2))
    draw(robot, ax)
    ax.annotate("front", xy=(0.98, 0.03), xycoords="axes fraction", ha="right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
