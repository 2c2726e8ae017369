"""Command line of the study's stages; the Snakemake rules call these.

Every stage takes the config sections it needs as one JSON string (--settings), which is
what Snakemake passes as the rule's params, so changing a stage's parameters reruns only
that stage and what follows it.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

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
    if args.schematic:
        with atomic_path(args.schematic) as tmp:
            schematic.save(robot, tmp)


def _logging() -> None:
    import logging

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s", stream=sys.stderr, force=True)


def _open(args):
    """The stage's learner (model in simulation) and its shard's failure sets, from the
    common arguments; each set's output files are named in the same order as the sets."""
    from . import failure as failures
    from .io import RECOVER, InputError
    from .primitive import Learner

    _logging()
    settings = _settings(args.settings)
    try:
        learner = Learner.open(args.model, settings, args.threads)
    except ValueError as err:  # MuJoCo's "XML Error" / parse error of a broken model file
        if not Path(args.model).is_file():
            raise OSError(f"{args.model}: no such model file") from None
        raise InputError(f"{args.model}: not a MuJoCo model ({' '.join(str(err).split())}); {RECOVER}") from None
    sets = [failures.parse(name, learner.m) for name in args.broken]
    for option in ("out", "details", "primitives"):
        given = getattr(args, option, None)
        if given is not None and len(given) != len(sets) and not (option == "primitives" and len(given) == 1):
            raise ValueError(f"--{option} names {len(given)} files for {len(sets)} failure sets (--broken)")
    return learner, sets


def _learn(args, kind: str) -> None:
    from . import lockstep
    from .io import write_json
    from .primitive import parameters, predefined_job, seed_for, taskbased_job

    learner, sets = _open(args)
    settings = learner.settings
    start = parameters(_primitives(args.start, learner)) if kind == "adapted" else None
    seeds = [seed_for(settings["seed"], args.robot, failure.name, kind) for failure in sets]
    if kind == "taskbased":
        jobs = [taskbased_job(learner, failure, seed) for failure, seed in zip(sets, seeds)]
    else:
        jobs = [predefined_job(learner, failure, seed, start) for failure, seed in zip(sets, seeds)]
    results = lockstep.run(learner, jobs)
    learner.sim.close()
    for result, seed, out in zip(results, seeds, args.out):
        if kind == "adapted":
            result["kind"] = "adapted"
        result.update(robot=args.robot, seed={"study": settings["seed"], "spawn_key": list(seed.spawn_key)})
        write_json(out, result)


def _primitives(path, learner) -> dict:
    """A checked primitives file whose x^p fit the robot; refused with its name otherwise."""
    from .io import RECOVER, InputError, read_json
    from .primitive import parameters

    primitives = read_json(path, "primitives")
    try:
        parameters(primitives, learner.m)
    except ValueError as err:
        raise InputError(f"{path}: {err}; {RECOVER}") from None
    return primitives


def _shard_primitives(args, learner, sets) -> list[dict]:
    """Each failure set's primitives: its own file, or the one file of all (strategy r)."""
    files = args.primitives * len(sets) if len(args.primitives) == 1 else args.primitives
    return [_primitives(path, learner) for path in files]


def cmd_evaluate(args) -> None:
    from .evaluation import evaluate, execute
    from .io import atomic_path, write_json

    learner, sets = _open(args)
    primitives = _shard_primitives(args, learner, sets)
    results = evaluate(learner, args.robot, args.strategy, list(zip(sets, primitives)))
    for failure, chosen, (trials, plans, tree), out, details in zip(sets, primitives, results, args.out, args.details):
        write_json(details, {"robot": args.robot, "strategy": args.strategy, "broken": failure.name,
                             "primitives": execute(learner, chosen, failure), "plans": plans, "tree": tree})
        with atomic_path(out) as tmp:
            trials.to_csv(tmp, index=False)
        print(f"{args.robot} {args.strategy} {failure.name}: s-ratio {100 * trials.success.mean():.0f} %",
              file=sys.stderr)
    learner.sim.close()


def cmd_execute(args) -> None:
    from .evaluation import execute
    from .io import write_json

    learner, sets = _open(args)
    for failure, primitives, out in zip(sets, _shard_primitives(args, learner, sets), args.out):
        write_json(out, {"robot": args.robot, "strategy": args.strategy, "broken": failure.name,
                         "primitives": execute(learner, primitives, failure)})
    learner.sim.close()


