"""Why do a robot's RRT-MP runs miss the goal? Issue 35's diagnostic for the Dog and rand23
(docs/REPRODUCTION.md, "The Dog and rand23, explained"), for any healthy robot of a study.

From what the evaluation stored (the trial CSVs and their JSONs: each run's plan, run 0's tree,
the primitives as executed from the start):
- runs: the s-ratio by K_max and by rrt.k_extended, the iterations of the runs that got there,
  the closest approach of those that missed, where each missed run's node closest to the goal
  lies against the wall (before it, beside it, behind it), and the plans' steps: the first one's
  length, the later ones', the share of each primitive;
- primitives: each primitive as executed from the start: D - d (r), displacement, the direction
  it moves in and how much it turns the robot, relative to the start's heading.

With --simulate, the planner is run again with the evaluation's seeds (modexp.rrt_mp.grow,
stopped at K_max) and every rollout it asks for is recorded; the runs must come out as the
CSV's (`replayed_as_stored`). Then per primitive, from the start and from later nodes: rollouts,
the infeasible share by reason (turned over, touched the wall, diverged), the displacement,
direction and turn, and the pose of the nodes they start from. Per robot and strategy: the trees'
nodes behind the wall and the first of them (about the iteration the tree got past it); the
median hull of the primitives' feasible end points from later nodes (m's cost, there) beside the
one from the start; the widest sector of directions no primitive moves in, from the start and
(their mean directions) from later nodes. And the same runs on the open floor (the model without
the wall, up to rrt.k_extended): does the wall stop them?

  python scripts/explain_runs.py /work/dog --robots dog rand23 \\
      --configfile config/morphology.yaml /work/dog/overlay.yaml [--simulate] [--out docs/morphology/explained]

or, for a scenario of a study, `--scenario chains/chained` (its folder in results/comparisons/; a
bare name, `--scenario chained`, is a work folder's of the layout before, results/scenarios/, as
docs/scenarios/chains/explained/ was made); it
prints Markdown tables; --out PREFIX also writes PREFIX_runs.csv and PREFIX_primitives.csv, and
--rollouts FILE every recorded rollout.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from modexp import failure as failures
from modexp import lockstep
from modexp.config import KIND, load
from modexp.cost import hull_area
from modexp.evaluation import run_seed
from modexp.io import read_json
from modexp.primitive import Learner, parameters
from modexp.rrt_mp import grow, k_extended
from modexp.simulation import DIVERGED, TOUCHED_OBSTACLE, TURNED_OVER, yaw
from modexp.study import COMPARISON_ROOT, PATHS

LEGACY_SCENARIO_ROOT = "results/scenarios/"  # a scenario's folder in work folders from before 29ec2b5

SIDES = ("before", "beside", "behind")


def wall_side(point, obstacle: dict) -> str:
    """Where a planar point (module sizes) lies against a wall across the start-goal line (+x):
    before its near face, beside it (within its length, off its width), or behind its far face."""
    x = float(point[0])
    if x < obstacle["x"] - obstacle["length"] / 2:
        return "before"
    if x > obstacle["x"] + obstacle["length"] / 2:
        return "behind"
    return "beside"


def angle(radians) -> np.ndarray:
    """Angles wrapped to (-180, 180] degrees."""
    degrees = np.degrees(radians)
    return -((-degrees + 180.0) % 360.0 - 180.0)


def circular(degrees) -> tuple[float, float]:
    """The mean direction (degrees) of angles and its resultant length (1: always the same way, 0: any way)."""
    z = np.exp(1j * np.radians(np.asarray(degrees, dtype=float))).mean()
    return float(np.degrees(np.angle(z))), float(abs(z))


def largest_gap(degrees) -> float:
    """The widest sector (degrees) that none of the directions points into: 90 for four
    directions a quarter turn apart, 360 for one; where a set's primitives cannot take the robot."""
    d = np.sort(np.asarray(degrees, dtype=float) % 360.0)
    if not d.size:
        return 360.0
    return float(np.max(np.diff(np.r_[d, d[0] + 360.0])))


def move(start_pivot, start_heading, end_pivot, end_heading) -> dict:
    """A rollout's planar displacement, its direction relative to the start's heading and the
    robot's turn, both in degrees."""
    step = np.asarray(end_pivot, dtype=float) - np.asarray(start_pivot, dtype=float)
    return {"length": float(np.hypot(*step)), "direction": float(angle(np.arctan2(step[1], step[0]) - start_heading)),
            "turn": float(angle(end_heading - start_heading))}


