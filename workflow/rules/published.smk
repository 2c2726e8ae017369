# A published study (published/{name}/: the full study's finished stages, packed) restored into
# this folder's store under this checkout's keys (modexp.published): `snakemake
# results/published/full.json`, then any target reuses what it adopted (docs/running.md).
from modexp import published


rule published:
    input:
        os.path.join(workflow.basedir, "published/{name}/MANIFEST.tsv"),
    output:
        published.RECORD.format(name="{name}"),
    params:
        schema=os.path.join(workflow.basedir, SCHEMA),
    log:
        "results/logs/published/{name}.log",
    localrule: True
    run:
        published.restore(os.path.dirname(input[0]), ".", STUDIES.configs[study.PLAIN], wildcards.name, params.schema, log[0])
