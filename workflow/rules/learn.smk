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


# adapted and taskbased: one job per shard of failure sets (common.smk, shard_jobs), all swarms
# of all its sets advancing together, one batch of rollouts per PSO iteration.
for suffix, label, robot, shard in shard_jobs():

    rule:
        name:
            f"adapted{suffix}"
        input:
            model=f"results/models/{robot}.xml",
            start=f"results/primitives/{robot}/predefined.json",
        output:
            [f"results/primitives/{robot}/adapted/{broken}.json" for broken in shard],
        params:
            settings=lambda wildcards: settings(*LEARN_SETTINGS, **BACKEND, **PREDEFINED),
            code=LEARN_CODE,
            robot=job_robot,
            sets=shard_sets,
        threads: config["threads"]
        log:
            f"results/logs/adapted/{robot}/{label}.log",
        benchmark:
            f"results/benchmarks/adapted/{robot}/{label}.tsv"
        shell:
            "modexp adapted --model {input.model} --robot {params.robot} --broken {params.sets}"
            " --start {input.start} --settings {params.settings:q} --threads {threads} --out {output} 2> {log}"

    rule:
        name:
            f"taskbased{suffix}"
        input:
            model=f"results/models/{robot}.xml",
        output:
            [f"results/primitives/{robot}/taskbased/{broken}.json" for broken in shard],
        params:
            settings=lambda wildcards: settings(*LEARN_SETTINGS, **BACKEND, **TASKBASED),
            code=LEARN_CODE,
            robot=job_robot,
            sets=shard_sets,
        threads: config["threads"]
        log:
            f"results/logs/taskbased/{robot}/{label}.log",
        benchmark:
            f"results/benchmarks/taskbased/{robot}/{label}.tsv"
        shell:
            "modexp taskbased --model {input.model} --robot {params.robot} --broken {params.sets}"
            " --settings {params.settings:q} --threads {threads} --out {output} 2> {log}"

    if suffix:  # a shard's job, not the one-set rule, makes the shard's files
        workflow.ruleorder(f"adapted{suffix}", "adapted")
        workflow.ruleorder(f"taskbased{suffix}", "taskbased")


rule learn:
    input:
        expand("results/primitives/{robot}/predefined.json", robot=STUDY),
        sorted(set(per_set("results/primitives/{robot}/adapted/{broken}.json", "a"))),
        sorted(set(per_set("results/primitives/{robot}/taskbased/{broken}.json", "m"))),