def recording(job, log: list, learner: Learner, primitives: np.ndarray, test: str):
    """The planner's job unchanged, every request and its outcome summarised into `log`: per
    rollout, the primitive (its index, -1 for random settings), whether it started at the
    start, its move (move()), why it is infeasible (modexp.simulation.REASONS), its end pivot, the
    pivot's height, the height of its up axis (1 upright, below 0 turned over: the planner's test)
    and the robot's uprightness (Backend.upright: 1 as at rest, joints included) at the node it
    started from, and the uprightness where it ended."""
    try:
        request = job.send(None)
    except StopIteration as stop:
        return stop.value
    size = learner.size
    while True:
        outcome = yield request
        judged = learner.sim.judged(outcome, learner.start, test)
        state = np.asarray(request.states, dtype=float)
        pivot, heading = state[1:3] / size, float(yaw(state[4:8]))
        first = bool(np.array_equal(state, learner.start))
        qx, qy = state[5:7]  # the pivot's quaternion (w, x, y, z) is state[4:8]
        node = {"node_z": float(state[3] / size), "node_pivot_up": float(1.0 - 2.0 * (qx * qx + qy * qy)),
                "node_upright": float(learner.sim.upright(state, learner.start)[0])}
        ends = learner.sim.upright(judged.end_state, learner.start)
        group = len(log)
        for row, x in enumerate(request.x):
            same = np.flatnonzero(np.all(np.isclose(primitives, x), axis=1))
            end = judged.pivot[row, -1, :2] / size
            log.append({"expansion": group, "primitive": int(same[0]) if same.size else -1, "from_start": first,
                        **move(pivot, heading, end, judged.heading[row]), "reason": int(judged.reason[row]),
                        "touched": bool(judged.touched[row]), "end_x": float(end[0]), "end_y": float(end[1]),
                        **node, "end_upright": float(ends[row])})
        try:
            request = job.send(outcome)
        except StopIteration as stop:
            return stop.value


def replan(learner: Learner, settings: dict, robot: str, strategy: str, broken: str, primitives: np.ndarray,
           record: bool):
    """The evaluation's runs again, with its seeds: (results, the rollouts of each run or None)."""
    failure = failures.parse(broken, learner.m)
    test = settings["rrt"].get("turned_over", "pivot")
    logs, jobs = [], []
    for run in range(settings["rrt"]["runs"]):
        rng = np.random.default_rng(run_seed(settings, robot, broken, strategy, run))
        job = grow(learner, primitives, failure, rng, settings)
        if record:
            logs.append([])
            job = recording(job, logs[-1], learner, primitives, test)
        jobs.append(job)
    return lockstep.run(learner, jobs), logs or None


def runs_row(trials: pd.DataFrame, details: dict, obstacle: dict, names: list[str]) -> tuple[dict, dict]:
    """What the stored runs of one robot and strategy say (no simulation); and each primitive's
    share of the plans' steps (%, "random" for random CPG settings)."""
    reached = trials["reached_at"].dropna()
    missed = trials[~trials["success"].astype(bool)]
    ends = [plan["steps"][-1]["pivot"] if plan["steps"] else details["tree"]["pivot"][0]
            for plan in details["plans"] if not plan["success"]]
    sides = [wall_side(end, obstacle) for end in ends]  # the missed runs' nodes closest to the goal
    first, later, used = [], [], []
    origin = details["tree"]["pivot"][0]  # the start's pivot (run 0's root; every run starts there)
    for plan in details["plans"]:
        pivots = [origin] + [step["pivot"] for step in plan["steps"]]
        for k, step in enumerate(plan["steps"]):
            (first if k == 0 else later).append(float(np.hypot(*np.subtract(pivots[k + 1], pivots[k]))))
            used.append(step["primitive"])
    row = {"runs": len(trials), "sratio": 100.0 * trials["success"].astype(bool).mean(),
           "sratio_extended": 100.0 * len(reached) / len(trials),
           "median_reached_at": float(reached.median()) if len(reached) else np.nan,
           "closest_missed": float(missed["closest"].median()) if len(missed) else np.nan,
           **{f"missed_{side}": sides.count(side) for side in SIDES},
           "plan_steps": float(np.median([len(plan["steps"]) for plan in details["plans"]])),
           "step_first": float(np.median(first)), "step_later": float(np.median(later)) if later else np.nan}
    shares = {name: 100.0 * used.count(name) / max(len(used), 1) for name in names + ["random"]}
    return row, shares


