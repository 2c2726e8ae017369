# The morphology study (config `morphology`, docs/morphology.md): random module trees, written
# when Snakemake reads the workflow (common.smk), run healthy with r and m beside
# `morphology.beside` through the study's own stages under results/morphology/ (study.Studies:
# what equals another study's stage is shared), then summarised and drawn.


rule morphology_summary:
    input:
        sratio="{root}tables/sratio.csv",
        details=healthy_details,
    output:
        summary=report("{root}summary.csv", caption=caption("morphology_summary"), category="Morphology"),
        png=report("{root}morphology.png", caption=caption("morphology"), category="Morphology"),
        pdf="{root}morphology.pdf",
        paired=report("{root}paired.csv", caption=caption("morphology_paired"), category="Morphology"),
    wildcard_constraints:
        root=study.MORPHOLOGY,
    params:
        **robot_files(lambda w: of(w)["robots"]),
        code=code_hash("cli:cmd_morphology", package=PACKAGE),
    log:
        "{root}logs/morphology.log",
    shell:
        "modexp morphology --sratio {input.sratio} --details {input.details} --robots {params.robot_files}"
        " --out {output.summary} --paired {output.paired} --figure {output.png} > {log} 2>&1"


rule morphology_gallery:
    output:
        png=report("{root}gallery.png", caption=caption("morphology_gallery"), category="Morphology"),
        pdf="{root}gallery.pdf",
    wildcard_constraints:
        root=study.MORPHOLOGY,
    params:
        **robot_files(lambda w: of(w)["robots"]),
        code=FIGURE_CODE,
    log:
        "{root}logs/gallery.log",
    shell:
        "modexp figure fig07 --robots {params.robot_files} --out {output.png} > {log} 2>&1"


rule morphology:
    input:
        [f"{study.MORPHOLOGY}{path}" for path in ("summary.csv", "paired.csv", "morphology.png", "gallery.png",
                                                   "study.json", *[f"tables/{name}.csv" for name in TABLES])],
        views(study.MORPHOLOGY),
