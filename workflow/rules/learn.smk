# Stage 2: learning the motion primitives with PSO (paper Sec. IV, V-A).
LEARN_SETTINGS = ("seed", "module", "cpg", "pso")
PREDEFINED = {"primitives": ("predefined", "virtual_goal")}  # the task-based keys do not rerun a and r
TASKBASED = {"primitives": ("taskbased", "taskbased_learner")}
LEARN_CODE = code_hash("primitive")


rule predefined:
    input:
        model="results/models/{robot}.xml",
    output:
        "results/primitives/{robot}/predefined.json",
    params:
        settings=lambda wildcards: settings(*LEARN_SETTINGS, **BACKEND, **PREDEFINED),
        code=LEARN_CODE,
    threads: config["threads"]
    log:
        "results/logs/predefined/{robot}.log",
    benchmark:
        "results/benchmarks/predefined/{robot}.tsv"
    shell:
        "modexp predefined --model {input.model} --robot {wildcards.robot}"
        " --settings {params.settings:q} --threads {threads} --out {output} 2> {log}"


rule adapted:
    input:
        model="results/models/{robot}.xml",
        start="results/primitives/{robot}/predefined.json",
    output:
        "results/primitives/{robot}/adapted/{broken}.json",
    params:
        settings=lambda wildcards: settings(*LEARN_SETTINGS, **BACKEND, **PREDEFINED),
        code=LEARN_CODE,
    threads: config["threads"]
    log:
        "results/logs/adapted/{robot}/{broken}.log",
    benchmark:
        "results/benchmarks/adapted/{robot}/{broken}.tsv"
    shell:
        "modexp adapted --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --start {input.start} --settings {params.settings:q} --threads {threads} --out {output} 2> {log}"


rule taskbased:
    input:
        model="results/models/{robot}.xml",
    output:
        "results/primitives/{robot}/taskbased/{broken}.json",
    params:
        settings=lambda wildcards: settings(*LEARN_SETTINGS, **BACKEND, **TASKBASED),
        code=LEARN_CODE,
    threads: config["threads"]
    log:
        "results/logs/taskbased/{robot}/{broken}.log",
    benchmark:
        "results/benchmarks/taskbased/{robot}/{broken}.tsv"
    shell:
        "modexp taskbased --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --settings {params.settings:q} --threads {threads} --out {output} 2> {log}"


rule learn:
    input:
        expand("results/primitives/{robot}/predefined.json", robot=STUDY),
        sorted(set(per_set("results/primitives/{robot}/adapted/{broken}.json", "a"))),
        sorted(set(per_set("results/primitives/{robot}/taskbased/{broken}.json", "m"))),