def primitive_rows(details: dict, heading: float) -> list[dict]:
    """Each primitive as executed from the start (the evaluation JSON's `primitives`)."""
    rows = []
    for p in details["primitives"]:
        start, end = p["trajectory"][0], [p["end_pose"]["x"], p["end_pose"]["y"]]
        rows.append({"primitive": p["name"], "dd": p["cost"] if p["cost"] is not None else np.nan,
                     "feasible": p["feasible"], **{f"rest_{k}": v for k, v in move(start, heading, end,
                                                                                   p["end_pose"]["yaw"]).items()},
                     "rest_z": p["end_pose"]["z"]})
    return rows


def rollout_stats(log: pd.DataFrame) -> dict:
    """Rollouts of one primitive (from the start, or from later nodes): how many, % infeasible by
    reason, the feasible ones' median length, mean direction with its resultant and median |turn|,
    and the median pivot height, pivot up axis and uprightness of the nodes they started from."""
    ok = log[log.reason == 0]
    direction, resultant = circular(ok.direction) if len(ok) else (np.nan, np.nan)
    return {"rollouts": len(log), "turned_over": 100.0 * (log.reason == TURNED_OVER).mean(),
            "touched_wall": 100.0 * (log.reason == TOUCHED_OBSTACLE).mean(),
            "diverged": 100.0 * (log.reason == DIVERGED).mean(),
            "length": float(ok.length.median()) if len(ok) else np.nan, "direction": direction,
            "resultant": resultant, "turn": float(ok.turn.abs().median()) if len(ok) else np.nan,
            "node_z": float(log.node_z.median()), "node_pivot_up": float(log.node_pivot_up.median()),
            "node_upright": float(log.node_upright.median())}


def later_hulls(log: pd.DataFrame, k: int) -> tuple[float, float]:
    """The hull of the k primitives' feasible end points where all k were rolled out from one node
    in one request (a node's first expansion without random settings): from the start (the median
    over the runs: the same rollouts), and the median over later nodes. `log`: every run's
    rollouts (recording()), with a `run` column."""
    start, later = [], []
    for (_, _, first), group in log.groupby(["run", "expansion", "from_start"]):
        if sorted(group.primitive) != list(range(k)):
            continue
        ok = group[group.reason == 0]
        area = hull_area(ok[["end_x", "end_y"]].to_numpy())
        (start if first else later).append(area)
    return tuple(float(np.median(areas)) if areas else np.nan for areas in (start, later))


def first_behind(results, obstacle: dict) -> np.ndarray:
    """Per run, the index of its tree's first node behind the wall (the tree grows a node an
    iteration but for idle ones, so about the iteration it got there); NaN where none is, by K_max."""
    out = []
    for result in results:
        nodes = [k for k, p in enumerate(result.tree.pivots) if wall_side(p, obstacle) == "behind"]
        out.append(nodes[0] if nodes else np.nan)
    return np.array(out, dtype=float)