def cmd_tables(args) -> None:
    import pandas as pd

    from . import evidence, sratio
    from .evaluation import TRIAL_COLUMNS
    from .io import atomic_path, read_json, read_table
    from .rrt_mp import k_extended

    trials = pd.concat([read_table(path, TRIAL_COLUMNS) for path in args.trials], ignore_index=True)
    table = sratio.sratio(trials)
    details = [read_json(path, "trials") for path in args.details]
    speed = sratio.speeds(details)
    rrt = _settings(args.settings)["rrt"]
    k_max, k_ext = rrt["k_max"], k_extended(rrt)
    summary = sratio.summary(table, speed, trials, sratio.edge_lengths(details))
    tables = {"sratio": table, "summary": summary, "fig10": sratio.curve(table), "speed": speed,
              "trials": trials, "budget": sratio.budget(trials, k_max, k_ext)}
    sets = evidence.per_set(table, speed)
    tables |= {"rates": evidence.rates(sets), "paired": evidence.paired(sets),
               "survival": evidence.survival(trials, k_max, k_ext), "hull": evidence.hulls(details, table)}
    for name, frame in tables.items():
        with atomic_path(f"{args.out_dir}/{name}.csv") as tmp:
            frame.to_csv(tmp, index=False, float_format="%.6g")


def cmd_figure(args) -> None:
    from . import figures
    from .io import read_json, read_table

    if args.name == "fig07":
        figures.fig07_gallery({path: load_robot(path) for path in args.robots}, args.out)
    elif args.name == "fig08":
        details = [read_json(p, "trials") for p in args.details]
        trees = {d["strategy"]: d["tree"] for d in details}
        settings = _settings(args.settings)
        figures.fig08_trees(trees, args.robot, args.broken, settings["scene"], settings["rrt"]["d_goal"], args.out)
    elif args.name == "fig09":
        figures.fig09_speed(read_table(args.table, ["robot", "strategy", "level", "speed"]), args.out)
    elif args.name == "fig10":
        figures.fig10_curves(read_table(args.table, ["robot", "level", "strategy", "threshold", "percent"]), args.out)
    elif args.name == "fig10_budget":
        figures.fig10_budget(read_table(args.table, ["robot", "level", "broken", "strategy", "k", "sratio"]),
                             _settings(args.settings)["rrt"]["k_max"], args.out)
    elif args.name == "fig11":
        if not len(args.robots) == len(args.sets) == len(args.primitives) // 4 or len(args.primitives) % 4:
            raise ValueError("fig11 needs, per robot, one failure set and four primitives files")
        files = iter(args.primitives)  # per row: healthy predefined, r executed, adapted, task-based
        rows = []
        for robot_path, broken in zip(args.robots, args.sets):
            panels = {key: read_json(next(files), schema)["primitives"]
                      for key, schema in (("healthy", "primitives"), ("r", "executed"), ("a", "primitives"),
                                          ("m", "primitives"))}
            rows.append(dict(panels, robot=load_robot(robot_path), broken=broken))
        figures.fig11_primitives(rows, args.out)
    elif args.name == "fig12":
        figures.fig12_reality(read_table(args.table, ["run", "seed", "iteration", "evaluations", "robot_minutes",
                                                      "best_cm"]), args.out)
    elif args.name == "fig13":
        if len(args.details) != 1:
            raise ValueError("fig13 needs one --details file, the paths JSON of `modexp fig13`")
        figures.fig13_execution(read_table(args.table, ["case", "gap", "mode", "success", "planned_success"]),
                                read_json(args.details[0]), args.out)
    elif args.name == "survival":
        figures.survival(read_table(args.table, ["robot", "level", "strategy", "k", "percent", "low", "high"]),
                         _settings(args.settings)["rrt"]["k_max"], args.out)
    elif args.name == "hull":
        figures.hull_sratio(read_table(args.table, ["robot", "level", "broken", "strategy", "hull", "sratio"]), args.out)
    elif args.name == "convergence":
        figures.convergence([read_json(path, "primitives") for path in args.primitives], args.out)


def cmd_record(args) -> None:
    """The config and software a study ran with, beside its results (the report reads it)."""
    from .io import write_text

    record = {"config": _settings(args.config), "software": _settings(args.software)}
    write_text(args.out, json.dumps(record, indent=1, sort_keys=True) + "\n")


