# Stage 5: Fig. 12, learning on the "physical" robot (paper Sec. V-B), a perturbed simulation.
# the physical robot runs on the open floor from the scene's start: the obstacles are not read
REALITY_SETTINGS = ("seed", "module", "servo", "physics", "cpg", "pso", "reality")
# The supplement's long run (reality.supplement trials) is built with Fig. 12 only when the config asks for it.
REALITY_ROBOT = robot_files(lambda wildcards: [config["reality"]["robot"]])
FIG12_SUPPLEMENT = ["results/figures/fig12_supplement.png"] if config["reality"]["supplement"] else []


rule realitygap:
    output:
        report("results/tables/fig12.csv", caption=caption("fig12_table"), category="Tables"),
    params:
        **REALITY_ROBOT,
        settings=lambda wildcards: settings(*REALITY_SETTINGS, scene=("start",)),
        code=code_hash("cli:cmd_realitygap", package=PACKAGE),
    threads: config["threads"]
    log:
        "results/logs/realitygap.log",
    benchmark:
        "results/benchmarks/realitygap.tsv"
    shell:
        "modexp realitygap --robot {params.robot_files} --settings {params.settings:q} --threads {threads}"
        " --out {output} 2> {log}"


rule realitygap_supplement:
    output:
        report("results/tables/fig12_supplement.csv", caption=caption("fig12_supplement_table"), category="Tables"),
    params:
        **REALITY_ROBOT,
        settings=lambda wildcards: settings(*REALITY_SETTINGS, scene=("start",)),
        code=code_hash("cli:cmd_realitygap", package=PACKAGE),
    threads: config["threads"]
    log:
        "results/logs/realitygap_supplement.log",
    benchmark:
        "results/benchmarks/realitygap_supplement.tsv"
    shell:
        "modexp realitygap --supplement --robot {params.robot_files} --settings {params.settings:q} --threads {threads}"
        " --out {output} 2> {log}"


rule fig12_supplement:
    input:
        "results/tables/fig12_supplement.csv",
    output:
        png=report("results/figures/fig12_supplement.png", caption=caption("fig12_supplement"), category="Figures"),
        pdf="results/figures/fig12_supplement.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "results/logs/fig12_supplement.log",
    shell:
        "modexp figure fig12 --table {input} --out {output.png} > {log} 2>&1"


rule fig12:
    input:
        table="results/tables/fig12.csv",
        supplement=FIG12_SUPPLEMENT,  # not read: it makes `all` and this target build the supplement when asked
    output:
        png=report("results/figures/fig12.png", caption=caption("fig12"), category="Figures"),
        pdf="results/figures/fig12.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "results/logs/fig12.log",
    shell:
        "modexp figure fig12 --table {input.table} --out {output.png} > {log} 2>&1"