def markdown(table: pd.DataFrame) -> str:
    """A table as Markdown, numbers to 3 significant digits, empty where missing."""
    def cell(v):
        if isinstance(v, (float, np.floating)):
            return "" if np.isnan(v) else f"{v:.3g}"
        return str(v)
    lines = ["| " + " | ".join(map(str, table.columns)) + " |", "|" + " --- |" * len(table.columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join(lines)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("work", type=Path, help="the study's working directory (results/trials/... under it)")
    ap.add_argument("--robots", nargs="+", required=True)
    ap.add_argument("--strategies", nargs="+", default=["r", "m"])
    ap.add_argument("--broken", default="none")
    ap.add_argument("--configfile", nargs="+", default=[])
    ap.add_argument("--scenario", metavar="COMPARISON/NAME",
                    help="a scenario of the study (results/comparisons/COMPARISON/NAME/; a bare NAME: the layout "
                         "before, results/scenarios/NAME/), with the settings it recorded in its study.json (then "
                         "--configfile is not read)")
    ap.add_argument("--simulate", action="store_true", help="run the planner again, recording its rollouts")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", help="also write OUT_runs.csv and OUT_primitives.csv")
    ap.add_argument("--rollouts", help="with --simulate, also write every recorded rollout here (CSV)")
    args = ap.parse_args(argv)
    if args.scenario:
        root = f"{args.work}/{COMPARISON_ROOT if '/' in args.scenario else LEGACY_SCENARIO_ROOT}{args.scenario}/"
        if not Path(root, "study.json").is_file():
            sys.exit(f"explain_runs: {root}: no scenario {args.scenario!r} there (no study.json)")
        config = read_json(Path(root, "study.json"))["config"]
    else:
        config = load(Path(__file__).resolve().parents[1], *args.configfile)
        root = f"{args.work}/results/"
    wall = config["scene"]["obstacles"][0]
    k_max = config["rrt"]["k_max"]
    at_k_max = {**config, "rrt": {**config["rrt"], "k_extended": k_max}}
    runs, prims, everything = [], [], []
    for robot in args.robots:
        scene = floor = None
        if args.simulate:
            scene = Learner.open(PATHS["scene"].format(root=root, robot=robot), config, args.threads)
            floor = Learner.open(PATHS["model"].format(root=root, robot=robot), config, args.threads)
        for strategy in args.strategies:
            trials = pd.read_csv(PATHS["evaluate"].format(root=root, robot=robot, broken=args.broken,
                                                          strategy=strategy))
            details = read_json(Path(PATHS["evaluate"].format(root=root, robot=robot, broken=args.broken,
                                                              strategy=strategy)).with_suffix(".json"))
            names = [p["name"] for p in details["primitives"]]
            key = {"robot": robot, "strategy": strategy}
            found, shares = runs_row(trials, details, wall, names)
            row = {**key, **found}
            rows = [{**key, **r, "plan_share": shares[r["primitive"]]}
                    for r in primitive_rows(details, np.radians(config["scene"]["start"]["yaw"]))]
            rows.append({**key, "primitive": "random", "plan_share": shares["random"]})
            if args.simulate:
                file = PATHS[KIND[strategy]].format(root=root, robot=robot, broken=args.broken)
                x = parameters(read_json(file, "primitives"), scene.m)
                results, logs = replan(scene, at_k_max, robot, strategy, args.broken, x, record=True)
                open_results, _ = replan(floor, config, robot, strategy, args.broken, x, record=False)
                same = ([(r.success, r.iterations) for r in results]
                        == list(zip(trials["success"].astype(bool), trials["iterations"])))
                log = pd.concat([pd.DataFrame(one).assign(run=n) for n, one in enumerate(logs)], ignore_index=True)
                everything.append(log.assign(**key))
                behind = [sum(wall_side(p, wall) == "behind" for p in r.tree.pivots) for r in results]
                passed, open_passed = first_behind(results, wall), first_behind(open_results, wall)
                hull_start, hull_later = later_hulls(log, len(x))
                row.update({"replayed_as_stored": same, "rollouts": len(log),
                            "infeasible": 100.0 * (log.reason != 0).mean(),
                            "turned_over": 100.0 * (log.reason == TURNED_OVER).mean(),
                            "touched_wall": 100.0 * (log.reason == TOUCHED_OBSTACLE).mean(),
                            "median_nodes_behind": float(np.median(behind)),
                            "passed": int(np.isfinite(passed).sum()), "passed_at": float(np.nanmedian(passed)),
                            "open_passed": int(np.isfinite(open_passed).sum()),
                            "open_passed_at": float(np.nanmedian(open_passed)),
                            "hull_start": hull_start, "hull_later": hull_later,
                            "open_sratio": 100.0 * np.mean([r.success for r in open_results]),
                            "open_sratio_extended": 100.0 * np.mean([r.reached_at is not None for r in open_results])})
                for k, r in enumerate(rows):  # the primitives in order, then random settings (-1)
                    mine = log[log.primitive == (k if k < len(names) else -1)]
                    for where, part in (("start", mine[mine.from_start]), ("later", mine[~mine.from_start])):
                        r.update({f"{where}_{name}": v for name, v in rollout_stats(part).items()})
            mine = [r for r in rows if r["primitive"] != "random"]
            row["gap_rest"] = largest_gap([r["rest_direction"] for r in mine])
            if args.simulate:
                row["gap_later"] = largest_gap([r["later_direction"] for r in mine if np.isfinite(r["later_direction"])])
            runs.append(row)
            prims.extend(rows)
    runs, prims = pd.DataFrame(runs), pd.DataFrame(prims)
    print(f"## Runs (K_max {k_max}, k_extended {k_extended(config['rrt'])}; wall at x {wall['x']} "
          f"± {wall['length'] / 2}, y ± {wall['width'] / 2})\n")
    print(markdown(runs) + "\n\n## Primitives\n\n" + markdown(prims))
    if args.out:
        runs.to_csv(f"{args.out}_runs.csv", index=False, float_format="%.4g")
        prims.to_csv(f"{args.out}_primitives.csv", index=False, float_format="%.4g")
    if args.rollouts and everything:
        pd.concat(everything, ignore_index=True).to_csv(args.rollouts, index=False, float_format="%.5g")


if __name__ == "__main__":
    main()
