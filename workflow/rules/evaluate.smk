# Stage 3: RRT-MP failure-recovery evaluation, rrt.runs runs per robot, strategy and failure set.
RUN_SETTINGS = ("seed", "module", "cpg", "scene")
RUN_CODE = code_hash("evaluation")
EXECUTE_SETTINGS = ("seed", "module", "cpg")
# What the runs read of primitives and rrt: not how the primitives were learned, nor which
# trees Fig. 8 draws (adding an example must not rerun every evaluation).
RUN_PARTS = {"primitives": ("virtual_goal",), "rrt": tuple(k for k in config["rrt"] if k != "examples"), **BACKEND}


rule evaluate:
    input:
        model="results/models/{robot}.xml",
        primitives=strategy_primitives,
    output:
        trials="results/trials/{robot}/{strategy}/{broken}.csv",
        details="results/trials/{robot}/{strategy}/{broken}.json",
    wildcard_constraints:
        strategy="r|a|m",
    params:
        settings=lambda wildcards: settings(*RUN_SETTINGS, **RUN_PARTS),
        code=RUN_CODE,
    threads: config["threads"]
    log:
        "results/logs/evaluate/{robot}/{strategy}/{broken}.log",
    benchmark:
        "results/benchmarks/evaluate/{robot}/{strategy}/{broken}.tsv"
    shell:
        "modexp evaluate --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --strategy {wildcards.strategy} --primitives {input.primitives} --settings {params.settings:q}"
        " --threads {threads} --out {output.trials} --details {output.details} 2> {log}"


rule execute:
    input:
        model="results/models/{robot}.xml",
        primitives=strategy_primitives,
    output:
        "results/primitives/{robot}/executed/{strategy}/{broken}.json",
    wildcard_constraints:
        strategy="r|a|m",
    params:
        settings=lambda wildcards: settings(*EXECUTE_SETTINGS, primitives=("virtual_goal",), **BACKEND),
        code=RUN_CODE,
    log:
        "results/logs/execute/{robot}/{strategy}/{broken}.log",
    shell:
        "modexp execute --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --strategy {wildcards.strategy} --primitives {input.primitives} --settings {params.settings:q}"
        " --out {output} 2> {log}"


rule trials:
    input:
        per_set("results/trials/{robot}/{strategy}/{broken}.csv"),
