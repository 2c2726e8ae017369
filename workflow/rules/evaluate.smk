# Stage 3: RRT-MP failure-recovery evaluation, rrt.runs runs per robot, strategy and failure set.
RUN_SETTINGS = ("seed", "module", "cpg", "scene")
RUN_CODE = code_hash("evaluation")
EXECUTE_SETTINGS = ("seed", "module", "cpg")
# What the runs read of primitives and rrt: not how the primitives were learned, nor which
# trees Fig. 8 draws (adding an example must not rerun every evaluation).
RUN_PARTS = {"primitives": ("virtual_goal",), "rrt": tuple(k for k in config["rrt"] if k != "examples"), **BACKEND}


# One job per strategy and shard of failure sets (common.smk, shard_jobs): the shard's
# rrt.runs x sets RRT-MP trees grow in lockstep, one batch of rollouts per iteration.
for suffix, label, robot, shard in shard_jobs():
    for strategy in ("r", "a", "m") if suffix else ("{strategy}",):
        rule:
            name:
                f"evaluate_{strategy}{suffix}" if suffix else "evaluate"
            input:
                model=f"results/models/{robot}.xml",
                primitives=strategy_primitives if not suffix else
                list(dict.fromkeys(primitives_file(robot, strategy, broken) for broken in shard)),
            output:
                trials=[f"results/trials/{robot}/{strategy}/{broken}.csv" for broken in shard],
                details=[f"results/trials/{robot}/{strategy}/{broken}.json" for broken in shard],
            wildcard_constraints:
                strategy="r|a|m",
            params:
                settings=lambda wildcards: settings(*RUN_SETTINGS, **RUN_PARTS),
                code=RUN_CODE,
                robot=job_robot,
                strategy=job_strategy,
                sets=lambda wildcards, output: shard_sets(wildcards, output.trials),
            threads: config["threads"]
            log:
                f"results/logs/evaluate/{robot}/{strategy}/{label}.log",
            benchmark:
                f"results/benchmarks/evaluate/{robot}/{strategy}/{label}.tsv"
            shell:
                "modexp evaluate --model {input.model} --robot {params.robot} --broken {params.sets}"
                " --strategy {params.strategy} --primitives {input.primitives} --settings {params.settings:q}"
                " --threads {threads} --out {output.trials} --details {output.details} 2> {log}"

        if suffix:
            workflow.ruleorder(f"evaluate_{strategy}{suffix}", "evaluate")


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
