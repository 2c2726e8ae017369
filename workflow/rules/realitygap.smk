# Stage 5: Fig. 12, learning on the "physical" robot (paper Sec. V-B), a perturbed simulation.
REALITY_SETTINGS = ("seed", "module", "servo", "physics", "cpg", "pso", "scene", "reality")


rule realitygap:
    input:
        robot=str(robot_path(config, config["reality"]["robot"])),
    output:
        report("results/tables/fig12.csv", caption=caption("fig12_table"), category="Tables"),
    params:
        settings=lambda wildcards: settings(*REALITY_SETTINGS),
        code=code_hash("realitygap"),
    threads: config["threads"]
    log:
        "results/logs/realitygap.log",
    benchmark:
        "results/benchmarks/realitygap.tsv"
    shell:
        "modexp realitygap --robot {input.robot} --settings {params.settings:q} --threads {threads}"
        " --out {output} 2> {log}"


rule fig12:
    input:
        "results/tables/fig12.csv",
    output:
        png=report("results/figures/fig12.png", caption=caption("fig12"), category="Figures"),
        pdf="results/figures/fig12.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "results/logs/fig12.log",
    shell:
        "modexp figure fig12 --table {input} --out {output.png} > {log} 2>&1"
