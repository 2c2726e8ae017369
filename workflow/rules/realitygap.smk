# Stage 5: Fig. 12, learning on the "physical" robot (paper Sec. V-B), a perturbed simulation.
# the physical robot runs on the open floor from the scene's start: the obstacles are not read;
# stored by its key (study.STUDY_STAGES) and shown in results/tables/ (view_realitygap).
# The supplement's long run (reality.supplement trials) is built with Fig. 12 only when the config asks for it.
REALITY_ROBOT = robot_files(lambda wildcards: [config["reality"]["robot"]])
FIG12_SUPPLEMENT = ["results/figures/fig12_supplement.png"] if config["reality"]["supplement"] else []


rule realitygap:
    output:
        "results/store/{key}/tables/fig12.csv",
    params:
        **REALITY_ROBOT,
        settings=study.stage_settings(config, "realitygap"),
        version=stage_version("realitygap"),
        software=SOFTWARE,
    threads: config["threads"]
    log:
        "results/store/{key}/logs/realitygap.log",
    benchmark:
        "results/store/{key}/benchmarks/realitygap.tsv"
    shell:
        "modexp realitygap --robot {params.robot_files} --settings {params.settings:q} --threads {threads}"
        " --out {output} 2> {log}"


rule realitygap_supplement:
    output:
        "results/store/{key}/tables/fig12_supplement.csv",
    params:
        **REALITY_ROBOT,
        settings=study.stage_settings(config, "supplement"),
        version=stage_version("supplement"),
        software=SOFTWARE,
    threads: config["threads"]
    log:
        "results/store/{key}/logs/realitygap_supplement.log",
    benchmark:
        "results/store/{key}/benchmarks/realitygap_supplement.tsv"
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
