# Stage 5 (optional): videos of the Fig. 8 example plans and the Fig. 11 rows (modexp.render),
# drawn offscreen with MuJoCo's renderer. Target `videos`; not in `all`: they need an OpenGL
# backend (the system's libEGL or libOSMesa) that a machine running only the study may lack, and
# nothing of the study reads them. Where no backend starts, each job fails with one line that
# says what to install and leaves no output.
RENDER_CODE = code_hash("render")
# What a video reads: the model's units, the CPG (the controls), the scene and goal it draws, and
# the render section.
RENDER_SETTINGS = settings("module", "cpg", "scene", "render", rrt=("d_goal",))


rule render_plan:
    input:
        model="results/scenes/{robot}.xml",
        plan="results/trials/{robot}/{strategy}/{broken}.json",
    output:
        mp4="results/videos/plans/{robot}/{strategy}/{broken}.mp4",
        gif="results/videos/plans/{robot}/{strategy}/{broken}.gif",
        html=report("results/videos/plans/{robot}/{strategy}/{broken}.html", caption=caption("video_plan"),
                    category="Videos", subcategory="Fig. 8 plans",
                    labels={"robot": "{robot}", "failure set": "{broken}", "strategy": "{strategy}"}),
    wildcard_constraints:
        strategy="r|a|m",
    params:
        settings=RENDER_SETTINGS,
        code=RENDER_CODE,
    log:
        "results/logs/render/plans/{robot}/{strategy}/{broken}.log",
    benchmark:
        "results/benchmarks/render/plans/{robot}/{strategy}/{broken}.tsv"
    shell:
        "modexp render {input.plan} --run 0 --model {input.model} --settings {params.settings:q}"
        " --out {output.mp4} --gif {output.gif} --html {output.html} 2> {log}"


rule render_fig11:
    input:
        model="results/scenes/{robot}.xml",
        predefined="results/primitives/{robot}/predefined.json",
        adapted="results/primitives/{robot}/adapted/{broken}.json",
        taskbased="results/primitives/{robot}/taskbased/{broken}.json",
    output:
        mp4="results/videos/fig11/{robot}/{broken}.mp4",
        gif="results/videos/fig11/{robot}/{broken}.gif",
        html=report("results/videos/fig11/{robot}/{broken}.html", caption=caption("video_fig11"),
                    category="Videos", subcategory="Fig. 11 primitives",
                    labels={"robot": "{robot}", "failure set": "{broken}"}),
    params:
        settings=RENDER_SETTINGS,
        code=RENDER_CODE,
    log:
        "results/logs/render/fig11/{robot}/{broken}.log",
    benchmark:
        "results/benchmarks/render/fig11/{robot}/{broken}.tsv"
    shell:
        "modexp render-primitives --model {input.model} --robot {wildcards.robot} --broken {wildcards.broken}"
        " --predefined {input.predefined} --adapted {input.adapted} --taskbased {input.taskbased}"
        " --settings {params.settings:q} --out {output.mp4} --gif {output.gif} --html {output.html} 2> {log}"


rule videos:
    input:
        [f"results/videos/plans/{robot}/{strategy}/{broken}.{ext}" for robot, broken in EXAMPLES
         for strategy in ("r", "a", "m") for ext in ("mp4", "gif", "html")],
        [f"results/videos/fig11/{robot}/{broken}.{ext}" for robot, broken in FIG11.items()
         for ext in ("mp4", "gif", "html")],