def cmd_compare(args) -> None:
    from . import evidence, figures, morphology
    from .io import atomic_path, read_table
    from .study import compare

    if not len(args.names) == len(args.summaries) == len(args.sratio) == len(args.speed):
        raise ValueError(f"--names names {len(args.names)} scenarios for {len(args.summaries)} summaries,"
                         f" {len(args.sratio)} s-ratio and {len(args.speed)} speed tables")
    table = compare({name: read_table(path, ["robot", "level", "strategy", "share_100"])
                     for name, path in zip(args.names, args.summaries)})
    # random shapes pooled (morphology.pooled): chained against rest is paired by shape
    sets = {name: morphology.pooled(evidence.per_set(read_table(sratio, ["robot", "level", "broken", "strategy", "runs", "successes"]),
                                   read_table(speed, ["robot", "level", "broken", "strategy", "speed"])))
            for name, sratio, speed in zip(args.names, args.sratio, args.speed)}
    for frame, out in ((table, args.out), (evidence.across(sets), args.paired), (evidence.spread(sets), args.spread)):
        with atomic_path(out) as tmp:
            frame.to_csv(tmp, index=False, float_format="%.6g")
    figures.comparison(table, args.figure)


def cmd_morphology(args) -> None:
    """The morphology study's summary (one row per healthy robot and strategy) and its figure."""
    from . import figures, morphology
    from .io import atomic_path, read_json, read_table

    robots = {Path(path).stem: load_robot(path) for path in args.robots}  # by the study's name, the file's
    details = [read_json(path, "trials") for path in args.details]
    unknown = sorted({d["robot"] for d in details} - set(robots))
    if unknown:
        raise ValueError(f"--details of robots {unknown} without their files in --robots")
    sratio = read_table(args.sratio, ["robot", "strategy", "level", "broken", "runs", "successes", "sratio",
                                      "mean_iterations"])
    table = morphology.summary(sratio, details, robots)
    generated = [name for name in robots if morphology.is_generated(name)]
    for frame, out in ((table, args.out), (morphology.paired(sratio, details, generated), args.paired)):
        with atomic_path(out) as tmp:
            frame.to_csv(tmp, index=False, float_format="%.6g")
    figures.morphology(table, args.figure)


def cmd_realitygap(args) -> None:
    from .io import atomic_path
    from .realitygap import experiment, supplement_settings

    _logging()
    settings = _settings(args.settings)
    if args.supplement:
        if not settings["reality"]["supplement"]:
            raise ValueError("--supplement needs reality.supplement > 0 (its trials)")
        settings = supplement_settings(settings)
    table = experiment(load_robot(args.robot), settings, args.threads)
    with atomic_path(args.out) as tmp:
        table.to_csv(tmp, index=False, float_format="%.6g")


def cmd_fig13(args) -> None:
    """Fig. 13: the cases' plans on the physical robots; every output is written once all ran."""
    from .config import KIND
    from .fig13 import cases, experiment
    from .io import InputError, atomic_path, read_json, write_json

    _logging()
    settings = _settings(args.settings)
    found = cases(settings)
    if not len(args.models) == len(args.primitives) == len(found):
        raise ValueError(f"--models names {len(args.models)} and --primitives {len(args.primitives)} files for"
                         f" {len(found)} cases (fig13.cases and the task, in that order)")
    inputs = []
    for case, model, path in zip(found, args.models, args.primitives):
        if not Path(model).is_file():
            raise OSError(f"{model}: no such model file")
        primitives = read_json(path, "primitives")
        made = (primitives.get("robot"), primitives.get("kind"), primitives.get("failure"))
        wanted = (case.robot, KIND[case.strategy], "none" if case.strategy == "r" else case.broken)
        if made != wanted:
            raise InputError(f"{path}: primitives {made[1]} of {made[0]} with failure {made[2]}; case {case.name}"
                             f" plans with {wanted[1]} of {wanted[0]} with failure {wanted[2]}")
        inputs.append((case, model, primitives))
    runs, table, paths, timing = experiment(inputs, settings, args.threads)
    for frame, out in ((table, args.out), (runs, args.runs), (timing, args.planning)):
        with atomic_path(out) as tmp:
            frame.to_csv(tmp, index=False, float_format="%.6g")
    write_json(args.paths, paths)


