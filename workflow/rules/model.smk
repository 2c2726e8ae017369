# Stage 1: robot file -> MuJoCo model of the robot at the start on the open floor (what learning
# reads), its schematic, and the robot in the scene (with the obstacles: what the planner reads).


rule model:
    output:
        xml="{root}models/{robot}.xml",
        schematic="{root}models/{robot}.png",
    params:
        **ROBOT_FILE,
        settings=stage_settings("model"),
        code=stage_code("model"),
    log:
        "{root}logs/model/{robot}.log",
    shell:
        "modexp model --robot {params.robot_files} --settings {params.settings:q}"
        " --xml {output.xml} --schematic {output.schematic} > {log} 2>&1"


rule scene:
    output:
        "{root}scenes/{robot}.xml",
    params:
        **ROBOT_FILE,
        settings=stage_settings("scene"),
        code=stage_code("scene"),
    log:
        "{root}logs/scene/{robot}.log",
    shell:
        "modexp model --robot {params.robot_files} --settings {params.settings:q} --xml {output} > {log} 2>&1"


rule models:
    input:
        expand("results/models/{robot}.xml", robot=MODELLED),
        expand("results/models/{robot}.png", robot=MODELLED),
        expand("results/scenes/{robot}.xml", robot=STUDY),
