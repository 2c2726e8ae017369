# Stage 4: s-ratio tables, the paper's figures, and what the report shows.
FIGURE_CODE = code_hash("figures")


rule tables:
    input:
        trials=per_set("results/trials/{robot}/{strategy}/{broken}.csv"),
        details=per_set("results/trials/{robot}/{strategy}/{broken}.json"),
    params:
        settings=lambda wildcards: settings(rrt=("k_max", "k_extended")),
        code=code_hash("sratio"),
    output:
        sratio=report("results/tables/sratio.csv", caption=caption("sratio"), category="Tables"),
        summary=report("results/tables/summary.csv", caption=caption("summary"), category="Tables"),
        fig10=report("results/tables/fig10.csv", caption=caption("fig10_table"), category="Tables"),
        speed=report("results/tables/speed.csv", caption=caption("speed"), category="Tables"),
        trials=report("results/tables/trials.csv", caption=caption("trials"), category="Tables"),
        budget=report("results/tables/budget.csv", caption=caption("budget_table"), category="Tables"),
    log:
        "results/logs/tables.log",
    shell:
        "modexp tables --trials {input.trials} --details {input.details}"
        " --settings {params.settings:q} --out-dir results/tables > {log} 2>&1"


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
        "modexp figure fig07 --robots {input} --out {output.png} > {log} 2>&1"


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
        "modexp figure fig08 --details {input} --robot {wildcards.robot} --broken {wildcards.broken}"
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
        "modexp figure fig09 --table {input} --out {output.png} > {log} 2>&1"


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
        "modexp figure fig10 --table {input} --out {output.png} > {log} 2>&1"


rule fig10_budget:
    input:
        "results/tables/budget.csv",
    output:
        png=report("results/figures/fig10_budget.png", caption=caption("fig10_budget"), category="Figures"),
        pdf="results/figures/fig10_budget.pdf",
    params:
        settings=lambda wildcards: settings(rrt=("k_max",)),
        code=FIGURE_CODE,
    log:
        "results/logs/fig10_budget.log",
    shell:
        "modexp figure fig10_budget --table {input} --settings {params.settings:q} --out {output.png} > {log} 2>&1"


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
        "modexp figure fig11 --robots {input.robots} --sets {params.sets} --primitives {input.primitives}"
        " --out {output.png} > {log} 2>&1"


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
        "modexp figure convergence --primitives {input} --out {output.png} > {log} 2>&1"


rule figures:
    input:
        "results/figures/fig07.png",
        [f"results/figures/fig08_{robot}_{broken}.png" for robot, broken in EXAMPLES],
        "results/figures/fig09.png",
        "results/figures/fig10.png",
        "results/figures/fig10_budget.png",
        "results/figures/fig11.png" if FIG11 else [],
        "results/figures/convergence.png",
