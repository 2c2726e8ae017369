# modexp: the study "Automatic learning of motion primitives for modular robots" as a workflow.
# Each stage is one file in workflow/rules; every rule is thin and calls the modexp package.
from snakemake.utils import min_version

min_version("9.0")


configfile: os.path.join(workflow.basedir, "config/config.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/model.smk"


rule all:
    input:
        models=expand("results/models/{robot}.xml", robot=MODELLED),
        schematics=expand("results/models/{robot}.png", robot=MODELLED),
