# Stage 4: s-ratio tables, the paper's figures, and what the report shows; per study (its root:
# results/ or a scenario's), from the trials wherever that study finds them.
FIGURE_CODE = code_hash("cli:cmd_figure", package=PACKAGE)
TABLES = ("sratio", "summary", "fig10", "speed", "trials", "budget", "rates", "paired", "survival", "hull")


rule sratio:
    """The s-ratio tables of a study (its root), from its trials wherever it finds them."""
    input:
        trials=lambda w: per_set(w.root, "evaluate"),
        details=lambda w: per_set(w.root, "evaluate", details=True),
    params:
        settings=lambda w: study.settings(of(w), parts={"rrt": ("k_max", "k_extended")}),
        code=code_hash("cli:cmd_tables", package=PACKAGE),
        out=lambda w: f"{w.root}tables",
    output:
        sratio=study_report("{root}tables/sratio.csv", "sratio", "Tables"),
        summary=study_report("{root}tables/summary.csv", "summary", "Tables"),
        fig10=study_report("{root}tables/fig10.csv", "fig10_table", "Tables"),
        speed=study_report("{root}tables/speed.csv", "speed", "Tables"),
        trials=study_report("{root}tables/trials.csv", "trials", "Tables"),
        budget=study_report("{root}tables/budget.csv", "budget_table", "Tables"),
        rates=study_report("{root}tables/rates.csv", "rates", "Statistics"),
        paired=study_report("{root}tables/paired.csv", "paired", "Statistics"),
        survival=study_report("{root}tables/survival.csv", "survival_table", "Statistics"),
        hull=study_report("{root}tables/hull.csv", "hull_table", "Statistics"),
    log:
        "{root}logs/tables.log",
    shell:
        "modexp tables --trials {input.trials} --details {input.details}"
        " --settings {params.settings:q} --out-dir {params.out} > {log} 2>&1"


rule study_record:
    """The config and software a study ran with, beside its results: the report describes them."""
    input:
        "{root}tables/sratio.csv",
    output:
        "{root}study.json",
    params:
        # what reruns it: the config but where the robot files lie (their bytes are the models'
        # params); the record itself, with the folders, is a param of the output (not compared)
        settings=lambda w: json.dumps({k: v for k, v in study.recorded(of(w)).items() if k != "robot_dir"}, sort_keys=True),
        config=lambda w, output: json.dumps(study.recorded(of(w)), sort_keys=True),
        software=SOFTWARE,
    log:
        "{root}logs/study_record.log",
    shell:
        "modexp record --config {params.config:q} --software {params.software:q} --out {output} > {log} 2>&1"


rule fig07:
    input:
        robot_inputs(lambda w: study_robots(of(w))),
    output:
        png=study_report("{root}figures/fig07.png", "fig07", "Figures"),
        pdf="{root}figures/fig07.pdf",
    params:
        **robot_files(lambda w: study_robots(of(w))),
        code=FIGURE_CODE,
    log:
        "{root}logs/fig07.log",
    shell:
        "modexp figure fig07 --robots {params.robot_files} --out {output.png} > {log} 2>&1"


rule fig08:
    input:
        lambda w: [details_of(study.shown(w.root, "evaluate", w.robot, w.broken, s)) for s in ("r", "a", "m")],
    output:
        png=study_report("{root}figures/fig08_{robot}_{broken}.png", "fig08", "Figures"),
        pdf="{root}figures/fig08_{robot}_{broken}.pdf",
    params:
        settings=lambda w: study.settings(of(w), ("scene",), {"rrt": None}),  # not the other examples
        code=FIGURE_CODE,
    log:
        "{root}logs/fig08_{robot}_{broken}.log",
    shell:
        "modexp figure fig08 --details {input} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --settings {params.settings:q} --out {output.png} > {log} 2>&1"


rule fig09:
    input:
        "{root}tables/speed.csv",
    output:
        png=study_report("{root}figures/fig09.png", "fig09", "Figures"),
        pdf="{root}figures/fig09.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "{root}logs/fig09.log",
    shell:
        "modexp figure fig09 --table {input} --out {output.png} > {log} 2>&1"


rule fig10:
    input:
        "{root}tables/fig10.csv",
    output:
        png=study_report("{root}figures/fig10.png", "fig10", "Figures"),
        pdf="{root}figures/fig10.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "{root}logs/fig10.log",
    shell:
        "modexp figure fig10 --table {input} --out {output.png} > {log} 2>&1"


rule fig10_budget:
    input:
        "{root}tables/budget.csv",
    output:
        png=study_report("{root}figures/fig10_budget.png", "fig10_budget", "Figures"),
        pdf="{root}figures/fig10_budget.pdf",
    params:
        settings=lambda w: study.settings(of(w), parts={"rrt": ("k_max",)}),
        code=FIGURE_CODE,
    log:
        "{root}logs/fig10_budget.log",
    shell:
        "modexp figure fig10_budget --table {input} --settings {params.settings:q} --out {output.png} > {log} 2>&1"


rule survival:
    input:
        "{root}tables/survival.csv",
    output:
        png=study_report("{root}figures/survival.png", "survival", "Statistics"),
        pdf="{root}figures/survival.pdf",
    params:
        settings=lambda w: study.settings(of(w), parts={"rrt": ("k_max",)}),
        code=FIGURE_CODE,
    log:
        "{root}logs/survival.log",
    shell:
        "modexp figure survival --table {input} --settings {params.settings:q} --out {output.png} > {log} 2>&1"


rule hull:
    input:
        "{root}tables/hull.csv",
    output:
        png=study_report("{root}figures/hull.png", "hull", "Statistics"),
        pdf="{root}figures/hull.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "{root}logs/hull.log",
    shell:
        "modexp figure hull --table {input} --out {output.png} > {log} 2>&1"


rule fig11:
    input:
        primitives=fig11_inputs,
    output:
        png=study_report("{root}figures/fig11.png", "fig11", "Figures"),
        pdf="{root}figures/fig11.pdf",
    params:
        **robot_files(lambda w: list(fig11_rows(w.root))),
        sets=lambda w: " ".join(fig11_rows(w.root).values()),
        code=FIGURE_CODE,
    log:
        "{root}logs/fig11.log",
    shell:
        "modexp figure fig11 --robots {params.robot_files} --sets {params.sets} --primitives {input.primitives}"
        " --out {output.png} > {log} 2>&1"


rule convergence:
    input:
        convergence_inputs,
    output:
        png=study_report("{root}figures/convergence.png", "convergence", "Supplementary"),
        pdf="{root}figures/convergence.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "{root}logs/convergence.log",
    shell:
        "modexp figure convergence --primitives {input} --out {output.png} > {log} 2>&1"


rule tables:
    input:
        [f"results/tables/{name}.csv" for name in TABLES],


rule figures:
    input:
        study_figures(study.PLAIN),
