"""The paper's figures, one function each, drawn with matplotlib as PNG and PDF."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

from . import cost, failure, schematic  # noqa: E402
from .evaluation import STRATEGIES  # noqa: E402

COLOURS = {"r": "#1f77b4", "a": "#2ca02c", "m": "#d62728"}
LABELS = {"r": "RRT-MP$_r$", "a": "RRT-MP$_a$", "m": "RRT-MP$_m$"}
PRIMITIVE_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"]


def save(fig, png: str | Path) -> None:
    """Write the figure as `png` and as a PDF beside it."""
    png = Path(png)
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=130)
    fig.savefig(png.with_suffix(".pdf"), metadata={"CreationDate": None})  # the same bytes every run
    plt.close(fig)


GALLERY_COLUMNS = 6  # robots per row of a gallery: the paper's four fit one row, a morphology study wraps


def fig07_gallery(robots: dict, png) -> None:
    """The robots, as top-view schematics with their module indices."""
    columns = min(len(robots), GALLERY_COLUMNS)
    rows = -(-len(robots) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.0 * columns, 3.2 * rows), squeeze=False)
    for ax in axes.flat[len(robots):]:
        ax.set_axis_off()
    for ax, robot in zip(axes.flat, robots.values()):
        schematic.draw(robot, ax)
    fig.suptitle("Robots (top view; thick edge: pivot; | - o: hinge axis along y, x, z)", fontsize=9)
    fig.tight_layout()
    save(fig, png)


def _scene(ax, scene: dict, d_goal: float) -> None:
    for ob in scene["obstacles"]:
        ax.add_patch(Rectangle((ob["x"] - ob["length"] / 2, ob["y"] - ob["width"] / 2), ob["length"], ob["width"],
                               color="#7f5f5f"))
    ax.plot(scene["start"]["x"], scene["start"]["y"], "bs", ms=7, label="start")
    ax.add_patch(Circle((scene["goal"]["x"], scene["goal"]["y"]), d_goal, color="#2ca02c", alpha=0.5))
    ax.plot(scene["goal"]["x"], scene["goal"]["y"], "g*", ms=10, label="goal")
    ax.set_xlim(*scene["bounds"]["x"])
    ax.set_ylim(*scene["bounds"]["y"])
    ax.set_aspect("equal")


def fig08_trees(trees: dict, robot: str, broken: str, scene: dict, d_goal: float, png) -> None:
    """RRT-MP trees of the three strategies on one failure set, with the scene and the plan."""
    fig, axes = plt.subplots(1, len(trees), figsize=(4.2 * len(trees), 4.4), squeeze=False)
    for ax, (strategy, tree) in zip(axes[0], trees.items()):
        _scene(ax, scene, d_goal)
        pivots = np.array(tree["pivot"])
        for node, parent in enumerate(tree["parent"]):
            if parent >= 0:
                ax.plot(*pivots[[parent, node]].T, color="0.55", lw=0.7)
        ax.plot(*pivots.T, ".", color="0.35", ms=2)
        path = pivots[tree["plan"]]
        ax.plot(*path.T, "-", color=COLOURS[strategy], lw=2.2, label="plan" if tree["success"] else "closest branch")
        ax.set_title(f"{LABELS[strategy]}: {len(pivots)} nodes, {'goal reached' if tree['success'] else 'no plan'}",
                     fontsize=9)
        ax.legend(loc="lower left", fontsize=7)
        ax.set_xlabel("x [module sizes]")
    axes[0][0].set_ylabel("y [module sizes]")
    fig.suptitle(f"{robot}, broken modules {broken}: RRT-MP trees (run 0)", fontsize=10)
    fig.tight_layout()
    save(fig, png)


def fig09_speed(speed, png) -> None:
    """Boxplots of primitive speed per strategy and number of broken modules, a panel per robot."""
    robots = sorted(speed["robot"].unique())
    fig, axes = plt.subplots(1, len(robots), figsize=(5.2 * len(robots), 3.8), squeeze=False)
    for ax, robot in zip(axes[0], robots):
        sub = speed[speed.robot == robot]
        levels = sorted(sub["level"].unique())
        width = 0.8 / len(STRATEGIES)
        for k, strategy in enumerate(STRATEGIES):
            data = [sub[(sub.level == lv) & (sub.strategy == strategy)]["speed"].to_numpy() for lv in levels]
            pos = np.arange(len(levels)) + (k - 1) * width
            box = ax.boxplot(data, positions=pos, widths=width * 0.9, patch_artist=True, showfliers=True,
                             flierprops={"markersize": 2})
            for patch in box["boxes"]:
                patch.set_facecolor(COLOURS[strategy])
                patch.set_alpha(0.6)
            ax.plot([], [], "s", color=COLOURS[strategy], label=LABELS[strategy])
        ax.set_xticks(range(len(levels)), [str(lv) for lv in levels])
        ax.set_xlabel("broken modules")
        ax.set_ylabel("speed [module sizes per primitive]")
        ax.set_title(robot, fontsize=10)
        ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, png)


def _level_panels(table, x: str, xlabel: str, ylabel: str, png, legend: str, mark: float | None = None,
                  band: tuple | None = None) -> None:
    """One panel per robot (rows) and level (columns), one line of `percent` against `x` per
    strategy (and its interval, the `band` columns, shaded), B (the sets of that level) in each
    title: Fig. 10, its budget version and the survival curves."""
    robots = sorted(table["robot"].unique())
    levels = sorted(table["level"].unique())
    fig, axes = plt.subplots(len(robots), len(levels), figsize=(2.8 * len(levels), 2.6 * len(robots)),
                             squeeze=False, sharex=True, sharey=True)
    for row, robot in zip(axes, robots):
        for ax, level in zip(row, levels):
            sub = table[(table.robot == robot) & (table.level == level)]
            for strategy in STRATEGIES:
                line = sub[sub.strategy == strategy]
                if len(line):
                    ax.plot(line[x], line.percent, "-o", ms=2.5, color=COLOURS[strategy], label=LABELS[strategy])
                    if band:
                        ax.fill_between(line[x], line[band[0]], line[band[1]], color=COLOURS[strategy], alpha=0.15, lw=0)
            if mark is not None:
                ax.axvline(mark, color="k", ls="--", lw=0.8, label=f"K_max = {mark:g}")
            count, label = ("runs", "runs") if "runs" in sub else ("sets", "B")  # B: the paper's B_i sets
            ax.set_title(f"{robot}, {level} broken ({label} = {int(sub[count].max()) if len(sub) else 0})", fontsize=8)
            ax.set_ylim(-3, 103)
            ax.grid(alpha=0.3)
        row[0].set_ylabel(ylabel)
    for ax in axes[-1]:
        ax.set_xlabel(xlabel)
    axes[0][0].legend(fontsize=7, loc=legend)
    fig.tight_layout()
    save(fig, png)


def fig10_curves(curves, png) -> None:
    """% of the B_i failure sets whose s-ratio is at least a threshold, against the threshold."""
    _level_panels(curves, "threshold", "s-ratio threshold [%]", "% of failure sets", png, "lower left")


def fig10_budget(table, k_max: int, png) -> None:
    """% of the B_i failure sets with s-ratio 100 % against the planning budget k: whether a
    comparison of strategies at the paper's K_max is decided by the primitives or the budget."""
    from .sratio import budget_share

    _level_panels(budget_share(table), "k", "RRT-MP budget k [iterations]", "% of sets with s-ratio 100 %", png,
                  "lower right", mark=k_max)