def _render_settings(args) -> dict:
    """--settings as the rules pass it, or the workflow's config (config/config.yaml in the
    working directory and the --configfile overlays), as a user running it by hand has it."""
    if args.settings is not None:
        return _settings(args.settings)
    from .config import load

    return load(Path.cwd(), *[Path(f).resolve() for f in args.configfile])


def cmd_render(args) -> None:
    """A video of one run's plan; the model defaults to the study's, beside the plan's trials folder."""
    from . import render  # first: it picks MuJoCo's OpenGL backend before anything imports mujoco
    from .io import read_json

    plan = read_json(args.plan, "trials")
    # the study's folder, not the store a trials link points into: the scene has a key of its own
    model = args.model or Path(args.plan).absolute().parents[3] / "scenes" / f"{plan['robot']}.xml"
    if not Path(model).is_file():
        raise OSError(f"{model}: no such model file (give --model)")
    shown = render.plan_video(plan, args.run, model, _render_settings(args), args.out, args.gif, args.html)
    print(f"{args.out}: {shown['frames']} frames, {shown['duration']:.2f} s of plan, replay ends at"
          f" {[round(float(v), 4) for v in shown['end']]}", file=sys.stderr)


def cmd_render_primitives(args) -> None:
    from . import render  # first, as in cmd_render
    from .io import read_json

    files = {"healthy": read_json(args.predefined, "primitives"), "a": read_json(args.adapted, "primitives"),
             "m": read_json(args.taskbased, "primitives")}
    shown = render.primitives_video(args.model, args.broken, files, _render_settings(args), args.out, args.gif,
                                    args.html, args.robot)
    print(f"{args.out}: {shown['frames']} frames", file=sys.stderr)


def cmd_config(args) -> None:
    """Check config files as the workflow reads them, with the file, line or key in one line."""
    from .config import load

    # the workflow's root: the working directory when it is a checkout, else the checkout this
    # package runs from (a study run with -d elsewhere checks its overlays there too)
    root = Path.cwd() if (Path.cwd() / "config/config.yaml").exists() else Path(__file__).resolve().parents[2]
    config = load(root, *[Path(f).resolve() for f in args.files])
    print(f"config OK: robots {config['robots']}, failure levels {config['failures']['levels']}")


def _run_args(p, what: str) -> None:
    p.add_argument("--model", required=True, help="MJCF from the model stage")
    p.add_argument("--robot", required=True, help="robot name (part of the seed)")
    p.add_argument("--broken", nargs="+", default=["none"],
                   help="failure set names (none, 3, 3-7-12): a shard, learned or evaluated in lockstep")
    p.add_argument("--settings", required=True, help=f"JSON: {what}")
    p.add_argument("--threads", type=int, default=1, help="rollout threads")


