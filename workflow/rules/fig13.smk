# Stage 6: Fig. 13 (Sec. V), RRT-MP plans executed on the physical robots of Fig. 12 (modexp.fig13),
# open loop and with replanning, against the size of the reality gap (config fig13).
from modexp.config import FIG13_TASK  # not modexp.fig13: reading the workflow simulates nothing

try:
    FIG13_CASES = study.fig13_cases(config)
except ConfigError as err:
    raise WorkflowError(f"config: {err}")
# What it reads: study.STUDY_STAGES["fig13"] (adding a Fig. 8 example, or Fig. 12's budget or
# tau, reruns no Fig. 13); stored by its key and shown in results/tables/ (view_fig13).


# Per case (fig13.cases, the task last) the model it plans in, the scene's (the open floor's for
# the task), and its strategy's primitives: where the plain study finds them, this stage's one lookup.
FIG13_INPUTS = {
    "models": [STUDIES.path(study.PLAIN, "model" if case.scene == FIG13_TASK else "scene", case.robot)
               for case in FIG13_CASES],
    "primitives": [STUDIES.path(study.PLAIN, "primitives", case.robot, case.broken, case.strategy)
                   for case in FIG13_CASES],
}


rule fig13_runs:
    input:
        **FIG13_INPUTS,
    output:
        table="results/store/{key}/tables/fig13.csv",
        runs="results/store/{key}/tables/fig13_runs.csv",
        paths="results/store/{key}/tables/fig13_paths.json",
        planning="results/store/{key}/benchmarks/fig13_planning.csv",
    params:
        settings=study.stage_settings(config, "fig13"),
        version=stage_version("fig13"),
        software=SOFTWARE,
    threads: config["threads"]
    log:
        "results/store/{key}/logs/fig13.log",
    benchmark:
        "results/store/{key}/benchmarks/fig13.tsv"
    shell:
        "modexp fig13 --models {input.models} --primitives {input.primitives} --settings {params.settings:q}"
        " --threads {threads} --out {output.table} --runs {output.runs} --paths {output.paths}"
        " --planning {output.planning} 2> {log}"


rule fig13:
    input:
        table="results/tables/fig13.csv",
        paths="results/tables/fig13_paths.json",
    output:
        png=report("results/figures/fig13.png", caption=caption("fig13"), category="Figures"),
        pdf="results/figures/fig13.pdf",
    params:
        code=FIGURE_CODE,
    log:
        "results/logs/fig13_figure.log",
    shell:
        "modexp figure fig13 --table {input.table} --details {input.paths} --out {output.png} > {log} 2>&1"


localrules:
    fig13,