def _trajectories(ax, primitives, start) -> None:
    for k, p in enumerate(primitives):
        traj = np.array(p["trajectory"]) - start
        style = "-" if p["feasible"] else ":"
        ax.plot(traj[:, 0], traj[:, 1], style, color=PRIMITIVE_COLOURS[k % len(PRIMITIVE_COLOURS)], lw=1.5,
                label=p["name"])
        ax.plot(*traj[-1], "o", color=PRIMITIVE_COLOURS[k % len(PRIMITIVE_COLOURS)], ms=3)
    ax.plot(0, 0, "k+", ms=8)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)


def fig11_primitives(rows: list[dict], png) -> None:
    """Rows of robots under a failure: the broken modules, the predefined primitives on the
    healthy robot, then the primitives of r, a and m on the broken robot (pivot paths)."""
    columns = ["broken modules", "predefined, healthy", LABELS["r"], LABELS["a"], LABELS["m"]]
    fig, axes = plt.subplots(len(rows), 5, figsize=(15, 3.0 * len(rows)), squeeze=False)
    for ax_row, row in zip(axes, rows):
        joints = failure.parse(row["broken"], row["robot"].m).joints
        schematic.draw(row["robot"], ax_row[0], broken=joints, title=f"{row['robot'].name}, broken {row['broken']}")
        start = np.array(row["healthy"][0]["trajectory"][0])
        panels = [row["healthy"], row["r"], row["a"], row["m"]]
        lim = max(np.abs(np.array(p["trajectory"]) - start).max() for ps in panels for p in ps) + 0.5
        for ax, primitives in zip(ax_row[1:], panels):
            _trajectories(ax, primitives, start)
            ax.set_xlim(-lim, lim)
            ax.set_ylim(-lim, lim)
        ax_row[1].legend(fontsize=6, loc="upper left")
        ax_row[4].legend(fontsize=6, loc="upper left")
    for ax, title in zip(axes[0], columns):
        ax.set_title(title if ax is not axes[0][0] else ax.get_title(), fontsize=9)
    fig.supxlabel("pivot displacement over tau, x [module sizes]  (dotted: infeasible)", fontsize=9)
    fig.tight_layout()
    save(fig, png)


