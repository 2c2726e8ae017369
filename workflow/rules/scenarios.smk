# Scenarios (config `scenarios`, docs/scenarios.md): each scenario's study up to its tables and
# figures under results/comparisons/{comparison}/{name}/, every stage output shared with the
# studies whose inputs to it are equal (study.Studies), then every scenario's summary side by
# side and their paired comparisons on the same failure sets, in results/comparisons/{comparison}/.
COMPARED = f"{study.COMPARISON_ROOT}{COMPARISON}/"
SCENARIOS = [root for root in STUDIES.configs if root.startswith(COMPARED)]
SCENARIO_NAMES = [root[len(COMPARED):-1] for root in SCENARIOS]


rule compare:
    input:
        summaries=[f"{root}tables/summary.csv" for root in SCENARIOS],
        sratio=[f"{root}tables/sratio.csv" for root in SCENARIOS],
        speed=[f"{root}tables/speed.csv" for root in SCENARIOS],
    output:
        summary=report(f"{COMPARED}summary.csv", caption=caption("scenarios_summary"), category="Scenarios",
                   subcategory=COMPARED),
        paired=report(f"{COMPARED}paired.csv", caption=caption("scenarios_paired"), category="Scenarios",
                   subcategory=COMPARED),
        spread=report(f"{COMPARED}spread.csv", caption=caption("scenarios_spread"), category="Scenarios",
                   subcategory=COMPARED),
        png=report(f"{COMPARED}comparison.png", caption=caption("scenarios_comparison"), category="Scenarios",
                   subcategory=COMPARED),
        pdf=f"{COMPARED}comparison.pdf",
    params:
        names=" ".join(SCENARIO_NAMES),
        code=code_hash("cli:cmd_compare", package=PACKAGE),
    log:
        f"{COMPARED}compare.log",
    shell:
        "modexp compare --summaries {input.summaries} --sratio {input.sratio} --speed {input.speed}"
        " --names {params.names} --out {output.summary} --paired {output.paired}"
        " --spread {output.spread} --figure {output.png} > {log} 2>&1"


rule scenarios:
    input:
        [f"{root}{path}" for root in SCENARIOS
         for path in ("tables/sratio.csv", "study.json", *[f[len(root):] for f in study_figures(root)])],
        [view for root in SCENARIOS for view in views(root)],
        rules.compare.output if SCENARIOS else [],
