# Scenarios (config `scenarios`, docs/scenarios.md): each scenario's study up to its tables and
# figures under results/scenarios/{name}/, every stage output shared with the studies whose
# inputs to it are equal (study.Studies), then every scenario's summary side by side.
SCENARIOS = [root for root in STUDIES.configs if root.startswith(study.SCENARIO_ROOT)]
SCENARIO_NAMES = [root[len(study.SCENARIO_ROOT):-1] for root in SCENARIOS]


rule compare:
    input:
        [f"{root}tables/summary.csv" for root in SCENARIOS],
    output:
        summary=report("results/scenarios/summary.csv", caption=caption("scenarios_summary"), category="Scenarios"),
        png=report("results/scenarios/comparison.png", caption=caption("scenarios_comparison"), category="Scenarios"),
        pdf="results/scenarios/comparison.pdf",
    params:
        names=" ".join(SCENARIO_NAMES),
        code=code_hash("cli:cmd_compare", package=PACKAGE),
    log:
        "results/logs/compare.log",
    shell:
        "modexp compare --summaries {input} --names {params.names} --out {output.summary} --figure {output.png}"
        " > {log} 2>&1"


rule scenarios:
    input:
        [f"{root}{path}" for root in SCENARIOS
         for path in ("tables/sratio.csv", "study.json", *[f[len(root):] for f in study_figures(root)])],
        rules.compare.output if SCENARIOS else [],
