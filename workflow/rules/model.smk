# Stage 1: robot file -> MuJoCo model of the robot in the scene, and its schematic.
MODEL_PHYSICS = tuple(k for k in config["physics"] if k != "backend")  # the model file is the same on either backend


rule model:
    input:
        robot=robot_file,
    output:
        xml="results/models/{robot}.xml",
        schematic="results/models/{robot}.png",
    params:
        settings=lambda wildcards: settings("module", "servo", scene=("start", "obstacles"), physics=MODEL_PHYSICS),
        code=code_hash("model", "schematic"),
    log:
        "results/logs/model/{robot}.log",
    shell:
        "modexp model --robot {input.robot} --settings {params.settings:q}"
        " --xml {output.xml} --schematic {output.schematic} > {log} 2>&1"


rule models:
    input:
        expand("results/models/{robot}.xml", robot=MODELLED),
        expand("results/models/{robot}.png", robot=MODELLED),