LEARNER_STYLES = {"cooperative": "-", "single": "--"}


def convergence(learned: list[dict], png) -> None:
    """Supplementary: the learning curves. Per robot, (a) the task-based best hull area per
    iteration beside the hull of the predefined (healthy) or adapted primitives' end points
    (dotted), (b) those swarms' best D - d, (c) the share of infeasible rollouts per iteration."""
    robots = list(dict.fromkeys(j["robot"] for j in learned))
    fig, axes = plt.subplots(len(robots), 3, figsize=(13, 3.0 * len(robots)), squeeze=False)
    for ax_row, robot in zip(axes, robots):
        mine = [j for j in learned if j["robot"] == robot]
        sets = list(dict.fromkeys(j["failure"] for j in mine))
        for k, broken in enumerate(sets):
            colour = PRIMITIVE_COLOURS[k % len(PRIMITIVE_COLOURS)]
            for j in (j for j in mine if j["failure"] == broken):
                it = np.arange(1, len(j["history"][0]) + 1)
                share = j.get("infeasible", [])
                if j["kind"] == "taskbased":
                    learner = j.get("learner", "single")  # files older than the key: the single swarm
                    style = LEARNER_STYLES[learner]
                    # a chained file keeps a history per swarm (each best's chained hull in its context)
                    curve = np.nanmean(np.array(j["history"], dtype=float), axis=0)
                    ax_row[0].plot(it, curve, style, color=colour, lw=1.3,
                                   label=f"{broken} ({learner})")
                    if share:
                        ax_row[2].plot(it, share, style, color=colour, lw=1.0)
                else:
                    ax_row[0].axhline(cost.end_point_hull(j["primitives"]), color=colour, ls=":", lw=1.0)
                    history = np.array(j["history"], dtype=float)  # null (an infeasible best) -> nan
                    ax_row[1].plot(it, np.nanmean(history, axis=0), "-", color=colour, lw=1.3,
                                   label=f"{broken} ({j['kind']})")
                    if share:
                        ax_row[2].plot(it, share, ":", color=colour, lw=1.0)
        # with primitives.start: chained a swarm's history is its chained cost: the mean over the starts
        chained = "chained " if any(j.get("start") == "chained" for j in mine) else ""
        ax_row[0].set_ylabel(f"{robot}\nbest {chained}hull area [size$^2$]")
        ax_row[1].set_ylabel(f"best {chained}D - d, mean of the 4 [sizes]")
        ax_row[2].set_ylabel("infeasible rollouts [share]")
        ax_row[2].set_ylim(-0.03, 1.03)
        for ax in ax_row:
            ax.grid(alpha=0.3)
        ax_row[0].legend(fontsize=6, loc="lower right")
        ax_row[1].legend(fontsize=6, loc="lower right")
    titles = ["(a) task-based (dotted: hull of the predefined/adapted end points)", "(b) predefined / adapted swarms",
              "(c) infeasible (solid/dashed: task-based, dotted: predefined)"]
    for ax, title in zip(axes[0], titles):
        ax.set_title(title, fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("PSO iteration")
    fig.tight_layout()
    save(fig, png)


REALITY_RUNS = {"scratch": ("from scratch", "#7f7f7f"),
                 "initialised": ("initialised from the simulation", "#1f77b4"),
                 "randomised": ("initialised from the randomised simulation", "#d62728")}


def fig12_reality(table, png) -> None:
    """PSO on the physical robot from scratch, initialised with the simulation's best and with
    the domain-randomised simulation's best: the best measured distance against trials on the
    robot (the paper's x axis: one 30 s trial an iteration), mean and range over the seeds, with
    robot time on top and the paper's marks (25 and 80 trials) where they fall."""
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    first = table.iloc[0]
    per_trial = float(first.robot_minutes / first.evaluations)
    per_iteration = int(first.evaluations // first.iteration)
    for run, (label, colour) in REALITY_RUNS.items():
        sub = table[table.run == run].pivot_table(index="evaluations", columns="seed", values="best_cm")
        if sub.empty:
            continue
        ax.fill_between(sub.index, sub.min(axis=1), sub.max(axis=1), color=colour, alpha=0.2, lw=0, step="post")
        ax.plot(sub.index, sub.mean(axis=1), "-", color=colour, lw=1.6, label=label, drawstyle="steps-post")
    for mark in (25, 80):
        if mark < table.evaluations.max():
            ax.axvline(mark, color="k", lw=0.6, ls=":")
    ax.set_xlabel("trials on the robot (evaluations)")
    ax.set_ylabel("best distance in tau [cm]")
    ax.grid(alpha=0.3)
    top = ax.secondary_xaxis("top", functions=(lambda n: n * per_trial, lambda t: t / per_trial))
    top.set_xlabel("robot time [min]", fontsize=8)
    pso = ("asynchronous PSO, one trial an iteration" if per_iteration == 1
           else f"synchronous PSO, {per_iteration} trials an iteration")
    ax.legend(fontsize=7, title_fontsize=7, loc="best",
              title=f"{pso}\nmean and range over {table.seed.nunique()} physical robots")
    fig.tight_layout()
    save(fig, png)


def comparison(table, png) -> None:
    """Scenarios side by side: per robot (rows) and level (columns), each scenario's share of
    sets at s-ratio 100 % per strategy, with its 95 % interval (over sets)."""
    robots = sorted(table["robot"].unique())
    levels = sorted(table["level"].unique())
    scenarios = list(dict.fromkeys(table["scenario"]))
    fig, axes = plt.subplots(len(robots), len(levels), figsize=(1.2 + 0.9 * len(scenarios) * len(levels),
                                                                 2.8 * len(robots)), squeeze=False, sharey=True)
    width = 0.8 / len(STRATEGIES)
    for row, robot in zip(axes, robots):
        for ax, level in zip(row, levels):
            sub = table[(table.robot == robot) & (table.level == level)]
            for k, strategy in enumerate(STRATEGIES):
                bars = sub[sub.strategy == strategy].set_index("scenario").reindex(scenarios)
                x = np.arange(len(scenarios)) + (k - 1) * width
                error = [bars.share_100 - bars.share_100_low, bars.share_100_high - bars.share_100]
                ax.bar(x, bars.share_100, width, yerr=error, capsize=2, color=COLOURS[strategy],
                       label=LABELS[strategy], error_kw={"lw": 0.8})
            sets = int(sub["sets"].max()) if len(sub) else 0
            ax.set_title(f"{robot}, {level} broken (B = {sets})", fontsize=8)
            ax.set_xticks(np.arange(len(scenarios)), scenarios, rotation=30, ha="right", fontsize=7)
            ax.set_ylim(0, 105)
            ax.grid(axis="y", alpha=0.3)
        row[0].set_ylabel("% of sets with s-ratio 100 %")
    axes[0][0].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    save(fig, png)


def morphology(table, png) -> None:
    """The morphology study (docs/morphology.md): (a) per robot, each strategy's s-ratio, the
    robots ordered by m's gain over r; (b) the hull of the task-based primitives' end points
    against the predefined ones', per robot."""
    wide = table.pivot(index="robot", columns="strategy")
    order = (wide["sratio"]["m"] - wide["sratio"]["r"]).sort_values(kind="stable").index
    fig, (left, right) = plt.subplots(1, 2, figsize=(max(8.0, 0.32 * len(order) + 5.0), 4.2),
                                      gridspec_kw={"width_ratios": [max(1.5, len(order) / 12), 1]})
    x = np.arange(len(order))
    left.vlines(x, wide["sratio"].loc[order].min(axis=1), wide["sratio"].loc[order].max(axis=1), color="0.7", lw=1)
    shown = [s for s in STRATEGIES if s in wide["sratio"]]
    for k, strategy in enumerate(shown):  # side by side, so equal s-ratios stay visible
        left.plot(x + 0.15 * (k - (len(shown) - 1) / 2), wide["sratio"][strategy].loc[order], "o", ms=5,
                  color=COLOURS[strategy], label=LABELS[strategy])
    left.set_xticks(x, order, rotation=60, ha="right", fontsize=7)
    left.set_ylim(-3, 103)
    left.set_ylabel("s-ratio, healthy robot [%]")
    left.set_title("(a) s-ratio per robot (ordered by m minus r)", fontsize=9)
    left.grid(axis="y", alpha=0.3)
    left.legend(fontsize=7, loc="best")
    hull = wide["hull"]
    top = float(np.nanmax(hull[["r", "m"]].to_numpy())) * 1.08 or 1.0
    right.plot([0, top], [0, top], "k--", lw=0.8)
    right.plot(hull["r"], hull["m"], "o", ms=5, color=COLOURS["m"])
    for robot, (r, m) in hull[["r", "m"]].iterrows():
        right.annotate(robot, (r, m), fontsize=6, xytext=(3, 2), textcoords="offset points")
    right.set_xlim(0, top)
    right.set_ylim(0, top)
    right.set_aspect("equal")
    right.set_xlabel("predefined (r): end points' hull [size$^2$]", fontsize=9)
    right.set_ylabel("task-based (m): end points' hull [size$^2$]", fontsize=9)
    right.set_title("(b) the primitives' reach (dashed: equal)", fontsize=9)
    right.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, png)


def survival(table, k_max: int, png) -> None:
    """Time to the goal: the % of runs still without the goal after k iterations (Kaplan-Meier,
    censored at k_extended), per strategy, with K_max marked: a strategy that reaches the goal
    later but surely differs from one that misses it."""
    _level_panels(table, "k", "RRT-MP iterations k", "% of runs without the goal", png, "upper right", mark=k_max,
                  band=("low", "high"))


def hull_sratio(table, png) -> None:
    """Does m's cost predict planning? Per robot, each failed set's hull of the executed end
    points against its s-ratio, per strategy, with Spearman's rank correlation (the healthy
    sets where a study has no failed ones)."""
    from .evidence import hull_correlation

    if (table.level > 0).any():
        table = table[table.level > 0]
    robots = sorted(table["robot"].unique())
    rho = hull_correlation(table).set_index(["robot", "strategy"])
    fig, axes = plt.subplots(1, len(robots), figsize=(4.2 * len(robots), 3.6), squeeze=False)
    for ax, robot in zip(axes[0], robots):
        for strategy in STRATEGIES:
            sub = table[(table.robot == robot) & (table.strategy == strategy)]
            if len(sub):
                r = rho.loc[(robot, strategy), "spearman"]
                ax.plot(sub.hull, sub.sratio, "o", ms=4, alpha=0.7, color=COLOURS[strategy],
                        label=f"{LABELS[strategy]} (Spearman {r:.2f})")
        ax.set_title(f"{robot}, {'failed' if (table.level > 0).any() else 'healthy'} sets", fontsize=9)
        ax.set_xlabel("hull of the end points [module sizes$^2$]")
        ax.set_ylim(-3, 103)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower right")
    axes[0][0].set_ylabel("s-ratio [%]")
    fig.tight_layout()
    save(fig, png)


FIG13_SHOWN = 3  # runs whose paths Fig. 13 draws: one on each of the first physical robots


def fig13_execution(table, paths: dict, png) -> None:
    """Fig. 13: for the paper's task (else the first case), planned paths beside the paths
    executed on the physical robots at the largest gap, open loop and with replanning; and every
    case's success against the gap's size, the plans' success in simulation at gap 0."""
    shown = next((name for name in paths if name.startswith("task/")), next(iter(paths)))
    case, gap = paths[shown], float(table.gap.max())
    modes = list(dict.fromkeys(table["mode"]))
    fig, axes = plt.subplots(1, len(modes) + 1, figsize=(4.6 * (len(modes) + 1), 4.2))
    for ax, mode in zip(axes, modes):
        _scene(ax, case["scene"], case["d_goal"])
        runs = [e for e in case["executed"] if e["mode"] == mode and e["gap"] == gap][:FIG13_SHOWN]
        for colour, executed in zip(PRIMITIVE_COLOURS, runs):
            planned, path = np.array(case["planned"][executed["run"]]), np.array(executed["path"])
            ax.plot(planned[:, 0], planned[:, 1], "--", color=colour, lw=1.0)
            ax.plot(path[:, 0], path[:, 1], "-", color=colour, lw=1.4, label=f"run {executed['run']}")
            ax.plot(*path[-1], "o", color=colour, ms=4)
        ax.set_title(f"{shown}, {mode.replace('_', ' ')}, gap x{gap:g}\n(dashed: first plan in simulation)", fontsize=8)
        ax.set_xlabel("x [module sizes]")
        ax.set_ylabel("y [module sizes]")
        ax.legend(fontsize=6, loc="upper left")
    ax = axes[-1]
    for k, (name, rows) in enumerate(table.groupby("case", sort=False)):
        colour = PRIMITIVE_COLOURS[k % len(PRIMITIVE_COLOURS)]
        for mode, style in (("open_loop", "--"), ("replanning", "-")):
            sub = rows[rows["mode"] == mode]
            if not sub.empty:
                ax.plot(sub.gap, sub.success, style, marker="o", ms=3, color=colour,
                        label=f"{name} {mode.replace('_', ' ')}")
        ax.plot(0, rows.planned_success.iloc[0], "s", color=colour, ms=5, mfc="none")
    ax.set_xlabel("reality gap (x the spreads; 0: in simulation)")
    ax.set_ylabel("success [% of runs]")
    ax.set_ylim(-3, 103)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=5, loc="lower left")
    fig.tight_layout()
    save(fig, png)
