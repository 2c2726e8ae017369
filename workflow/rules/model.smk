# Stage 1: robot file -> MuJoCo model of the robot at the start on the open floor (what learning
# reads), its schematic, and the robot in the scene (with the obstacles: what the planner reads).


rule model:
    input:
        ROBOT_INPUT,
    output:
        xml="results/store/{key}/models/{robot}.xml",
        schematic="results/store/{key}/models/{robot}.png",
    params:
        **ROBOT_FILE,
        settings=stage_settings("model"),
        version=stage_version("model"),
    log:
        "results/store/{key}/logs/model/{robot}.log",
    shell:
        "modexp model --robot {params.robot_files} --settings {params.settings:q}"
        " --xml {output.xml} --schematic {output.schematic} > {log} 2>&1"


rule scene:
    input:
        ROBOT_INPUT,
    output:
        "results/store/{key}/scenes/{robot}.xml",
    params:
        **ROBOT_FILE,
        settings=stage_settings("scene"),
        version=stage_version("scene"),
    log:
        "results/store/{key}/logs/scene/{robot}.log",
    shell:
        "modexp model --robot {params.robot_files} --settings {params.settings:q} --xml {output} > {log} 2>&1"


rule models:
    input:
        views(study.PLAIN, ("model", "scene")),


# The study folder's views of the stored stages, one rule a stage, so that any of its files can
# be named on the command line; a view reruns when its stored file is newer or, by a marker
# (view_inputs), when it shows another key than the study computes (docs/store.md).
# The plain study's whole-study stages (Figs 12 and 13) are captioned in the report.
CAPTIONED = {"fig12.csv": "fig12_table", "fig12_supplement.csv": "fig12_supplement_table", "fig13.csv": "fig13_table",
             "fig13_runs.csv": "fig13_runs"}
VIEWS = [(stage, study.beside(study.PATHS[stage], stage)) for stage in VIEWED] + [
    (stage, [report(path, caption=caption(CAPTIONED[os.path.basename(path)]), category="Tables")
             if os.path.basename(path) in CAPTIONED else path
             for path in study.beside(study.shown(study.PLAIN, stage, ""), stage)]) for stage in study.STUDY_STAGES]

for stage, outputs in VIEWS:

    rule:
        name:
            f"view_{stage}"
        input:
            view_inputs(stage),
        output:
            outputs,
        params:
            stage=stage,
        log:
            view_log(outputs[0]),
        localrule: True
        run:
            make_view(params.stage, wildcards, input, log[0])
