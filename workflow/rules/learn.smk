# Stage 2: learning the motion primitives with PSO (paper Sec. IV, V-A), one job per robot and
# failure set, on the robot on the open floor. A job's study (the plain one or a scenario) is its
# root; its inputs are where that study finds them (study.Studies: shared between scenarios).


rule predefined:
    input:
        unpack(held(model="model")),
    output:
        "results/store/{key}/primitives/{robot}/predefined.json",
    params:
        settings=stage_settings("predefined"),
        version=stage_version("predefined"),
        software=SOFTWARE,
    threads: config["threads"]
    resources:
        **heavy("predefined"),
    log:
        "results/store/{key}/logs/predefined/{robot}.log",
    benchmark:
        "results/store/{key}/benchmarks/predefined/{robot}.tsv"
    shell:
        "modexp predefined --model {input.model} --robot {wildcards.robot}"
        " --settings {params.settings:q} --threads {threads} --out {output} 2> {log}"


rule adapted:
    input:
        unpack(held(model="model", start="predefined")),
    output:
        "results/store/{key}/primitives/{robot}/adapted/{broken}.json",
    params:
        settings=stage_settings("adapted"),
        version=stage_version("adapted"),
        software=SOFTWARE,
    threads: config["threads"]
    resources:
        **heavy("adapted"),
    log:
        "results/store/{key}/logs/adapted/{robot}/{broken}.log",
    benchmark:
        "results/store/{key}/benchmarks/adapted/{robot}/{broken}.tsv"
    shell:
        "modexp adapted --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --start {input.start} --settings {params.settings:q} --threads {threads} --out {output} 2> {log}"


rule taskbased:
    input:
        unpack(held(model="model")),
    output:
        "results/store/{key}/primitives/{robot}/taskbased/{broken}.json",
    params:
        settings=stage_settings("taskbased"),
        version=stage_version("taskbased"),
        software=SOFTWARE,
    threads: config["threads"]
    resources:
        **heavy("taskbased"),
    log:
        "results/store/{key}/logs/taskbased/{robot}/{broken}.log",
    benchmark:
        "results/store/{key}/benchmarks/taskbased/{robot}/{broken}.tsv"
    shell:
        "modexp taskbased --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --settings {params.settings:q} --threads {threads} --out {output} 2> {log}"


rule learn:
    input:
        views(study.PLAIN, ("predefined", "adapted", "taskbased")),
