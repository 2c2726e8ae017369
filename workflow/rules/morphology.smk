# The morphology study (config `morphology`, docs/morphology.md): random module trees, written
# when Snakemake reads the workflow (common.smk), run healthy with r and m beside
# `morphology.beside` through the study's own stages under results/morphology/ (study.Studies:
# what equals another study's stage is shared), then summarised and drawn.


rule morphology_summary:
    input:
        sratio="{root}tables/sratio.csv",
        details=healthy_details,
        robots=robot_inputs(lambda w: of(w)["robots"]),
    output:
        summary=study_report("{root}summary.csv", "morphology_summary", "Morphology"),
        png=study_report("{root}morphology.png", "morphology", "Morphology"),
        pdf="{root}morphology.pdf",
        paired=study_report("{root}paired.csv", "morphology_paired", "Morphology"),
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
    input:
        robot_inputs(lambda w: of(w)["robots"]),
    output:
        png=study_report("{root}gallery.png", "morphology_gallery", "Morphology"),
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


rule morphology_robot:
    """A generated robot's file (modexp.morphology), written when a job reads it."""
    output:
        f"{morphology.FOLDER}/{{name}}.yaml",
    wildcard_constraints:
        name=f"{morphology.PREFIX}[0-9]+",
    params:
        text=lambda w: TO_WRITE[os.path.abspath(f"{morphology.FOLDER}/{w.name}.yaml")],
    log:
        f"{study.MORPHOLOGY}logs/robots/{{name}}.log",
    run:
        write_text(output[0], params.text)
