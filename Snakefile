# modexp: the study "Automatic learning of motion primitives for modular robots" as a workflow.
# Each stage is one file in workflow/rules; every rule is thin and calls the modexp package.
# Targets: all (default), models, learn, trials, tables, figures, results/figures/fig12.png,
# scenarios, morphology; see docs/running.md for partial runs, docs/scenarios.md for scenarios
# and docs/morphology.md for the random robots. `videos`
# (workflow/rules/render.smk) is not part of `all`: it needs an OpenGL backend, and the study must
# run on a machine without one.
import sys

from snakemake.utils import min_version

min_version("9.0")
sys.path.insert(0, os.path.join(workflow.basedir, "src"))  # the checkout's package, the one the rules run


configfile: os.path.join(workflow.basedir, "config/config.yaml")


include: "workflow/rules/common.smk"


wildcard_constraints:
    root=ROOT,
    key=f"[0-9a-f]{{{study.KEY_LENGTH}}}",
    robot="[a-z0-9_]+",
    broken="none|[0-9]+(-[0-9]+)*",
    strategy="|".join(KIND),

include: "workflow/rules/model.smk"
include: "workflow/rules/learn.smk"
include: "workflow/rules/evaluate.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/scenarios.smk"
include: "workflow/rules/morphology.smk"
include: "workflow/rules/realitygap.smk"
include: "workflow/rules/fig13.smk"
include: "workflow/rules/render.smk"
include: "workflow/rules/published.smk"


report: "workflow/report/workflow.rst"


# Light rules run inside the main Snakemake process, also on a cluster: only the learning and
# evaluation stages are worth a job of their own.
localrules:
    all,
    morphology_robot,
    models,
    model,
    scene,
    learn,
    trials,
    execute,
    sratio,
    tables,
    study_record,
    figures,
    fig07,
    fig08,
    fig09,
    fig10,
    fig10_budget,
    fig11,
    convergence,
    fig12,
    compare,
    scenarios,
    morphology_summary,
    morphology_gallery,
    morphology,
    # the videos too: a cluster's compute nodes seldom have the system's OpenGL libraries
    render_plan,
    render_fig11,
    videos,


rule all:
    default_target: True
    input:
        rules.models.input,
        rules.learn.input,
        rules.trials.input,
        views(study.PLAIN, ("execute",)),
        rules.tables.input,
        "results/study.json",
        rules.figures.input,
        rules.fig12.output.png,
        rules.fig13.output.png if FIG13_CASES else [],
        # the stored whole-study stages' tables, so that a deleted view comes back
        [f for stage in ("realitygap", *(("supplement",) if config["reality"]["supplement"] else ()),
                         *(("fig13",) if FIG13_CASES else ())) for f in study.beside(study.shown(study.PLAIN, stage, ""), stage)],
        rules.scenarios.input if SCENARIOS else [],
