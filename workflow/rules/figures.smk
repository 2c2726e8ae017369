# Stage 4: s-ratio tables, the paper's figures, and what the report shows.
FIG11 = {robot: broken for robot, broken in config["figures"]["fig11"].items() if robot in STUDY}
FIGURE_CODE = code_hash("figures")
EXAMPLES = [(robot, broken) for robot, sets in config["rrt"]["examples"].items() if robot in STUDY for broken in sets]


def caption(name):
    return os.path.join(workflow.basedir, "workflow/report", f"{name}.rst")


rule tables:
    input:
        trials=per_set("results/trials/{robot}/{strategy}/{broken}.csv"),
        details=per_set("results/trials/{robot}/{strategy}/{broken}.json"),
    params:
        code=code_hash("sratio"),
    output:
        sratio=report("results/tables/sratio.csv", caption=caption("sratio"), category="Tables"),
        summary=report("results/tables/summary.csv", caption=caption("summary"), category="Tables"),
        fig10="results/tables/fig10.csv",
        speed="results/tables/speed.csv",
        trials="results/tables/trials.csv",
    log:
        "results/logs/tables.log",
    shell:
        "{PY} -m modexp tables --trials {input.trials} --details {input.details}"
        " --out-dir results/tables > {log} 2>&1"


rule fig07:
    input:
        [str(robot_path(config, robot)) for robot in MODELLED],
    output:
        png=report("results/figures/fig07.png", caption=caption("fig07"), category="Figures"),
        pdf="results/figures/fig07.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "results/logs/fig07.log",
    shell:
        "{PY} -m modexp figure fig07 --robots {input} --out {output.png} > {log} 2>&1"


rule fig08:
    input:
        lambda w: [f"results/trials/{w.robot}/{s}/{w.broken}.json" for s in ("r", "a", "m")],
    output:
        png=report("results/figures/fig08_{robot}_{broken}.png", caption=caption("fig08"), category="Figures"),
        pdf="results/figures/fig08_{robot}_{broken}.pdf",
    params:
        settings=lambda wildcards: settings("scene", "rrt"),
        code=FIGURE_CODE,
    log:
        "results/logs/fig08_{robot}_{broken}.log",
    shell:
        "{PY} -m modexp figure fig08 --details {input} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --settings {params.settings:q} --out {output.png} > {log} 2>&1"


rule fig09:
    input:
        "results/tables/speed.csv",
    output:
        png=report("results/figures/fig09.png", caption=caption("fig09"), category="Figures"),
        pdf="results/figures/fig09.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "results/logs/fig09.log",
    shell:
        "{PY} -m modexp figure fig09 --table {input} --out {output.png} > {log} 2>&1"


rule fig10:
    input:
        "results/tables/fig10.csv",
    output:
        png=report("results/figures/fig10.png", caption=caption("fig10"), category="Figures"),
        pdf="results/figures/fig10.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "results/logs/fig10.log",
    shell:
        "{PY} -m modexp figure fig10 --table {input} --out {output.png} > {log} 2>&1"


def fig11_inputs(wildcards):
    files = []
    for robot, broken in FIG11.items():
        files += [f"results/primitives/{robot}/predefined.json",
                  f"results/primitives/{robot}/executed/r/{broken}.json",
                  f"results/primitives/{robot}/adapted/{broken}.json",
                  f"results/primitives/{robot}/taskbased/{broken}.json"]
    return files


rule fig11:
    input:
        primitives=fig11_inputs,
        robots=[str(robot_path(config, robot)) for robot in FIG11],
    output:
        png=report("results/figures/fig11.png", caption=caption("fig11"), category="Figures"),
        pdf="results/figures/fig11.pdf",
    params:
        sets=" ".join(FIG11.values()),
        code=FIGURE_CODE,
    log:
        "results/logs/fig11.log",
    shell:
        "{PY} -m modexp figure fig11 --robots {input.robots} --sets {params.sets} --primitives {input.primitives}"
        " --out {output.png} > {log} 2>&1"


def convergence_inputs(wildcards):
    """Per study robot: the healthy robot's predefined and task-based learning, then the first
    `figures.convergence` failing sets' adapted and task-based learning."""
    files = []
    for robot in STUDY:
        failing = [b for b in SETS[robot] if b != "none"][: config["figures"]["convergence"]]
        files += [f"results/primitives/{robot}/predefined.json", f"results/primitives/{robot}/taskbased/none.json"]
        for broken in failing:
            files += [f"results/primitives/{robot}/adapted/{broken}.json",
                      f"results/primitives/{robot}/taskbased/{broken}.json"]
    return files


rule convergence:
    input:
        convergence_inputs,
    output:
        png=report("results/figures/convergence.png", caption=caption("convergence"), category="Supplementary"),
        pdf="results/figures/convergence.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "results/logs/convergence.log",
    shell:
        "{PY} -m modexp figure convergence --primitives {input} --out {output.png} > {log} 2>&1"


rule figures:
    input:
        "results/figures/fig07.png",
        [f"results/figures/fig08_{robot}_{broken}.png" for robot, broken in EXAMPLES],
        "results/figures/fig09.png",
        "results/figures/fig10.png",
        "results/figures/fig11.png" if FIG11 else [],
        "results/figures/convergence.png",
