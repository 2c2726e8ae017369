# Stage 3: RRT-MP failure-recovery evaluation, rrt.runs runs per robot, strategy and failure set
# (one job each; its runs grow in lockstep, one batch of rollouts per iteration), in the scene.


rule evaluate:
    input:
        unpack(held(model="scene", primitives="primitives")),
    output:
        trials="results/store/{key}/trials/{robot}/{strategy}/{broken}.csv",
        details="results/store/{key}/trials/{robot}/{strategy}/{broken}.json",
    wildcard_constraints:
        strategy="r|a|m",
    params:
        settings=stage_settings("evaluate"),
        version=stage_version("evaluate"),
        software=SOFTWARE,
    threads: config["threads"]
    resources:
        **heavy("evaluate"),
    log:
        "results/store/{key}/logs/evaluate/{robot}/{strategy}/{broken}.log",
    benchmark:
        "results/store/{key}/benchmarks/evaluate/{robot}/{strategy}/{broken}.tsv"
    shell:
        "modexp evaluate --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --strategy {wildcards.strategy} --primitives {input.primitives} --settings {params.settings:q}"
        " --threads {threads} --out {output.trials} --details {output.details} 2> {log}"


rule execute:
    input:
        unpack(held(model="model", primitives="primitives")),
    output:
        "results/store/{key}/primitives/{robot}/executed/{strategy}/{broken}.json",
    wildcard_constraints:
        strategy="r|a|m",
    params:
        settings=stage_settings("execute"),
        version=stage_version("execute"),
        software=SOFTWARE,
    log:
        "results/store/{key}/logs/execute/{robot}/{strategy}/{broken}.log",
    shell:
        "modexp execute --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --strategy {wildcards.strategy} --primitives {input.primitives} --settings {params.settings:q}"
        " --out {output} 2> {log}"


rule trials:
    input:
        views(study.PLAIN, ("evaluate",)),