def _render_options(p) -> None:
    p.add_argument("--out", required=True, help="output MP4")
    p.add_argument("--gif", help="also a small GIF (render.gif)")
    p.add_argument("--html", help="also an HTML page with the MP4 embedded (what the report shows)")
    p.add_argument("--settings", help="JSON: module, cpg, scene, rrt and render sections (default: the config)")
    p.add_argument("--configfile", nargs="*", default=[],
                   help="without --settings: overlays on config/config.yaml of the working directory, e.g. config/smoke.yaml")


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="modexp", description=__doc__.splitlines()[0])
    sub = top.add_subparsers(dest="command", required=True)
    p = sub.add_parser("model", help="robot file -> MJCF on the floor or in the scene, and its schematic")
    p.add_argument("--robot", required=True, help="robot YAML file")
    p.add_argument("--settings", required=True,
                   help="JSON: module, servo, physics sections and scene.start (and scene.obstacles: the robot in the scene)")
    p.add_argument("--xml", required=True, help="output MJCF path")
    p.add_argument("--schematic", help="output PNG path")
    p.set_defaults(func=cmd_model)
    for kind, text in (("predefined", "the predefined primitives (D - d) on a robot"),
                       ("adapted", "the predefined primitives re-optimised with a failure (strategy a)"),
                       ("taskbased", "K task-based primitives learned together with a failure (strategy m)")):
        p = sub.add_parser(kind, help=text)
        _run_args(p, "seed, module, cpg, pso, primitives sections")
        p.add_argument("--out", nargs="+", required=True, help="output JSON per failure set")
        if kind == "adapted":
            p.add_argument("--start", required=True, help="the healthy robot's predefined.json")
        p.set_defaults(func=lambda args, kind=kind: _learn(args, kind))
    for name, text, func in (("evaluate", "RRT-MP runs of one strategy on one failure set", cmd_evaluate),
                             ("execute", "a strategy's primitives once from the start, with the failure", cmd_execute)):
        p = sub.add_parser(name, help=text)
        _run_args(p, "seed, module, cpg, primitives, rrt, scene sections")
        p.add_argument("--strategy", required=True, choices=["r", "a", "m"])
        p.add_argument("--primitives", nargs="+", required=True,
                       help="the strategy's primitives JSON per failure set, or one for all (strategy r)")
        p.add_argument("--out", nargs="+", required=True, help="output CSV (evaluate) or JSON (execute) per failure set")
        if name == "evaluate":
            p.add_argument("--details", nargs="+", required=True,
                           help="output JSON per failure set: plans, run 0's tree, executed primitives")
        p.set_defaults(func=func)
    p = sub.add_parser("realitygap", help="Fig. 12: PSO on the physical robot from scratch and from the simulation's best")
    p.add_argument("--robot", required=True, help="robot YAML file")
    p.add_argument("--settings", required=True, help="JSON: seed, module, servo, physics, cpg, pso, scene, reality sections")
    p.add_argument("--threads", type=int, default=1, help="rollout threads")
    p.add_argument("--out", required=True, help="output CSV (results/tables/fig12.csv)")
    p.add_argument("--supplement", action="store_true",
                   help="the supplement's long run instead: reality.supplement trials, synchronous")
    p.set_defaults(func=cmd_realitygap)
    p = sub.add_parser("fig13", help="Fig. 13: RRT-MP plans on the physical robots, open loop and with replanning")
    p.add_argument("--settings", required=True,
                   help="JSON: seed, module, physics, cpg, primitives, rrt, scene, fig13 sections and reality.perturbation")
    p.add_argument("--models", nargs="+", required=True,
                   help="per case (fig13.cases, then the task) its MJCF: the scene's, the open floor's for the task")
    p.add_argument("--primitives", nargs="+", required=True, help="per case the primitives JSON its strategy plans with")
    p.add_argument("--threads", type=int, default=1, help="rollout threads")
    p.add_argument("--out", required=True, help="output CSV, one row per case, gap and mode (results/tables/fig13.csv)")
    p.add_argument("--runs", required=True, help="output CSV, one row per run (results/tables/fig13_runs.csv)")
    p.add_argument("--paths", required=True, help="output JSON: planned and executed paths (results/tables/fig13_paths.json)")
    p.add_argument("--planning", required=True,
                   help="output CSV of the planning's wall time, machine-dependent (results/benchmarks/fig13_planning.csv)")
    p.set_defaults(func=cmd_fig13)
    p = sub.add_parser("config", help="check config overlays as the workflow would read them (run in the workflow's root)")
    p.add_argument("files", nargs="*", help="overlays on config/config.yaml, in Snakemake's --configfile order")
    p.set_defaults(func=cmd_config)
    p = sub.add_parser("render", help="a video of one saved plan (MP4; optionally a GIF and an HTML page)")
    p.add_argument("plan", help="a trials JSON, results/trials/{robot}/{strategy}/{broken}.json")
    p.add_argument("--run", type=int, default=0, help="which run's plan (default 0, the run Fig. 8 draws)")
    p.add_argument("--model", help="MJCF (default: results/scenes/{robot}.xml beside the plan's results folder)")
    _render_options(p)
    p.set_defaults(func=cmd_render)
    p = sub.add_parser("render-primitives", help="a video of a Fig. 11 row: healthy, r, a and m primitives, 2 x 2")
    p.add_argument("--model", required=True, help="MJCF from the model stage")
    p.add_argument("--robot", default="", help="robot name for the labels")
    p.add_argument("--broken", required=True, help="failure set name: none, 3, 3-7-12")
    p.add_argument("--predefined", required=True, help="the healthy robot's predefined.json (healthy and r)")
    p.add_argument("--adapted", required=True, help="adapted/{broken}.json (a)")
    p.add_argument("--taskbased", required=True, help="taskbased/{broken}.json (m)")
    _render_options(p)
    p.set_defaults(func=cmd_render_primitives)
    p = sub.add_parser("tables", help="s-ratio, summary, Fig. 10 and speed tables from the trials")
    p.add_argument("--trials", nargs="+", required=True, help="trial CSVs of the evaluate stage")
    p.add_argument("--details", nargs="+", required=True, help="their JSON details (executed primitives)")
    p.add_argument("--out-dir", required=True)
    p.add_argument("--settings", required=True, help="JSON with the rrt section (k_max, k_extended: budget.csv)")
    p.set_defaults(func=cmd_tables)
    p = sub.add_parser("record", help="the config and software a study ran with, as JSON beside its results")
    p.add_argument("--config", required=True, help="JSON: the study's config")
    p.add_argument("--software", required=True, help="JSON: package versions")
    p.add_argument("--out", required=True, help="output JSON (results/study.json)")
    p.set_defaults(func=cmd_record)
    p = sub.add_parser("compare", help="scenarios side by side: their summaries in one table and a figure")
    p.add_argument("--summaries", nargs="+", required=True, help="each scenario's tables/summary.csv")
    p.add_argument("--names", nargs="+", required=True, help="the scenarios' names, in the same order")
    p.add_argument("--sratio", nargs="+", required=True, help="each scenario's tables/sratio.csv, in the same order")
    p.add_argument("--speed", nargs="+", required=True, help="each scenario's tables/speed.csv, in the same order")
    p.add_argument("--out", required=True, help="output CSV (results/comparisons/NAME/summary.csv)")
    p.add_argument("--paired", required=True, help="output CSV of the paired comparisons (results/comparisons/NAME/paired.csv)")
    p.add_argument("--spread", required=True, help="output CSV of each comparison's spread over the scenarios"
                   " (results/comparisons/NAME/spread.csv)")
    p.add_argument("--figure", required=True, help="output PNG (a PDF is written beside it)")
    p.set_defaults(func=cmd_compare)
    p = sub.add_parser("morphology", help="the morphology study's summary of the healthy robots, and its figure")
    p.add_argument("--sratio", required=True, help="the morphology study's tables/sratio.csv")
    p.add_argument("--details", nargs="+", required=True, help="the healthy robots' trials JSONs, per robot and strategy")
    p.add_argument("--robots", nargs="+", required=True, help="their robot files")
    p.add_argument("--out", required=True, help="output CSV (results/morphology/summary.csv)")
    p.add_argument("--paired", required=True, help="output CSV of m against r (results/morphology/paired.csv)")
    p.add_argument("--figure", required=True, help="output PNG (a PDF is written beside it)")
    p.set_defaults(func=cmd_morphology)
    p = sub.add_parser("figure", help="one of the paper's figures")
    p.add_argument("name", choices=["fig07", "fig08", "fig09", "fig10", "fig10_budget", "fig11", "fig12", "fig13", "convergence",
                                          "survival", "hull"])
    p.add_argument("--out", required=True, help="output PNG (a PDF is written beside it)")
    p.add_argument("--robots", nargs="*", default=[], help="robot files (fig07, fig11)")
    p.add_argument("--sets", nargs="*", default=[], help="failure set per robot (fig11)")
    p.add_argument("--primitives", nargs="*", default=[],
                   help="fig11: per robot, the predefined, executed r, adapted and task-based JSONs;"
                        " convergence: predefined, adapted and task-based JSONs")
    p.add_argument("--details", nargs="*", default=[], help="fig08: the trials JSONs of r, a and m; fig13: its paths JSON")
    p.add_argument("--robot", help="fig08: robot name")
    p.add_argument("--broken", help="fig08: failure set")
    p.add_argument("--settings", default="{}", help="fig08: JSON with the scene and rrt sections; fig10_budget, survival: rrt")
    p.add_argument("--table", help="fig09: speed.csv; fig10: fig10.csv; fig10_budget: budget.csv; fig12: fig12.csv; fig13: fig13.csv;"
                                       " survival: survival.csv; hull: hull.csv")
    p.set_defaults(func=cmd_figure)
    return top


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    try:
        args.func(args)
    except (RobotError, ValueError, OSError) as err:  # ConfigError and InputError are ValueErrors
        print(f"modexp {args.command}: {err}", file=sys.stderr)
        return 2
    except KeyError as err:
        print(f"modexp {args.command}: --settings lacks the config section or key {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
