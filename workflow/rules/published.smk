# A published study (published/{name}/: the full study's finished stages, packed) restored into
# this folder's store under this checkout's keys (modexp.published): `snakemake
# results/published/full.json`, then any target reuses what it adopted (docs/running.md).
from modexp import published


rule published:
    input:
        os.path.join(workflow.basedir, "published/{name}/MANIFEST.tsv"),
    output:
        f"{published.RECORD.format(name='{name}')}",
    localrule: True
    run:
        done = published.restore(os.path.dirname(input[0]), ".", STUDIES.configs[study.PLAIN], wildcards.name,
                                 os.path.join(workflow.basedir, SCHEMA))
        print(f"published {wildcards.name}: adopted {len(done['adopted'])} stored stages,"
              f" left {len(done['left'])} to compute", *[f"  {e['stage']} {e['robot']} {e['strategy'] or ''}: "
              + "; ".join(e["moved"]) for e in done["left"]], sep="\n")
