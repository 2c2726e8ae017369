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
        code=stage_code("model"),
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
        code=stage_code("scene"),
    log:
        "results/store/{key}/logs/scene/{robot}.log",
    shell:
        "modexp model --robot {params.robot_files} --settings {params.settings:q} --xml {output} > {log} 2>&1"


rule models:
    input:
        views(study.PLAIN, ("model", "scene")),


rule view:
    """A study's stored outputs of one stage shown in its folder, as links into the store."""
    input:
        lambda w: [stored for _, stored in shown(w.root, w.stage)],
    output:
        "{root}stored/{stage}.csv",
    wildcard_constraints:
        stage="|".join(VIEWED),
    log:
        "{root}logs/view/{stage}.log",
    run:
        study.view(shown(wildcards.root, wildcards.stage), output[0])


rule migrate:
    """A study finished in the layout before the store (results under the first study that
    needed them), moved into the store once, recomputing nothing (docs/running.md); a later
    run links each study's folder to it."""
    log:
        "results/logs/migrate.log",
    run:
        moves = [(old, new, legacy_params(root, stage)) for root in STUDIES.configs for stage in VIEWED
                 for (_, new), (_, old) in zip(shown(root, stage), shown(root, stage, STUDIES.legacy_path))]
        moved = study.migrate(moves)
        print(f"migrate: moved {len(moved)} files into {study.STORE}", *moved, sep="\n")
